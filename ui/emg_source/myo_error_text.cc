#include "ui/emg_source/myo_error_text.h"

#include <QCoreApplication>
#include <array>
#include <cstddef>

namespace acrl {
namespace ui {
namespace {

// in the order of myo::MyoError; translated when shown
constexpr std::array<const char*, 11> kTexts = {
    QT_TRANSLATE_NOOP("MyoError", "No error."),
    QT_TRANSLATE_NOOP("MyoError", "This computer has no Bluetooth adapter."),
    QT_TRANSLATE_NOOP("MyoError", "Bluetooth is switched off. Switch it on and try again."),
    QT_TRANSLATE_NOOP("MyoError", "The Bluetooth adapter could not scan."),
    QT_TRANSLATE_NOOP("MyoError", "This program may not use Bluetooth (permission denied)."),
    QT_TRANSLATE_NOOP("MyoError", "No Myo armband found. Is it charged and near?"),
    QT_TRANSLATE_NOOP("MyoError", "The armband refused the connection."),
    QT_TRANSLATE_NOOP("MyoError", "Connecting to the armband took too long."),
    QT_TRANSLATE_NOOP("MyoError", "The device does not offer the Myo's services."),
    QT_TRANSLATE_NOOP("MyoError", "The armband did not confirm a command."),
    QT_TRANSLATE_NOOP("MyoError", "The link to the armband was lost."),
};
static_assert(kTexts.size() == static_cast<std::size_t>(myo::MyoError::kLinkLost) + 1,
              "one text per MyoError");

}  // namespace

QString myoErrorText(myo::MyoError error) {
  const auto i = static_cast<std::size_t>(error);
  return QCoreApplication::translate(
      "MyoError",
      i < kTexts.size() ? kTexts[i] : QT_TRANSLATE_NOOP("MyoError", "Unknown Bluetooth error."));
}

QString myoErrorText(myo::MyoError error, const QString& detail) {
  QString text = myoErrorText(error);
  if (detail.isEmpty()) return text;
  const qsizetype end = text.indexOf(QLatin1Char('.'));
  const QString bracket = QStringLiteral(" (") + detail + QLatin1Char(')');
  return end < 0 ? text + bracket : text.insert(end, bracket);
}

}  // namespace ui
}  // namespace acrl

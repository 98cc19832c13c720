#include "ui/emg_source/myo_error_text.h"

#include <QCoreApplication>

namespace acrl {
namespace ui {

QString myoErrorText(myo::MyoError error) {
  switch (error) {
    case myo::MyoError::kNone:
      return QCoreApplication::translate("MyoError", "No error.");
    case myo::MyoError::kNoAdapter:
      return QCoreApplication::translate("MyoError", "This computer has no Bluetooth adapter.");
    case myo::MyoError::kAdapterOff:
      return QCoreApplication::translate("MyoError",
                                         "Bluetooth is switched off. Switch it on and try again.");
    case myo::MyoError::kAdapterFailed:
      return QCoreApplication::translate("MyoError", "The Bluetooth adapter could not scan.");
    case myo::MyoError::kPermissionDenied:
      return QCoreApplication::translate("MyoError",
                                         "This program may not use Bluetooth (permission denied).");
    case myo::MyoError::kNoDeviceFound:
      return QCoreApplication::translate("MyoError",
                                         "No Myo armband found. Is it charged and near?");
    case myo::MyoError::kConnectionRefused:
      return QCoreApplication::translate("MyoError", "The armband refused the connection.");
    case myo::MyoError::kConnectTimeout:
      return QCoreApplication::translate("MyoError", "Connecting to the armband took too long.");
    case myo::MyoError::kServicesMissing:
      return QCoreApplication::translate("MyoError",
                                         "The device does not offer the Myo's services.");
    case myo::MyoError::kCommandFailed:
      return QCoreApplication::translate("MyoError", "The armband did not confirm a command.");
    case myo::MyoError::kLinkLost:
      return QCoreApplication::translate("MyoError", "The link to the armband was lost.");
  }
  return QCoreApplication::translate("MyoError", "Unknown Bluetooth error.");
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

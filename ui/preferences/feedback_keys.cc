#include "ui/preferences/feedback_keys.h"

#include <QAction>
#include <QObject>
#include <QStringList>

namespace acrl {
namespace ui {
namespace {

QString shown(const QKeySequence& key) { return key.toString(QKeySequence::NativeText); }

std::optional<KeyClash> checkOne(FeedbackPad::Button button, const QKeySequence& key,
                                 const QList<ReservedKey>& reserved) {
  if (!FeedbackKeys::isOneKey(key)) return KeyClash{KeyClash::Kind::kNotOneKey, button, key, {}};
  for (const ReservedKey& r : reserved)
    if (key.matches(r.key) != QKeySequence::NoMatch)  // equal, or a chord's first key
      return KeyClash{KeyClash::Kind::kApplicationKey, button, key, r.owner};
  return std::nullopt;
}

}  // namespace

bool FeedbackKeys::isModifierKey(int key) {
  return key == Qt::Key_Shift || key == Qt::Key_Control || key == Qt::Key_Alt ||
         key == Qt::Key_Meta || key == Qt::Key_AltGr || key == Qt::Key_Super_L ||
         key == Qt::Key_Super_R || key == Qt::Key_Hyper_L || key == Qt::Key_Hyper_R;
}

bool FeedbackKeys::isOneKey(const QKeySequence& key) {
  if (key.count() != 1) return false;
  const int k = key[0].key();
  return k != Qt::Key_unknown && k != Qt::Key_Escape && k != Qt::Key_Tab && k != Qt::Key_Backtab &&
         !isModifierKey(k);
}

std::optional<KeyClash> FeedbackKeys::check(const QKeySequence& reward, const QKeySequence& punish,
                                            const QList<ReservedKey>& reserved) {
  if (auto clash = checkOne(FeedbackPad::Button::kReward, reward, reserved)) return clash;
  if (auto clash = checkOne(FeedbackPad::Button::kPunish, punish, reserved)) return clash;
  if (reward == punish)
    return KeyClash{KeyClash::Kind::kSameKey, FeedbackPad::Button::kPunish, punish, {}};
  return std::nullopt;
}

QString FeedbackKeys::message(const KeyClash& clash) {
  const QString button = buttonName(clash.button);
  switch (clash.kind) {
    case KeyClash::Kind::kNotOneKey:
      return clash.key.isEmpty()
                 ? tr("%1 has no key: press one.").arg(button)
                 : tr("%1 cannot be the %2 key: choose one key, not Esc, Tab or a modifier alone.")
                       .arg(shown(clash.key), button);
    case KeyClash::Kind::kSameKey:
      return tr("REWARD and PUNISH cannot share %1: neither would record a press. Choose "
                "another key for one of them.")
          .arg(shown(clash.key));
    case KeyClash::Kind::kApplicationKey:
      return tr("%1 is already the shortcut of \"%2\": choose another key for %3.")
          .arg(shown(clash.key), clash.owner, button);
  }
  return {};
}

QString FeedbackKeys::rules(const QList<ReservedKey>& reserved) {
  QStringList taken;
  for (const ReservedKey& r : reserved) taken << shown(r.key);
  taken.removeDuplicates();
  return tr("Click a field and press one key (Ctrl, Alt or Shift may be held with it). The two "
            "buttons need different keys, and not one of the application's shortcuts (%1). "
            "Backspace returns a field to its default; Tab moves on; Esc cancels.")
      .arg(taken.join(QStringLiteral(", ")));
}

QList<ReservedKey> FeedbackKeys::reservedBy(const QObject& root) {
  QList<ReservedKey> out;
  for (const QAction* action : root.findChildren<QAction*>()) {
    QString owner = action->text();
    owner.remove(QLatin1Char('&'));
    if (owner.endsWith(QChar(0x2026))) owner.chop(1);  // "Preferences…"
    for (const QKeySequence& key : action->shortcuts())
      if (!key.isEmpty()) out.push_back({key, owner});
  }
  return out;
}

QString FeedbackKeys::buttonName(FeedbackPad::Button button) {
  return button == FeedbackPad::Button::kReward ? tr("REWARD") : tr("PUNISH");
}

}  // namespace ui
}  // namespace acrl

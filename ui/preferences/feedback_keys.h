#pragma once

#include <QCoreApplication>
#include <QKeySequence>
#include <QList>
#include <QString>
#include <optional>

#include "ui/feedback_pad/feedback_pad.h"

class QObject;

namespace acrl {
namespace ui {

/// A shortcut the application already uses, and the name of the action that holds it.
struct ReservedKey {
  QKeySequence key;
  QString owner;  ///< the action's name as its menu shows it, without the mnemonic
};

/// Why a REWARD/PUNISH key cannot be used.
struct KeyClash {
  enum class Kind {
    kNotOneKey,       ///< empty, a chord, a modifier alone, Esc or Tab
    kSameKey,         ///< REWARD and PUNISH on one key: neither shortcut would fire
    kApplicationKey,  ///< an action of the application already holds it
  };
  Kind kind = Kind::kNotOneKey;
  FeedbackPad::Button button = FeedbackPad::Button::kReward;  ///< the key refused
  QKeySequence key;
  QString owner;  ///< kApplicationKey: the action that holds the key
};

/// The rule for the feedback buttons' shortcuts, apart from any widget: each is exactly one
/// key (Ctrl, Alt, Shift or Meta may be held with it), neither Esc (which cancels) nor Tab
/// (which moves the focus) nor a modifier alone; the two differ, since Qt fires neither of two
/// shortcuts on one key; and neither is a shortcut of the application, which would take it.
class FeedbackKeys {
  Q_DECLARE_TR_FUNCTIONS(FeedbackKeys)

 public:
  /// True when `key` is exactly one usable key (see the class comment).
  static bool isOneKey(const QKeySequence& key);
  /// True for Shift, Ctrl, Alt, Meta and the like, which only modify a key.
  static bool isModifierKey(int key);

  /// The first reason the pair cannot be used, REWARD's before PUNISH's; nullopt when it can.
  /// A key clashes with a reserved shortcut it equals or begins (a chord's first key).
  static std::optional<KeyClash> check(const QKeySequence& reward, const QKeySequence& punish,
                                       const QList<ReservedKey>& reserved);

  /// The clash in a sentence that names the key and what holds it.
  static QString message(const KeyClash& clash);

  /// What may be chosen, in a line, listing the `reserved` keys.
  static QString rules(const QList<ReservedKey>& reserved);

  /// Every shortcut of every QAction under `root` (a window: its menus and toolbars), so that
  /// an action added later is reserved too.
  static QList<ReservedKey> reservedBy(const QObject& root);

  /// "REWARD" or "PUNISH".
  static QString buttonName(FeedbackPad::Button button);
};

}  // namespace ui
}  // namespace acrl

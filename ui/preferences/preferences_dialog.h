#pragma once

#include <QComboBox>
#include <QDialog>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QList>
#include <QPushButton>

#include "ui/preferences/feedback_keys.h"
#include "ui/preferences/key_capture_edit.h"
#include "ui/preferences/studio_settings.h"

class QFormLayout;

namespace acrl {
namespace ui {

/// Settings > Preferences: the REWARD and PUNISH shortcuts, the study database to open at the
/// next start, and the language (the system's, or English, French or German, from the next
/// start; --language overrides it for one start). The form shows what the settings hold (an empty
/// field is the default, which its placeholder names) and, apart from it, the database in use now.
/// OK writes exactly the fields the user changed, so a path given on the command line never becomes
/// a default; OK is refused, with the reason shown, while the keys break FeedbackKeys' rule. GUI
/// thread only.
class PreferencesDialog : public QDialog {
  Q_OBJECT

 public:
  /// `settings` fills the form and takes the changes on OK; it must outlive the dialog.
  /// `databaseInUse` is the study database open now (shown, never stored). `reserved` are the
  /// application's shortcuts, which the feedback keys may not take.
  PreferencesDialog(StudioSettings& settings, const QString& databaseInUse,
                    const QList<ReservedKey>& reserved, QWidget* parent = nullptr);

  /// The keys the form holds: the key shown, or the pad's default for an empty field.
  QKeySequence rewardKey() const;
  QKeySequence punishKey() const;

  KeyCaptureEdit* rewardEdit() const { return m_reward; }
  KeyCaptureEdit* punishEdit() const { return m_punish; }
  QLineEdit* databaseEdit() const { return m_database; }
  /// The language chosen: its code as the item's data ("" for the system's).
  QComboBox* languageBox() const { return m_language; }
  /// Says why the keys cannot be used; hidden while they can.
  QLabel* problemLabel() const { return m_problem; }
  QPushButton* okButton() const { return m_ok; }

  /// Stays open, the problem shown, while the keys clash; otherwise stores the changed fields
  /// and closes.
  void accept() override;

 private:
  void buildKeys(QFormLayout* form);
  void buildDatabase(QFormLayout* form, const QString& databaseInUse);
  void buildLanguage(QFormLayout* form);
  bool refreshProblem();  // true while the keys can be used

  StudioSettings& m_settings;
  const QList<ReservedKey> m_reserved;
  const QKeySequence m_savedReward, m_savedPunish;
  const QString m_savedDatabase;
  const QString m_savedLanguage;
  KeyCaptureEdit* m_reward;
  KeyCaptureEdit* m_punish;
  QLineEdit* m_database;
  QComboBox* m_language;
  QLabel* m_problem;
  QPushButton* m_ok = nullptr;
};

}  // namespace ui
}  // namespace acrl

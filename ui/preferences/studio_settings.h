#pragma once

#include <QKeySequence>
#include <QSettings>
#include <QString>
#include <QStringList>
#include <utility>

namespace acrl {
namespace ui {

/// The study application's settings: the one place that spells a QSettings key. A setting
/// holds only what the user chose (in Preferences, or a choice a window remembers, such as
/// the recent review files); a value never chosen reads as empty, so that a caller can tell
/// "the default" from a choice, and nothing from the command line is ever stored here.
///
/// The getters ending in OrDefault are what a start uses.
/// Thread contract: GUI thread only (it holds one QSettings).
class StudioSettings {
 public:
  /// The application's settings (the organisation and application names of QCoreApplication).
  StudioSettings();
  StudioSettings(const StudioSettings&) = delete;
  StudioSettings& operator=(const StudioSettings&) = delete;

  /// The study database and consent records when none was chosen: study.sqlite and
  /// consent.sqlite in the per-user data folder (QStandardPaths::AppDataLocation).
  static QString defaultDatabasePath();
  static QString defaultConsentPath();

  /// The study database chosen in Preferences; empty: none chosen.
  QString databasePath() const;
  /// Stores the choice; an empty `path` forgets it, so that the default applies again.
  void setDatabasePath(const QString& path);
  QString databasePathOrDefault() const;

  /// The consent records file chosen; empty: none chosen.
  QString consentPath() const;
  void setConsentPath(const QString& path);  ///< empty forgets the choice
  QString consentPathOrDefault() const;

  /// The REWARD and PUNISH shortcuts chosen in Preferences, as stored; empty: none chosen.
  QKeySequence rewardKey() const;
  QKeySequence punishKey() const;
  void setRewardKey(const QKeySequence& key);  ///< empty forgets the choice
  void setPunishKey(const QKeySequence& key);  ///< empty forgets the choice
  /// The REWARD and PUNISH keys a start uses: each chosen key that is one usable key
  /// (FeedbackKeys::isOneKey), else the pad's default; should that leave both on one key
  /// (settings written before keys were checked), both defaults.
  std::pair<QKeySequence, QKeySequence> feedbackKeysOrDefault() const;

  /// The language chosen (en, fr, de); empty: the system's.
  QString language() const;
  void setLanguage(const QString& code);  ///< empty forgets the choice

  /// The study databases last opened for review, newest first.
  QStringList recentReviews() const;
  void setRecentReviews(const QStringList& paths);

 private:
  void setOrRemove(const QString& key, const QString& value);

  QSettings m_settings;
};

}  // namespace ui
}  // namespace acrl

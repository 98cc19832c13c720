#include "ui/preferences/studio_settings.h"

#include <QDir>
#include <QStandardPaths>

#include "ui/feedback_pad/feedback_pad.h"
#include "ui/preferences/feedback_keys.h"

namespace acrl {
namespace ui {
namespace {

const QString kDatabase = QStringLiteral("storage/database");
const QString kConsent = QStringLiteral("storage/consent");
const QString kRewardKey = QStringLiteral("feedback/rewardKey");
const QString kPunishKey = QStringLiteral("feedback/punishKey");
const QString kLanguage = QStringLiteral("ui/language");
const QString kRecentReviews = QStringLiteral("review/recent");

QString inDataFolder(const QString& file) {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(file);
}

}  // namespace

StudioSettings::StudioSettings() = default;

QString StudioSettings::defaultDatabasePath() { return inDataFolder("study.sqlite"); }
QString StudioSettings::defaultConsentPath() { return inDataFolder("consent.sqlite"); }

void StudioSettings::setOrRemove(const QString& key, const QString& value) {
  if (value.isEmpty())
    m_settings.remove(key);
  else
    m_settings.setValue(key, value);
}

QString StudioSettings::databasePath() const { return m_settings.value(kDatabase).toString(); }
void StudioSettings::setDatabasePath(const QString& path) { setOrRemove(kDatabase, path); }
QString StudioSettings::databasePathOrDefault() const {
  const QString chosen = databasePath();
  return chosen.isEmpty() ? defaultDatabasePath() : chosen;
}

QString StudioSettings::consentPath() const { return m_settings.value(kConsent).toString(); }
void StudioSettings::setConsentPath(const QString& path) { setOrRemove(kConsent, path); }
QString StudioSettings::consentPathOrDefault() const {
  const QString chosen = consentPath();
  return chosen.isEmpty() ? defaultConsentPath() : chosen;
}

QKeySequence StudioSettings::rewardKey() const {
  return QKeySequence(m_settings.value(kRewardKey).toString());
}
QKeySequence StudioSettings::punishKey() const {
  return QKeySequence(m_settings.value(kPunishKey).toString());
}
void StudioSettings::setRewardKey(const QKeySequence& key) {
  setOrRemove(kRewardKey, key.toString());
}
void StudioSettings::setPunishKey(const QKeySequence& key) {
  setOrRemove(kPunishKey, key.toString());
}

std::pair<QKeySequence, QKeySequence> StudioSettings::feedbackKeysOrDefault() const {
  const QKeySequence reward = rewardKey(), punish = punishKey();
  std::pair<QKeySequence, QKeySequence> keys{
      FeedbackKeys::isOneKey(reward) ? reward : FeedbackPad::defaultRewardKey(),
      FeedbackKeys::isOneKey(punish) ? punish : FeedbackPad::defaultPunishKey()};
  if (keys.first == keys.second)
    keys = {FeedbackPad::defaultRewardKey(), FeedbackPad::defaultPunishKey()};
  return keys;
}

QString StudioSettings::language() const { return m_settings.value(kLanguage).toString(); }
void StudioSettings::setLanguage(const QString& code) { setOrRemove(kLanguage, code); }

QStringList StudioSettings::recentReviews() const {
  return m_settings.value(kRecentReviews).toStringList();
}
void StudioSettings::setRecentReviews(const QStringList& paths) {
  if (paths.isEmpty())
    m_settings.remove(kRecentReviews);
  else
    m_settings.setValue(kRecentReviews, paths);
}

}  // namespace ui
}  // namespace acrl

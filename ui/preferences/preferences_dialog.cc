#include "ui/preferences/preferences_dialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <algorithm>

#include "ui/theme/theme_colours.h"

namespace acrl {
namespace ui {
namespace {

QLabel* wrappedLabel(const QString& text, QWidget* parent) {
  auto* label = new QLabel(text, parent);
  label->setWordWrap(true);
  return label;
}

QString defaultText(const QString& value) {
  return PreferencesDialog::tr("the default: %1").arg(value);
}

}  // namespace

PreferencesDialog::PreferencesDialog(StudioSettings& settings, const QString& databaseInUse,
                                     const QList<ReservedKey>& reserved, QWidget* parent)
    : QDialog(parent),
      m_settings(settings),
      m_reserved(reserved),
      m_savedReward(settings.rewardKey()),
      m_savedPunish(settings.punishKey()),
      m_savedDatabase(settings.databasePath()),
      m_savedLanguage(settings.language()),
      m_reward(new KeyCaptureEdit(this)),
      m_punish(new KeyCaptureEdit(this)),
      m_database(new QLineEdit(this)),
      m_language(new QComboBox(this)),
      m_problem(wrappedLabel({}, this)) {
  setWindowTitle(tr("Preferences"));
  auto* form = new QFormLayout(this);
  buildKeys(form);
  buildDatabase(form, databaseInUse);
  buildLanguage(form);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  m_ok = buttons->button(QDialogButtonBox::Ok);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &PreferencesDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &PreferencesDialog::reject);
  refreshProblem();
}

void PreferencesDialog::buildKeys(QFormLayout* form) {
  form->addRow(wrappedLabel(FeedbackKeys::rules(m_reserved), this));
  m_reward->setKey(m_savedReward);
  m_punish->setKey(m_savedPunish);
  m_reward->setPlaceholderText(
      defaultText(FeedbackPad::defaultRewardKey().toString(QKeySequence::NativeText)));
  m_punish->setPlaceholderText(
      defaultText(FeedbackPad::defaultPunishKey().toString(QKeySequence::NativeText)));
  form->addRow(tr("REWARD key:"), m_reward);
  form->addRow(tr("PUNISH key:"), m_punish);
  m_problem->setStyleSheet(theme::textStyle(theme::alert(palette())));
  form->addRow(m_problem);
  connect(m_reward, &KeyCaptureEdit::keyChanged, this, &PreferencesDialog::refreshProblem);
  connect(m_punish, &KeyCaptureEdit::keyChanged, this, &PreferencesDialog::refreshProblem);
}

void PreferencesDialog::buildDatabase(QFormLayout* form, const QString& databaseInUse) {
  m_database->setText(m_savedDatabase);
  m_database->setPlaceholderText(
      defaultText(QDir::toNativeSeparators(StudioSettings::defaultDatabasePath())));
  m_database->setClearButtonEnabled(true);
  m_database->setAccessibleName(tr("Study database"));
  m_database->setAccessibleDescription(tr("The file the next start opens; empty for the default"));
  auto* browse = new QPushButton(tr("Browse…"), this);
  connect(browse, &QPushButton::clicked, this, [this, databaseInUse] {
    const QString start = m_database->text().isEmpty() ? databaseInUse : m_database->text();
    const QString file = QFileDialog::getSaveFileName(this, tr("Study database"), start,
                                                      tr("Study databases (*.sqlite *.db)"),
                                                      nullptr, QFileDialog::DontConfirmOverwrite);
    if (!file.isEmpty()) m_database->setText(file);
  });
  auto* row = new QHBoxLayout;
  row->addWidget(m_database, 1);
  row->addWidget(browse);
  form->addRow(tr("Study database at start:"), row);
  form->addRow(wrappedLabel(tr("In use now: %1. A change applies from the next start; an empty "
                               "field opens the default.")
                                .arg(QDir::toNativeSeparators(databaseInUse)),
                            this));
}

void PreferencesDialog::buildLanguage(QFormLayout* form) {
  // each language by its own name, as a user who does not read the current one looks for it
  m_language->addItem(tr("The system's"), QString());
  m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
  m_language->addItem(QStringLiteral("Français"), QStringLiteral("fr"));
  m_language->addItem(QStringLiteral("Deutsch"), QStringLiteral("de"));
  m_language->setCurrentIndex(std::max(0, m_language->findData(m_savedLanguage)));
  m_language->setAccessibleName(tr("Language"));
  m_language->setAccessibleDescription(
      tr("The language of the windows from the next start; the system's by default"));
  form->addRow(tr("Language:"), m_language);
  form->addRow(wrappedLabel(tr("A change applies from the next start; --language overrides it "
                               "for one start."),
                            this));
}

QKeySequence PreferencesDialog::rewardKey() const {
  return m_reward->key().isEmpty() ? FeedbackPad::defaultRewardKey() : m_reward->key();
}

QKeySequence PreferencesDialog::punishKey() const {
  return m_punish->key().isEmpty() ? FeedbackPad::defaultPunishKey() : m_punish->key();
}

bool PreferencesDialog::refreshProblem() {
  const std::optional<KeyClash> clash = FeedbackKeys::check(rewardKey(), punishKey(), m_reserved);
  m_problem->setText(clash ? FeedbackKeys::message(*clash) : QString());
  m_problem->setVisible(clash.has_value());
  return !clash;
}

void PreferencesDialog::accept() {
  if (!refreshProblem()) return;
  // only what the user changed: an untouched field stores nothing
  if (m_reward->key() != m_savedReward) m_settings.setRewardKey(m_reward->key());
  if (m_punish->key() != m_savedPunish) m_settings.setPunishKey(m_punish->key());
  const QString database = m_database->text().trimmed();
  if (database != m_savedDatabase) m_settings.setDatabasePath(database);
  const QString language = m_language->currentData().toString();
  if (language != m_savedLanguage) m_settings.setLanguage(language);
  QDialog::accept();
}

}  // namespace ui
}  // namespace acrl

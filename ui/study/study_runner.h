#pragma once

#include <QComboBox>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStackedWidget>
#include <QWidget>
#include <functional>
#include <optional>

#include "core/session/session_runner.h"
#include "core/store/consent_form.h"
#include "core/store/consent_store.h"
#include "core/store/study_database.h"

namespace acrl {
namespace ui {

class MainWindow;

/// The experimenter's guided sequence through a study: choose or create the study, enrol
/// (or resume) a participant, take consent, get the EMG source ready, an optional practice,
/// the three conditions in the participant's order (each with an instruction screen before and
/// a break screen after, on the participant's window), the closing comments, done. Sessions
/// run in the main window. No run starts without a valid consent for the study's form.
///
/// GUI thread only.
class StudyRunner : public QWidget {
  Q_OBJECT

 public:
  enum Page { kStudy, kParticipant, kConsent, kEmg, kPractice, kConditions, kComments, kDone };

  StudyRunner(MainWindow& window, store::ConsentStore& consent, const QString& language,
              QWidget* parent = nullptr);

  Page page() const { return static_cast<Page>(m_pages->currentIndex()); }
  std::int64_t studyId() const { return m_studyId; }
  std::int64_t participantId() const { return m_participant ? m_participant->id : 0; }

  /// Selects a study and moves to the participant page (the study page's "Next").
  void chooseStudy(std::int64_t studyId);
  /// Creates a study with the main window's parameters; returns its id.
  std::int64_t createStudy(const QString& name, quint64 seed, const QString& consentForm);
  /// Enrols a new participant (note without identity) and selects them.
  void enrol(const QString& note);
  /// Selects an enrolled participant (to resume them).
  void chooseParticipant(std::int64_t participantId);
  /// Records a consent given in a ConsentDialog (or by the test).
  bool recordConsent(const store::ConsentRecord& record);
  bool hasValidConsent() const;
  void goTo(Page page);
  /// Shows the next condition's instructions on the participant's window and starts it.
  bool startNextCondition();
  /// Withdraws the selected participant: study data deleted, consent marked withdrawn. Asks
  /// twice unless `confirmed`.
  bool withdraw(bool confirmed = false);
  /// Runs the study's simulated conditions (sim(C+F) and sim(C), `seeds` each) into the
  /// database, with a progress dialog; returns the runs stored.
  int runSimulated(int seeds);

 private:
  void buildPages();
  void refreshStudies();
  void refreshParticipant();
  void refreshConditions();
  void sessionEnded(SessionState state);
  void showParticipantScreen(const QString& title, const QString& text);
  QString instructions(const std::string& condition) const;
  void takeConsent();
  /// Runs a database action; on failure tells the experimenter and returns false.
  bool attempt(const std::function<void()>& action);

  MainWindow& m_window;
  store::StudyDatabase& m_db;
  store::ConsentStore& m_consent;
  QString m_language;
  std::int64_t m_studyId = 0;
  std::optional<store::ParticipantRow> m_participant;
  std::optional<store::ConsentForm> m_form;
  bool m_waitingForRun = false;
  int m_runningPosition = -1;

  QStackedWidget* m_pages;
  QComboBox* m_studies;
  QListWidget* m_participants;
  QLabel* m_participantLabel;
  QLabel* m_consentLabel;
  QPushButton* m_consentNext;
  QLabel* m_emgLabel;
  QLabel* m_conditionsLabel;
  QPushButton* m_startCondition;
  QPlainTextEdit* m_comments;
};

}  // namespace ui
}  // namespace acrl

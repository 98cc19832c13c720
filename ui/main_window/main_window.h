#pragma once

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QMainWindow>
#include <QPointer>
#include <QTimer>
#include <functional>
#include <memory>

#include "core/robot/arm_model.h"
#include "ui/arm_view/arm_view.h"
#include "ui/feedback_pad/feedback_pad.h"
#include "ui/main_window/participant_window.h"
#include "ui/session/session_controller.h"

namespace acrl {
namespace ui {

class LivePlots;
class EmgSourcePanel;
class NoteBar;

/// What the main window starts with (from the command line and the settings).
struct MainWindowOptions {
  QString conditionCode = "simCF";  ///< the demo: sim(C+F) with simulated EMG
  std::uint64_t seed = 1;
  Parameters params;
  QString version;
  QKeySequence rewardKey = FeedbackPad::defaultRewardKey();
  QKeySequence punishKey = FeedbackPad::defaultPunishKey();
};

/// The experimenter's window: the arm view, the three live plots, the feedback buttons, the
/// session controls and a status bar with the session's figures and the EMG source's health.
/// It shows state and forwards actions to the SessionController; it decides nothing.
/// GUI thread only.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  MainWindow(store::StudyDatabase& database, EmgSourcePanel* emgPanel,
             const MainWindowOptions& options, QWidget* parent = nullptr);
  ~MainWindow() override;

  SessionController& controller() { return m_controller; }
  FeedbackPad* pad() const { return m_pad; }
  LivePlots* plots() const { return m_plots; }
  ArmView* armView() const { return m_armView; }
  QComboBox* conditionBox() const { return m_condition; }
  ParticipantWindow* participantWindow() const { return m_participant; }
  /// The experimenter's note on the live run (Ctrl+N).
  NoteBar* noteBar() const { return m_noteBar; }

  /// Builds a session for the chosen condition and source, and starts it.
  bool startSession();
  /// Starts a session from a prepared setup (the study runner's): selects its condition, fills
  /// in the EMG source where the condition needs the participant's control signal. Returns
  /// false after telling the experimenter why.
  bool launch(SessionSetup setup);
  EmgSourcePanel* emgPanel() const { return m_emgPanel; }
  /// The parameters sessions start with (from --params, or the defaults).
  const Parameters& parameters() const { return m_options.params; }
  store::StudyDatabase& database() { return m_database; }
  void togglePause();
  void stopSession();
  void showParticipantWindow();

 signals:
  /// Study > Run a study…
  void studyRunnerRequested();
  /// Study > Review this database (its path) or Review another database… (empty).
  void reviewRequested(const QString& path);
  /// Study > Export to CSV…
  void exportRequested();

 private:
  void buildActions();
  void buildStudyMenu();
  void buildLayout();
  void onBatch(const std::vector<StepRecord>& records, const std::vector<PressEvent>& presses);
  void onState(SessionState state);
  void onPress(FeedbackPad::Button button, qint64 steadyNs);
  void conditionChanged();
  void refreshStatus();
  /// The presses left of the run's feedback budget, on both windows.
  void refreshPressesLeft();
  /// The participant's window shows what `params` choose (Parameters::display).
  void applyDisplay(const Parameters& params);
  void editPreferences();
  /// Stores the experimenter's note with the run and says so in the status bar.
  void saveNote(const QString& text);

  MainWindowOptions m_options;
  store::StudyDatabase& m_database;
  SessionController m_controller;
  EmgSourcePanel* m_emgPanel;

  ArmView* m_armView;
  LivePlots* m_plots;
  FeedbackPad* m_pad;
  NoteBar* m_noteBar;
  QPointer<ParticipantWindow> m_participant;
  QComboBox* m_condition;

  QAction* m_start;
  QAction* m_pause;
  QAction* m_stop;
  QAction* m_participantAction;

  QLabel* m_conditionLabel;
  QLabel* m_stepLabel;
  QLabel* m_timeLabel;
  QLabel* m_maeLabel;
  QLabel* m_feedbackLabel;
  QLabel* m_emgLabel;
  QLabel* m_storeLabel;
  QLabel* m_message;  // the status bar's message, wrapped
  QTimer m_statusTimer;
  double m_learnerBeforeRad = 0.0;  // the learner's angle before the next batch's first step
};

}  // namespace ui
}  // namespace acrl

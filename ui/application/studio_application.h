#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QString>
#include <memory>

#include "ui/application/studio_options.h"
#include "ui/review/review_window.h"
#include "ui/study/study_runner.h"

namespace acrl {
namespace store {
class ConsentStore;
class StudyDatabase;
}  // namespace store

namespace ui {

class MainWindow;
struct MainWindowOptions;

/// The study application: it owns the study database, the consent store, the settings read at
/// start and every window (the experimenter's main window, the participant's window through
/// it, the study runner and the review window), and decides what closing any of them means.
///
/// - Closing the main window (or Quit) ends the application. During a live run it first pauses
///   the run and asks; "keep running" resumes it (unless it was already paused). A participant
///   with parts left is named, since they resume later at their next part.
/// - Closing the study runner while a part runs asks the same, and stops the part only if the
///   experimenter agrees.
/// - A run whose last steps the study database could not take (a full disk) is kept in memory;
///   quitting says how many steps, presses and EMG samples are unsaved and offers to retry, to
///   save the whole run to another file, or to discard them knowingly (the run is then marked
///   aborted with what was lost, or, if even that cannot be written, the next start marks it
///   interrupted, and the question says so). --quit-after cannot ask: it retries once, then
///   discards, says on stderr what was lost and exits with kExitDataLost.
/// - With --review only the review window opens, and closing it ends the application; no study
///   database or consent store is opened or created.
/// - No window outlives the application's session: all close when it ends.
///
/// GUI thread only. Build it after the QApplication, then call exec().
class StudioApplication : public QObject {
  Q_OBJECT

 public:
  /// exec()'s status when the session ended with steps that were never saved anywhere, or
  /// when --autostart's session could not start.
  static constexpr int kExitDataLost = 3;

  explicit StudioApplication(StudioOptions options, QObject* parent = nullptr);
  ~StudioApplication() override;

  /// Opens the stores and the windows the options ask for. Returns false when the start cannot
  /// go on, after saying why on stderr and in a message box.
  bool start();
  /// start(), then the event loop; returns the exit code (1 when the start failed,
  /// kExitDataLost when steps were lost).
  int exec();

  MainWindow* mainWindow() const { return m_main.get(); }
  StudyRunner* studyRunner() const { return m_runner; }
  ReviewWindow* reviewWindow() const { return m_review; }
  store::StudyDatabase* database() const { return m_database.get(); }
  store::ConsentStore* consentStore() const { return m_consent.get(); }

  /// Opens (or raises) the study runner.
  void openStudyRunner();
  /// Opens (or raises) the review window, on `path` unless it is empty.
  void openReview(const QString& path);
  /// Asks for a folder and exports the study database to it as CSV.
  void exportToCsv();
  /// What closing the main window does: true when the application may end now (after a run
  /// was stopped with the experimenter's agreement, or when nothing was at stake).
  bool mayQuit();
  /// What closing the study runner does: true when it may close.
  bool mayCloseRunner();

 signals:
  /// The application's session is over: every window has been closed.
  void finished();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool openStores();
  bool loadParameters(MainWindowOptions& windowOptions);
  void buildMainWindow();
  void showStartMessages(int interrupted);
  void scheduleTimedQuit();
  enum class LiveRun { kNone, kStopped, kKept };
  /// With a live run: pauses it, asks `question`, and stops it or resumes it as answered.
  LiveRun confirmStoppingLiveRun(const QString& title, const QString& question);
  QString participantLeftText() const;
  /// Asks what to do with an ended run's unsaved data until it is settled; false: do not quit.
  bool settleUnsavedRun();
  void saveUnsavedRunElsewhere();
  void discardUnsavedRun();
  /// --quit-after's answer, with nobody to ask: one more try, then discard and say so.
  void settleUnsavedRunUnattended();
  QString unsavedText() const;
  void closeEverything();
  void printTiming() const;
  bool failStart(const QString& message);

  StudioOptions m_options;
  std::unique_ptr<store::StudyDatabase> m_database;
  std::unique_ptr<store::ConsentStore> m_consent;
  std::unique_ptr<MainWindow> m_main;
  QPointer<StudyRunner> m_runner;
  QPointer<ReviewWindow> m_review;
  int m_interrupted = 0;
  QString m_lost;  // what was lost for good (or never started), for stderr and the exit status
  bool m_ending = false;
  QElapsedTimer m_wall;
};

/// Parses the command line in the language it chooses (installing that translation).
StudioCommandLine readCommandLine(const QStringList& arguments);
/// Prints the command line's --help or --version text. For main(), under a QCoreApplication:
/// no display is needed. Returns the exit code.
int printCommandLineText(const QStringList& arguments);
/// Says why the command line cannot be used, on stderr and in a message box; returns 2.
int refuseCommandLine(const QString& error);

}  // namespace ui
}  // namespace acrl

#include "ui/application/studio_application.h"

#include <time.h>

#include <QApplication>
#include <QCloseEvent>
#include <QFileDialog>
#include <QMessageBox>
#include <QPushButton>
#include <QStandardPaths>
#include <QStringList>
#include <QTimer>
#include <cstdio>
#include <tuple>

#include "core/io/text_file.h"
#include "core/store/consent_store.h"
#include "core/store/export_folder.h"
#include "core/store/study_database.h"
#include "core/study/live_parameters.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/i18n/translations.h"
#include "ui/main_window/main_window.h"
#include "ui/preferences/studio_settings.h"
#include "ui/review/review_window.h"
#include "ui/study/study_runner.h"

namespace acrl {
namespace ui {

StudioApplication::StudioApplication(StudioOptions options, QObject* parent)
    : QObject(parent), m_options(std::move(options)) {
  QApplication::setQuitOnLastWindowClosed(false);  // this object decides when the session ends
}

StudioApplication::~StudioApplication() { closeEverything(); }

bool StudioApplication::failStart(const QString& message) {
  std::fprintf(stderr, "acrl-studio: %s\n", qPrintable(message));
  QMessageBox::critical(nullptr, tr("ACRL Studio"), message);
  return false;
}

bool StudioApplication::start() {
  m_wall.start();
  if (!m_options.reviewPath.isEmpty()) {
    openReview(m_options.reviewPath);
    scheduleTimedQuit();  // --quit-after and --screenshot hold for the review alone too
    return true;
  }
  MainWindowOptions windowOptions;
  // a database that cannot be written here may have been opened for review instead
  if (!loadParameters(windowOptions) || !openStores()) return !m_review.isNull();
  windowOptions.conditionCode = m_options.conditionCode;
  windowOptions.seed = m_options.seed;
  windowOptions.version = QCoreApplication::applicationVersion();
  std::tie(windowOptions.rewardKey, windowOptions.punishKey) =
      StudioSettings().feedbackKeysOrDefault();
  m_main = std::make_unique<MainWindow>(*m_database, new EmgSourcePanel(m_options.emgSource),
                                        windowOptions);
  buildMainWindow();
  showStartMessages(m_interrupted);
  scheduleTimedQuit();
  return true;
}

bool StudioApplication::loadParameters(MainWindowOptions& windowOptions) {
  QString source = m_options.paramsFile;
  try {
    // sessions people watch run the Simbody arm unless the file chooses another
    windowOptions.params = m_options.paramsFile.isEmpty()
                               ? liveDefaults()
                               : liveParameters(readTextFile(m_options.paramsFile.toStdString()));
    for (const QString& kv : m_options.parameterSets) {
      source = "--set " + kv;
      const qsizetype eq = kv.indexOf('=');
      windowOptions.params.set(kv.left(eq).toStdString(), kv.mid(eq + 1).toStdString());
    }
    const std::vector<std::string> problems = windowOptions.params.validate();
    if (problems.empty()) return true;
    QString text;
    for (const std::string& p : problems) text += QString::fromStdString(p) + '\n';
    return failStart(tr("The parameters cannot be used:\n%1").arg(text.trimmed()));
  } catch (const std::exception& e) {
    return failStart(
        tr("Cannot use the parameters (%1):\n%2")
            .arg(source.isEmpty() ? tr("defaults") : source, QString::fromStdString(e.what())));
  }
}

bool StudioApplication::openStores() {
  try {
    m_database = std::make_unique<store::StudyDatabase>(m_options.databasePath.toStdString());
    m_interrupted = m_database->markInterruptedRuns();
  } catch (const store::StoreError& e) {
    // held by another program, or read-only here: it can still be reviewed
    const bool reviewable = dynamic_cast<const store::DatabaseInUseError*>(&e) ||
                            dynamic_cast<const store::ReadOnlyStoreError*>(&e);
    if (!reviewable)
      return failStart(tr("Cannot open the study database %1:\n%2")
                           .arg(m_options.databasePath, QString::fromStdString(e.what())));
    std::fprintf(stderr, "acrl-studio: %s\n", e.what());
    QMessageBox box(QMessageBox::Warning, tr("ACRL Studio"),
                    tr("The study database cannot be opened for sessions here:\n%1")
                        .arg(QString::fromStdString(e.what())));
    QPushButton* review = box.addButton(tr("Open for review"), QMessageBox::AcceptRole);
    box.addButton(tr("Quit"), QMessageBox::RejectRole);
    box.exec();
    if (box.clickedButton() == review) openReview(m_options.databasePath);  // read-only
    return false;
  } catch (const std::exception& e) {
    return failStart(tr("Cannot open the study database %1:\n%2")
                         .arg(m_options.databasePath, QString::fromStdString(e.what())));
  }
  try {
    m_consent = std::make_unique<store::ConsentStore>(m_options.consentPath.toStdString());
    if (!m_consent->permissionWarning().empty()) {
      std::fprintf(stderr, "acrl-studio: %s\n", m_consent->permissionWarning().c_str());
      auto* box =
          new QMessageBox(QMessageBox::Warning, tr("Consent records"),
                          QString::fromStdString(m_consent->permissionWarning()), QMessageBox::Ok);
      box->setAttribute(Qt::WA_DeleteOnClose);
      box->open();  // not modal to the event loop: the start goes on behind it
    }
  } catch (const std::exception& e) {
    return failStart(tr("Cannot open the consent records %1:\n%2")
                         .arg(m_options.consentPath, QString::fromStdString(e.what())));
  }
  return true;
}

void StudioApplication::buildMainWindow() {
  MainWindow* window = m_main.get();
  window->installEventFilter(this);
  connect(window, &MainWindow::studyRunnerRequested, this, &StudioApplication::openStudyRunner);
  connect(window, &MainWindow::reviewRequested, this, &StudioApplication::openReview);
  connect(window, &MainWindow::exportRequested, this, &StudioApplication::exportToCsv);
  window->show();
  if (m_options.participantWindow) window->showParticipantWindow();
  if (m_options.autostart)
    QTimer::singleShot(0, window, [this, window] {
      // the window said why in a box; a timed or scripted start says so where it is read too
      if (!window->startSession()) m_lost = tr("--autostart: the session did not start");
    });
}

void StudioApplication::showStartMessages(int interrupted) {
  if (interrupted <= 0) return;
  auto* box = new QMessageBox(
      QMessageBox::Information, tr("Interrupted runs"),
      tr("%n run(s) ended without being closed (the application stopped during them). They are "
         "marked interrupted; their steps up to the last second are kept.",
         nullptr, interrupted),
      QMessageBox::Ok, m_main.get());
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // not modal to the event loop: a timed run or a test goes on behind it
}

void StudioApplication::scheduleTimedQuit() {
  if (m_options.quitAfterS <= 0) return;
  QTimer::singleShot(static_cast<int>(m_options.quitAfterS * 1000), this, [this] {
    // the main window, or the review window when it was opened alone
    QWidget* const shown = m_main ? static_cast<QWidget*>(m_main.get()) : m_review.data();
    if (!m_options.screenshotPath.isEmpty() &&
        (!shown || !shown->grab().save(m_options.screenshotPath)))
      std::fprintf(stderr, "acrl-studio: cannot save %s\n", qPrintable(m_options.screenshotPath));
    if (m_main) {
      m_main->controller().stop();
      settleUnsavedRunUnattended();
    }
    closeEverything();
  });
}

void StudioApplication::openStudyRunner() {
  if (!m_main) return;
  if (!m_runner) {
    m_runner = new StudyRunner(*m_main, *m_consent, chosenLanguage(m_options));
    m_runner->setAttribute(Qt::WA_DeleteOnClose);
    m_runner->installEventFilter(this);
  }
  m_runner->show();
  m_runner->raise();
  m_runner->activateWindow();
}

void StudioApplication::openReview(const QString& path) {
  if (!m_review) {
    m_review = new ReviewWindow;
    m_review->setAttribute(Qt::WA_DeleteOnClose);
    m_review->installEventFilter(this);
  }
  m_review->show();
  m_review->raise();
  if (!path.isEmpty()) m_review->openDatabase(path);
}

void StudioApplication::exportToCsv() {
  QWidget* parent = m_main.get();
  const QString dir = QFileDialog::getExistingDirectory(parent, tr("Export the study database to"));
  if (dir.isEmpty() || !m_database) return;
  bool force = false;
  try {
    store::checkExportDir(dir.toStdString(), false);
  } catch (const std::exception&) {
    if (QMessageBox::question(
            parent, tr("Export"),
            tr("%1 already holds files. Replace the export files in it?").arg(dir)) !=
        QMessageBox::Yes)
      return;
    force = true;
  }
  std::string kept;  // after a failure: what became of the folder
  try {
    // written beside the folder and swapped in once whole: a full disk keeps the old export
    const store::FolderExport done =
        store::exportStudyInto(*m_database, 0, dir.toStdString(), force, "acrl-studio", &kept);
    QStringList lines;
    lines << tr("Exported %1 runs and %2 steps to %3.")
                 .arg(done.summary.runs)
                 .arg(done.summary.steps)
                 .arg(dir);
    for (const std::string& note : done.leftovers) lines << QString::fromStdString(note);
    QMessageBox::information(parent, tr("Export"), lines.join("\n"));
  } catch (const std::exception& e) {
    QString text = QString::fromStdString(e.what());
    if (!kept.empty()) text += "\n" + QString::fromStdString(kept);
    QMessageBox::warning(parent, tr("Export"), text);
  }
}

StudioApplication::LiveRun StudioApplication::confirmStoppingLiveRun(const QString& title,
                                                                     const QString& question) {
  SessionController& controller = m_main->controller();
  const SessionState state = controller.status().state;
  if (!controller.hasSession() ||
      (state != SessionState::kRunning && state != SessionState::kPaused))
    return LiveRun::kNone;
  // the run must not go on unseen while the experimenter reads the question
  const bool wasRunning = state == SessionState::kRunning;
  if (wasRunning) controller.pause();
  QMessageBox box(QMessageBox::Warning, title, question, QMessageBox::NoButton, m_main.get());
  QPushButton* stop = box.addButton(tr("Stop the run"), QMessageBox::DestructiveRole);
  QPushButton* keep = box.addButton(tr("Keep running"), QMessageBox::RejectRole);
  box.setDefaultButton(keep);
  box.exec();
  if (box.clickedButton() != stop) {
    if (wasRunning) controller.resume();
    return LiveRun::kKept;
  }
  controller.stop();
  return LiveRun::kStopped;
}

QString StudioApplication::participantLeftText() const {
  if (!m_runner || m_runner->participantId() == 0) return {};
  const int next = m_database->nextPosition(m_runner->participantId());
  if (next < 0) return {};
  return tr("\n\nParticipant %1 can resume later at part %2 of 3.")
      .arg(QString::fromStdString(m_database->participant(m_runner->participantId()).code))
      .arg(next + 1);
}

bool StudioApplication::mayQuit() {
  if (!m_main) return true;
  const LiveRun run = confirmStoppingLiveRun(
      tr("Quit during a run?"),
      tr("A run is live; it is paused while you decide. Quitting stops it and saves it as "
         "aborted, with every step taken so far.") +
          participantLeftText());
  if (run == LiveRun::kKept) return false;
  // a stopped run, or one that ended before, may hold steps the database did not take
  if (m_main->controller().unsaved()) return settleUnsavedRun();
  if (run == LiveRun::kStopped) return true;
  // between parts nothing is lost, but the participant is left part-way: say so once
  if (!m_runner ||
      m_runner->workflow().quitMeaning() != QuitMeaning::kLeavesParticipantUnfinished ||
      participantLeftText().isEmpty())
    return true;
  return QMessageBox::question(m_main.get(), tr("Quit during a participant's session?"),
                               tr("Quit ACRL Studio now?") + participantLeftText(),
                               QMessageBox::Yes | QMessageBox::No,
                               QMessageBox::No) == QMessageBox::Yes;
}

QString StudioApplication::unsavedText() const {
  const std::optional<UnsavedRun> u = m_main->controller().unsaved();
  if (!u) return {};
  return tr("%1 of its %2 steps, %3 presses, %4 raw EMG samples and %5 notes")
      .arg(u->steps)
      .arg(u->stepsTaken)
      .arg(u->presses)
      .arg(u->emgSamples)
      .arg(u->notes);
}

bool StudioApplication::settleUnsavedRun() {
  SessionController& controller = m_main->controller();
  while (const std::optional<UnsavedRun> u = controller.unsaved()) {
    QMessageBox box(QMessageBox::Warning, tr("Steps not saved"),
                    tr("Run %1 has ended, but the study database could not take %2:\n%3\n\n"
                       "They are only in memory. Retry once the disk has room, save the whole "
                       "run to another file, or discard them knowingly.")
                        .arg(u->runId)
                        .arg(unsavedText(), QString::fromStdString(u->error)),
                    QMessageBox::NoButton, m_main.get());
    box.setObjectName("unsavedQuestion");
    QPushButton* retry = box.addButton(tr("Retry"), QMessageBox::AcceptRole);
    QPushButton* elsewhere = box.addButton(tr("Save to another file…"), QMessageBox::ActionRole);
    QPushButton* discard = box.addButton(tr("Discard them"), QMessageBox::DestructiveRole);
    QPushButton* stay = box.addButton(tr("Don't quit"), QMessageBox::RejectRole);
    retry->setObjectName("unsavedRetry");
    elsewhere->setObjectName("unsavedSaveElsewhere");
    discard->setObjectName("unsavedDiscard");
    stay->setObjectName("unsavedStay");
    box.setDefaultButton(retry);
    box.setEscapeButton(stay);
    box.exec();
    if (box.clickedButton() == retry)
      controller.retrySaving();  // if it fails again, the question comes back with the error
    else if (box.clickedButton() == elsewhere)
      saveUnsavedRunElsewhere();
    else if (box.clickedButton() == discard)
      discardUnsavedRun();
    else
      return false;
  }
  return true;
}

void StudioApplication::saveUnsavedRunElsewhere() {
  SessionController& controller = m_main->controller();
  const std::optional<UnsavedRun> u = controller.unsaved();
  QFileDialog dialog(m_main.get(), tr("Save the whole run to a new study database"));
  dialog.setObjectName("saveRunElsewhere");
  dialog.setOption(QFileDialog::DontUseNativeDialog);
  dialog.setAcceptMode(QFileDialog::AcceptSave);
  dialog.setNameFilter(tr("Study databases (*.sqlite)"));
  // another disk, most likely: the study database's own is full
  dialog.setDirectory(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation));
  dialog.selectFile(QString("run-%1.sqlite").arg(u->runId));
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return;
  const QString path = dialog.selectedFiles().front();
  bool statusWritten = false;
  try {
    const std::int64_t id = controller.saveRunElsewhere(path.toStdString(), &statusWritten);
    const QString said = tr("The whole run (%1 steps) is saved as run %2 of %3.")
                             .arg(u->stepsTaken)
                             .arg(id)
                             .arg(path);
    std::fprintf(stderr, "acrl-studio: %s\n", qPrintable(said));
    QMessageBox::information(
        m_main.get(), tr("Run saved to another file"),
        said + "\n\n" +
            (statusWritten
                 ? tr("The study database marks run %1 aborted, saying where it went.")
                       .arg(u->runId)
                 : tr("The study database could not take even the run's status: it will show "
                      "run %1 as interrupted when it is next opened.")
                       .arg(u->runId)));
  } catch (const std::exception& e) {
    QMessageBox::warning(m_main.get(), tr("Run not saved"),
                         tr("Cannot save the run to %1:\n%2\nNothing was dropped.")
                             .arg(path, QString::fromStdString(e.what())));
  }
}

void StudioApplication::discardUnsavedRun() {
  const std::optional<UnsavedRun> u = m_main->controller().unsaved();
  const QString lost = unsavedText();
  const bool statusWritten = m_main->controller().discardUnsaved();
  m_lost = tr("run %1: %2 were not saved and were discarded").arg(u->runId).arg(lost);
  QMessageBox::information(
      m_main.get(), tr("Steps discarded"),
      tr("Discarded %1 of run %2.").arg(lost).arg(u->runId) + "\n\n" +
          (statusWritten ? tr("The study database marks the run aborted, naming what was lost.")
                         : tr("The study database could not take even the run's status: it will "
                              "show run %1 as interrupted when it is next opened.")
                               .arg(u->runId)));
}

void StudioApplication::settleUnsavedRunUnattended() {
  if (!m_main) return;
  SessionController& controller = m_main->controller();
  if (!controller.unsaved() || controller.retrySaving()) return;
  const std::optional<UnsavedRun> u = controller.unsaved();
  const QString lost = unsavedText();
  const bool statusWritten = controller.discardUnsaved();
  m_lost = tr("run %1: %2 were not saved (%3) and are lost; %4")
               .arg(u->runId)
               .arg(lost, QString::fromStdString(u->error),
                    statusWritten ? tr("the run is marked aborted, naming what was lost")
                                  : tr("its status could not be written either, so the next "
                                       "start marks it interrupted"));
}

bool StudioApplication::mayCloseRunner() {
  if (!m_main) return true;
  return confirmStoppingLiveRun(
             tr("Close the study runner during a part?"),
             tr("A part is live; it is paused while you decide. Closing the study runner stops "
                "it and saves it as aborted, with every step taken so far.") +
                 participantLeftText()) != LiveRun::kKept;
}

bool StudioApplication::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::Close || m_ending) return QObject::eventFilter(watched, event);
  const bool isMain = m_main && watched == m_main.get();
  const bool isRunner = m_runner && watched == m_runner.data();
  const bool isLoneReview = !m_main && m_review && watched == m_review.data();
  if ((isMain && !mayQuit()) || (isRunner && !mayCloseRunner())) {
    event->ignore();
    return true;
  }
  if (isMain || isLoneReview) QTimer::singleShot(0, this, &StudioApplication::closeEverything);
  return QObject::eventFilter(watched, event);
}

void StudioApplication::closeEverything() {
  if (m_ending) return;
  m_ending = true;
  if (m_main) m_main->controller().stop();
  if (m_runner) delete m_runner.data();
  if (m_review) delete m_review.data();
  if (m_main) {
    if (m_main->participantWindow()) m_main->participantWindow()->close();
    m_main->hide();
  }
  emit finished();
  QCoreApplication::quit();
}

int StudioApplication::exec() {
  if (!start()) return 1;
  const int code = QApplication::exec();
  if (m_options.printTiming && m_main) printTiming();
  if (m_lost.isEmpty()) return code;
  std::fprintf(stderr, "acrl-studio: %s\n", qPrintable(m_lost));
  return kExitDataLost;
}

void StudioApplication::printTiming() const {
  timespec gui{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &gui);
  const double guiCpuS = static_cast<double>(gui.tv_sec) + 1e-9 * static_cast<double>(gui.tv_nsec);
  const double wallS = static_cast<double>(m_wall.elapsed()) / 1000.0;
  const StepTimingSummary t = m_main->controller().timing();
  std::printf(
      "steps %lld in %.1f s; |step start - deadline|: p50 %.3f ms, p99 %.3f ms, max %.3f ms\n",
      static_cast<long long>(t.steps), t.wallS, t.p50Ms, t.p99Ms, t.maxMs);
  std::printf("presses %lld, longest press-to-step %.1f ms\n", static_cast<long long>(t.presses),
              t.pressLatencyMaxMs);
  std::printf("CPU: runner thread %.1f %% of one core, GUI thread %.1f %%\n",
              t.wallS > 0 ? 100.0 * t.runnerCpuS / t.wallS : 0.0,
              wallS > 0 ? 100.0 * guiCpuS / wallS : 0.0);
}

StudioCommandLine readCommandLine(const QStringList& arguments) {
  // the language first, so that the help and the errors are in it
  const StudioCommandLine first = parseStudioCommandLine(arguments);
  const QString language = chosenLanguage(first.options);
  if (!installTranslations(language) && !first.options.language.isEmpty())
    std::fprintf(stderr, "acrl-studio: no translation for \"%s\"; using English\n",
                 qPrintable(language));
  return parseStudioCommandLine(arguments);
}

int printCommandLineText(const QStringList& arguments) {
  const StudioCommandLine line = readCommandLine(arguments);
  if (!line.error.isEmpty()) {
    std::fprintf(stderr, "acrl-studio: %s\n", qPrintable(line.error));
    return 2;
  }
  std::fputs(qPrintable(line.text), stdout);
  return 0;
}

int refuseCommandLine(const QString& error) {
  std::fprintf(stderr, "acrl-studio: %s\n", qPrintable(error));
  QMessageBox::critical(nullptr, QObject::tr("ACRL Studio"),
                        QObject::tr("ACRL Studio cannot start:\n%1").arg(error));
  return 2;
}

}  // namespace ui
}  // namespace acrl

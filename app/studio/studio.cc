#include "app/studio/studio.h"

#include <time.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QSettings>
#include <QTimer>
#include <cstdio>

#include "core/io/text_file.h"
#include "core/store/consent_store.h"
#include "core/store/study_database.h"
#include "core/store/study_export.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/main_window/main_window.h"
#include "ui/review/review_window.h"
#include "ui/study/study_runner.h"

namespace acrl::studio {

int runStudio(const StudioOptions& options) {
  ui::MainWindowOptions windowOptions;
  windowOptions.conditionCode = options.conditionCode;
  windowOptions.seed = options.seed;
  windowOptions.version = QCoreApplication::applicationVersion();
  try {
    if (!options.paramsFile.isEmpty()) {
      const std::string text = readTextFile(options.paramsFile.toStdString());
      windowOptions.params = text.find('{') != std::string::npos
                                 ? Parameters::fromJson(parseJson(text))
                                 : Parameters::fromKeyValue(text);
    }
  } catch (const std::exception& e) {
    QMessageBox::critical(nullptr, QObject::tr("ACRL Studio"),
                          QObject::tr("Cannot use the parameters file %1:\n%2")
                              .arg(options.paramsFile, QString::fromStdString(e.what())));
    return 1;
  }
  const QSettings settings;
  windowOptions.rewardKey = QKeySequence(
      settings.value("feedback/rewardKey", windowOptions.rewardKey.toString()).toString());
  windowOptions.punishKey = QKeySequence(
      settings.value("feedback/punishKey", windowOptions.punishKey.toString()).toString());

  std::unique_ptr<store::StudyDatabase> database;
  int interrupted = 0;
  try {
    database = std::make_unique<store::StudyDatabase>(options.databasePath.toStdString());
    interrupted = database->markInterruptedRuns();
  } catch (const store::StoreError& e) {
    QMessageBox::critical(
        nullptr, QObject::tr("ACRL Studio"),
        QObject::tr("Cannot open the study database:\n%1").arg(QString::fromStdString(e.what())));
    return 1;
  }

  std::unique_ptr<store::ConsentStore> consent;
  try {
    consent = std::make_unique<store::ConsentStore>(options.consentPath.toStdString());
  } catch (const store::StoreError& e) {
    QMessageBox::critical(
        nullptr, QObject::tr("ACRL Studio"),
        QObject::tr("Cannot open the consent records:\n%1").arg(QString::fromStdString(e.what())));
    return 1;
  }

  auto* emgPanel = new ui::EmgSourcePanel(options.emgSource);
  ui::MainWindow window(*database, emgPanel, windowOptions);
  // Study > Run a study...: the guided sequence, in a window of its own
  QPointer<ui::StudyRunner> runner;
  // before Help, which stays last
  auto* studyMenu = new QMenu(QObject::tr("S&tudy"), &window);
  const QList<QAction*> menus = window.menuBar()->actions();
  window.menuBar()->insertMenu(menus.isEmpty() ? nullptr : menus.back(), studyMenu);
  studyMenu->addAction(QObject::tr("&Run a study…"), &window, [&] {
    if (!runner) {
      runner = new ui::StudyRunner(window, *consent, chosenLanguage(options));
      runner->setAttribute(Qt::WA_DeleteOnClose);
    }
    runner->show();
    runner->raise();
  });
  QPointer<ui::ReviewWindow> review;
  const auto openReview = [&](const QString& path) {
    if (!review) {
      review = new ui::ReviewWindow;
      review->setAttribute(Qt::WA_DeleteOnClose);
    }
    review->show();
    review->raise();
    if (!path.isEmpty()) review->openDatabase(path);
  };
  studyMenu->addAction(QObject::tr("Re&view this database"), &window,
                       [&] { openReview(QString::fromStdString(database->path())); });
  studyMenu->addAction(QObject::tr("Review &another database…"), &window, [&] { openReview({}); });
  studyMenu->addAction(QObject::tr("&Export to CSV…"), &window, [&] {
    const QString dir =
        QFileDialog::getExistingDirectory(&window, QObject::tr("Export the study database to"));
    if (dir.isEmpty()) return;
    bool force = false;
    try {
      store::checkExportDir(dir.toStdString(), false);
    } catch (const std::exception&) {
      force =
          QMessageBox::question(
              &window, QObject::tr("Export"),
              QObject::tr("%1 already holds files. Replace the export files in it?").arg(dir)) ==
          QMessageBox::Yes;
      if (!force) return;
    }
    try {
      const store::ExportSummary done = store::exportStudy(*database, 0, dir.toStdString(), force);
      QMessageBox::information(&window, QObject::tr("Export"),
                               QObject::tr("Exported %1 runs and %2 steps to %3.")
                                   .arg(done.runs)
                                   .arg(done.steps)
                                   .arg(dir));
    } catch (const std::exception& e) {
      QMessageBox::warning(&window, QObject::tr("Export"), QString::fromStdString(e.what()));
    }
  });
  window.show();
  if (!options.reviewPath.isEmpty()) openReview(options.reviewPath);
  if (interrupted > 0)
    QMessageBox::information(
        &window, QObject::tr("Interrupted runs"),
        QObject::tr("%n run(s) ended without being closed (the application stopped during "
                    "them). They are marked interrupted; their steps up to the last "
                    "second are kept.",
                    nullptr, interrupted));
  if (options.participantWindow) window.showParticipantWindow();
  if (options.autostart) QTimer::singleShot(0, &window, [&window] { window.startSession(); });
  if (options.quitAfterS > 0) {
    QTimer::singleShot(static_cast<int>(options.quitAfterS * 1000), &window, [&window, &options] {
      if (!options.screenshotPath.isEmpty() && !window.grab().save(options.screenshotPath))
        std::fprintf(stderr, "acrl-studio: cannot save %s\n", qPrintable(options.screenshotPath));
      window.controller().stop();
      QApplication::quit();
    });
  }
  QElapsedTimer wall;
  wall.start();
  const int code = QApplication::exec();
  if (options.printTiming) {
    timespec gui{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &gui);
    const double guiCpuS =
        static_cast<double>(gui.tv_sec) + 1e-9 * static_cast<double>(gui.tv_nsec);
    const double wallS = static_cast<double>(wall.elapsed()) / 1000.0;
    const StepTimingSummary t = window.controller().timing();
    std::printf(
        "steps %lld in %.1f s; |step start - deadline|: p50 %.3f ms, p99 %.3f ms, max %.3f ms\n",
        static_cast<long long>(t.steps), t.wallS, t.p50Ms, t.p99Ms, t.maxMs);
    std::printf("presses %lld, longest press-to-step %.1f ms\n", static_cast<long long>(t.presses),
                t.pressLatencyMaxMs);
    std::printf("CPU: runner thread %.1f %% of one core, GUI thread %.1f %%\n",
                t.wallS > 0 ? 100.0 * t.runnerCpuS / t.wallS : 0.0,
                wallS > 0 ? 100.0 * guiCpuS / wallS : 0.0);
  }
  return code;
}

}  // namespace acrl::studio

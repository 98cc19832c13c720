// The review window: scrubbing to step N shows step N's logged angles in the arm view and at
// the plots' cursor; a click on the timeline jumps to the clicked step; play advances at the
// chosen speed; unfinished runs are flagged; damaged files give a message, and what can be read
// is shown. The run list is shown before the analyses arrive; metrics stored with a run are
// shown at once, and those of a run ended without them arrive from the background.
#include <qcustomplot.h>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>

#include "core/store/study_database.h"
#include "core/study/metrics.h"
#include "tests/analysis/synthetic_study.h"
#include "ui/arm_view/arm_view.h"
#include "ui/figures/figure_layout.h"
#include "ui/i18n/translations.h"
#include "ui/live_plots/live_plots.h"
#include "ui/review/analyses_pane.h"
#include "ui/review/replay_pane.h"
#include "ui/review/review_window.h"
#include "ui/review/run_browser.h"
#include "ui/review/timeline_slider.h"

using namespace acrl;

namespace {

StepRecord recordAt(std::int64_t t) {
  StepRecord r;
  r.step = t;
  r.timeS = 0.03 * static_cast<double>(t);
  r.targetRad = 0.35 + 0.0001 * static_cast<double>(t);
  r.learnerRad = 1.0 - 0.0002 * static_cast<double>(t % 1000);  // distinct per step
  r.errorRad = r.learnerRad - r.targetRad;
  r.emg = 0.5;
  return r;
}

// Value of the named graph's last point (the cursor's).
double lastValue(QCustomPlot* plot, const QString& name) {
  for (int g = 0; g < plot->graphCount(); ++g)
    if (plot->graph(g)->name() == name && !plot->graph(g)->data()->isEmpty())
      return (plot->graph(g)->data()->constEnd() - 1)->value;
  return std::nan("");
}

constexpr int kStepsColumn = 3;  // the run list's "Steps"
constexpr int kMaeColumn = 4;    // the run list's "MAE (rad)"

QString maeOf(const std::vector<StepRecord>& steps) {
  return QString::number(computeMetrics(steps, Parameters()).mae, 'f', 4);
}

}  // namespace

class ReviewWindowTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  QString m_path;
  std::int64_t m_complete = 0, m_interrupted = 0;
  std::vector<StepRecord> m_steps;

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_path = m_dir.filePath("study.sqlite");
    store::StudyDatabase db(m_path.toStdString());
    store::RunInfo info;
    info.condition = "simCF";
    info.parametersJson = Parameters().toJson().dump();
    info.softwareVersion = "test";
    info.arm = "kinematic";
    info.emgSource = "simulated";
    info.feedbackSource = "simulated trainer";
    info.stepsPlanned = 3000;
    m_complete = db.createRun(info);
    std::vector<StepRecord> steps;
    for (int t = 0; t < 3000; ++t) steps.push_back(recordAt(t));
    m_steps = steps;
    db.append(m_complete, steps, {{1.0, 0.3, 10, false, 0.31}}, {});
    db.finishRun(m_complete, store::RunStatus::kComplete);
    m_interrupted = db.createRun(info);
    db.append(m_interrupted, std::vector<StepRecord>(steps.begin(), steps.begin() + 500), {}, {});
    db.markInterruptedRuns();
  }

  void scrubbingToAStepShowsItsLoggedAngles() {
    ui::ReviewWindow w;
    w.show();
    QVERIFY(w.openDatabase(m_path));
    QVERIFY(w.openRun(m_complete));
    for (std::int64_t n : {0, 1234, 2999}) {
      w.scrubTo(n);
      QCOMPARE(w.cursor(), n);
      const StepRecord expected = recordAt(n);
      QCOMPARE(w.armView()->scene().leftFlexionRad, expected.learnerRad);
      QCOMPARE(w.armView()->scene().rightFlexionRad, expected.targetRad);
      QCOMPARE(lastValue(w.plots()->plot(), "learner (left elbow)"), expected.learnerRad);
      QCOMPARE(lastValue(w.plots()->plot(), "target (right elbow)"), expected.targetRad);
    }
    w.scrubTo(99999);
    QCOMPARE(w.cursor(), std::int64_t(2999));
  }

  void aClickOnTheTimelineJumpsToTheClickedStep() {
    ui::ReviewWindow w;
    w.resize(1400, 860);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openDatabase(m_path));
    QVERIFY(w.openRun(m_complete));
    ui::TimelineSlider* timeline = w.replayPane()->timeline();
    QStyleOptionSlider option;
    option.initFrom(timeline);
    option.orientation = Qt::Horizontal;
    option.minimum = timeline->minimum();
    option.maximum = timeline->maximum();
    option.sliderPosition = timeline->value();
    const QRect groove = timeline->style()->subControlRect(QStyle::CC_Slider, &option,
                                                           QStyle::SC_SliderGroove, timeline);
    const QRect handle = timeline->style()->subControlRect(QStyle::CC_Slider, &option,
                                                           QStyle::SC_SliderHandle, timeline);
    const int span = groove.width() - handle.width();
    QVERIFY(span > 100);
    for (double at : {0.75, 0.3}) {
      // the handle's centre runs from groove.x + handle/2 over `span` pixels for steps 0..2999
      const int x = groove.x() + handle.width() / 2 + static_cast<int>(at * span);
      const double expected = at * 2999.0;
      QTest::mouseClick(timeline, Qt::LeftButton, {}, QPoint(x, timeline->height() / 2));
      QVERIFY2(std::abs(static_cast<double>(w.cursor()) - expected) <= 2999.0 / span + 1,
               qPrintable(QString("clicked at %1 of the timeline: step %2, expected about %3")
                              .arg(at)
                              .arg(w.cursor())
                              .arg(expected)));
      QCOMPARE(w.armView()->scene().leftFlexionRad, recordAt(w.cursor()).learnerRad);
    }
  }

  void storedMetricsAreShownAtOnceAndMissingOnesArriveFromTheBackground() {
    ui::ReviewWindow w;
    QVERIFY(w.openDatabase(m_path));
    // the complete run ended with its metrics stored: shown without reading its steps
    QTreeWidgetItem* complete = w.runBrowser()->itemOf(m_complete);
    QVERIFY(complete);
    QCOMPARE(complete->text(kMaeColumn), maeOf(m_steps));
    QCOMPARE(complete->text(kStepsColumn), QString::number(m_steps.size()));
    // the interrupted run never ended, so neither its steps nor its metrics were stored: they are
    // counted and computed on a worker, delivered through the event loop
    QTreeWidgetItem* interrupted = w.runBrowser()->itemOf(m_interrupted);
    QVERIFY(interrupted);
    QCOMPARE(w.metricsPending(), 1);
    QCOMPARE(interrupted->text(kStepsColumn), QString("counting…"));
    QCOMPARE(interrupted->text(kMaeColumn), QString("computing…"));
    const std::vector<StepRecord> first500(m_steps.begin(), m_steps.begin() + 500);
    QTRY_COMPARE_WITH_TIMEOUT(interrupted->text(kMaeColumn), maeOf(first500), 10000);
    QCOMPARE(interrupted->text(kStepsColumn), QString("500"));
    QCOMPARE(w.metricsPending(), 0);
    // kept in memory only: the review opened the file read-only
    store::StudyDatabase db(m_path.toStdString(), store::StudyDatabase::OpenFor::kReading);
    QVERIFY(!db.run(m_interrupted).metrics);
  }

  void playAdvancesAtTheChosenSpeed() {
    ui::ReviewWindow w;
    QVERIFY(w.openDatabase(m_path));
    QVERIFY(w.openRun(m_complete));
    w.setSpeed(16);
    w.setPlaying(true);
    QTRY_VERIFY_WITH_TIMEOUT(w.cursor() >= 160, 5000);
    w.setPlaying(false);
    QCOMPARE(w.cursor() % 16, std::int64_t(0));  // 16 steps per tick
  }

  void anInterruptedRunOpensFlagged() {
    ui::ReviewWindow w;
    QVERIFY(w.openDatabase(m_path));
    QVERIFY(w.openRun(m_interrupted));
    QCOMPARE(w.records().size(), std::size_t(500));
    QVERIFY(w.metricsLabel()->text().contains("interrupted"));
  }

  void aDamagedFileGivesAMessageAndShowsWhatCanBeRead() {
    // a copy cut short: the first pages (the runs) are intact, the steps' later pages are gone
    const QString damaged = m_dir.filePath("damaged.sqlite");
    QFile::remove(damaged);
    QVERIFY(QFile::copy(m_path, damaged));
    {
      store::StudyDatabase checkpoint(m_path.toStdString());  // fold the WAL into the copy's source
    }
    QFile::remove(damaged);
    QVERIFY(QFile::copy(m_path, damaged));
    QFile file(damaged);
    QVERIFY(file.resize(file.size() / 2));
    ui::ReviewWindow w;
    const bool opened = w.openDatabase(damaged);
    QVERIFY(!w.problems().isEmpty());
    if (opened) QVERIFY(w.runList()->topLevelItemCount() > 0);
  }

  void theAnalysesTabDrawsTheSixFiguresAndTheStatistics() {
    const QString path = m_dir.filePath("synthetic.sqlite");
    {
      store::StudyDatabase db(path.toStdString());
      acrl::test::createSyntheticStudy(db);
    }
    ui::ReviewWindow w;
    w.resize(1400, 860);
    w.show();
    QVERIFY(w.openDatabase(path));
    // the run list is there before the analyses: they are computed in the background
    QVERIFY(w.runList()->topLevelItemCount() > 0);
    QVERIFY(!w.analysesReady());
    QVERIFY(w.analysesText().contains("Computing"));
    QTRY_VERIFY_WITH_TIMEOUT(w.analysesReady(), 20000);
    QCOMPARE(w.figures().size(), std::size_t(7));  // the paper's six and the scatter
    // the window's own figures, drawn at their cells' size, fit (ui/figures/figure_layout)
    w.findChild<QTabWidget*>()->setCurrentIndex(1);
    QTest::qWait(50);
    for (QCustomPlot* plot : w.figures()) {
      QVERIFY(plot->plottableCount() > 0);
      const QStringList problems = ui::figureLayoutProblems(*plot);
      QVERIFY2(problems.isEmpty(), qPrintable(problems.join('\n')));
    }
    QVERIFY(w.analysesText().contains("Friedman"));
    QVERIFY2(
        w.analysesText().contains(
            QString("MAE over the last %1 steps").arg(test::syntheticParameters().maeTailSteps)),
        qPrintable(w.analysesText()));
    // the README's picture of the analyses tab
    QVERIFY(w.grab().save(QString(ACRL_SCREENSHOT_DIR) + "/review-analyses.png"));
  }

  void aLinkOnTheStatisticsTabLeavesItAsItIs() {
    const QString path = m_dir.filePath("synthetic-links.sqlite");
    {
      store::StudyDatabase db(path.toStdString());
      acrl::test::createSyntheticStudy(db);
    }
    ui::ReviewWindow w;
    QVERIFY(w.openDatabase(path));
    QTRY_VERIFY_WITH_TIMEOUT(w.analysesReady(), 20000);
    QTextBrowser* statistics = w.analysesPane()->statistics();
    QVERIFY(statistics->toPlainText().contains("Friedman"));
    // the report's file list is not shown: the review writes no files to link to
    QVERIFY(!statistics->toHtml().contains("statistics.csv"));
    // a link activated there (from the keyboard here) is not followed in place, which would
    // replace the document with the (missing) file: a blank tab
    statistics->append("<a href=\"statistics.csv\">statistics.csv</a>");
    const QString withLink = statistics->toPlainText();
    w.show();
    w.analysesPane()->tabs()->setCurrentWidget(statistics);
    statistics->setFocus();
    QTest::keyClick(statistics, Qt::Key_Tab);  // to the link
    QVERIFY(statistics->textCursor().hasSelection());
    QTest::keyClick(statistics, Qt::Key_Return);
    QCOMPARE(statistics->toPlainText(), withLink);
    QVERIFY(statistics->source().isEmpty());
  }

  void aFileThatIsNotADatabaseIsReportedAndLeftAlone() {
    const QString notes = m_dir.filePath("notes.sqlite");
    { std::ofstream(notes.toStdString()) << "my notes\n"; }
    ui::ReviewWindow w;
    QVERIFY(!w.openDatabase(notes));
    QVERIFY(w.problems().join(" ").contains("notes.sqlite"));
    QFile f(notes);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), QByteArray("my notes\n"));
    QVERIFY(!w.openDatabase(m_dir.filePath("missing.sqlite")));
    QVERIFY(!QFile::exists(m_dir.filePath("missing.sqlite")));
  }

  // Last: it leaves the German translation installed. The statuses and the reasons the
  // application writes (in English, in the file) are shown in the reviewer's language; an
  // experimenter's own text stays as it is.
  void statusesAndTheApplicationsReasonsAreShownInTheReviewersLanguage() {
    QVERIFY(ui::installTranslations("de"));
    QCOMPARE(ui::RunBrowser::statusText(store::RunStatus::kInterrupted), QString("unterbrochen"));
    QCOMPARE(ui::RunBrowser::reasonText("the application ended during the run"),
             QString("die Anwendung wurde während des Durchgangs beendet"));
    QCOMPARE(ui::RunBrowser::reasonText("stopped by the experimenter at step 812"),
             QString("von der Versuchsleitung bei Schritt 812 gestoppt"));
    QVERIFY(ui::RunBrowser::reasonText("diverged at step 41 (v is not finite)").contains("41"));
    QVERIFY(!ui::RunBrowser::reasonText("diverged at step 41 (v is not finite)").startsWith("div"));
    QCOMPARE(ui::RunBrowser::reasonText("participant felt unwell"),
             QString("participant felt unwell"));
    ui::ReviewWindow w;
    w.resize(1280, 720);
    w.show();
    QVERIFY(w.openDatabase(m_path));
    QTreeWidgetItem* interrupted = w.runBrowser()->itemOf(m_interrupted);
    QVERIFY(interrupted);
    QCOMPARE(interrupted->text(2), QString("unterbrochen: die Anwendung wurde während des "
                                           "Durchgangs beendet"));
    QVERIFY(w.openRun(m_interrupted));
    QTest::qWait(100);
    QVERIFY(w.grab().save(QString(ACRL_SCREENSHOT_DIR) + "/review-runs-de.png"));
  }
};

QTEST_MAIN(ReviewWindowTest)
#include "test_review_window.moc"

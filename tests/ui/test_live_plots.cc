#include <qcustomplot.h>
#include <QCoreApplication>
#include <QDir>
#include <QSet>
#include <QSignalSpy>
#include <QtTest>

#include "core/study/conditions.h"
#include "core/study/run.h"
#include "ui/live_plots/live_plots.h"

using namespace acrl;

namespace {

// A record whose values are simple functions of the step, so a test can recompute them.
StepRecord record(std::int64_t step) {
  StepRecord r;
  r.step = step;
  r.targetRad = 0.3 + 0.001 * double(step % 800);
  r.learnerRad = 0.5;
  r.emg = 0.25;
  r.idealEmg = step % 800 >= 400 ? 1.0 : 0.0;
  r.rewardMdp = -0.2;
  r.rewardHuman = 0.01;
  return r;
}

std::vector<StepRecord> records(std::int64_t first, std::int64_t count) {
  std::vector<StepRecord> out;
  for (std::int64_t step = first; step < first + count; ++step) out.push_back(record(step));
  return out;
}

PressEvent press(std::int64_t step, double value) {
  PressEvent p;
  p.value = value;
  p.appliedStep = step;
  return p;
}

// The graph's value at `key`, or NaN when it holds no point there.
double valueAt(const QCPGraph* graph, double key) {
  for (const QCPGraphData& point : *graph->data())
    if (point.key == key) return point.value;
  return std::nan("");
}

QList<double> keys(const QCPGraph* graph) {
  QList<double> out;
  for (const QCPGraphData& point : *graph->data()) out.append(point.key);
  return out;
}

// The reward plot's marker graph (no line) whose markers are mostly green, or mostly red.
const QCPGraph* markerGraph(QCustomPlot* plot, bool green) {
  for (const QCPGraph* graph : plot->axisRect(2)->graphs()) {
    if (graph->lineStyle() != QCPGraph::lsNone) continue;
    const QColor c = graph->scatterStyle().brush().color();
    if (green ? c.green() > 2 * c.red() : c.red() > 2 * c.green()) return graph;
  }
  return nullptr;
}

// The angle plot's filled graph, whose fill runs down to the band's lower edge.
const QCPGraph* bandHigh(QCustomPlot* plot) {
  for (const QCPGraph* graph : plot->axisRect(0)->graphs())
    if (graph->channelFillGraph()) return graph;
  return nullptr;
}

void verifySharedXRange(QCustomPlot* plot, double lower, double upper) {
  QCOMPARE(plot->axisRects().size(), 3);
  for (const QCPAxisRect* rect : plot->axisRects()) {
    QCOMPARE(rect->axis(QCPAxis::atBottom)->range().lower, lower);
    QCOMPARE(rect->axis(QCPAxis::atBottom)->range().upper, upper);
  }
}

}  // namespace

class LivePlotsTest : public QObject {
  Q_OBJECT

 private slots:
  void pointsStayBoundedOverAWholeRun() {
    ui::LivePlots plots;
    const int bound = plots.maxPointsPerGraph();
    QCOMPARE(bound, 800 + 1);
    std::int64_t step = 0;
    for (int batch = 0; step < 10400; ++batch) {
      const std::int64_t n = std::min<std::int64_t>(1 + batch % 3, 10400 - step);
      plots.append(records(step, n), {press(step, step % 2 ? 1.0 : -0.5)});
      plots.appendEnvelope(step, 0.4);
      step += n;
      QVERIFY2(plots.pointCount() <= bound, qPrintable(QString::number(plots.pointCount())));
    }
    QCOMPARE(plots.pointCount(), bound);
    // the last 800 steps, 9600..10399
    verifySharedXRange(plots.plot(), 9600, 10399);
  }

  void theWindowFillsFromStepZero() {
    ui::LivePlots plots;
    plots.append(records(0, 10), {});
    verifySharedXRange(plots.plot(), 0, 799);
  }

  void pressesAreGreenAndRedMarkersAtTheirSteps() {
    ui::LivePlots plots;
    plots.append(records(0, 100),
                 {press(10, 1.0), press(20, -0.5), press(30, 1.0), press(-1, 1.0), press(40, 0.0)});
    const QCPGraph* plus = markerGraph(plots.plot(), true);
    const QCPGraph* minus = markerGraph(plots.plot(), false);
    QVERIFY(plus && minus && plus != minus);
    QCOMPARE(keys(plus), QList<double>({10, 30}));
    QCOMPARE(valueAt(plus, 10), 1.0);
    QCOMPARE(valueAt(plus, 30), 1.0);
    QCOMPARE(keys(minus), QList<double>({20}));
    QCOMPARE(valueAt(minus, 20), -0.5);
  }

  void theBandIsTargetPlusMinusThreshold() {
    ui::LivePlots plots;
    plots.setThreshold(0.12);
    plots.append(records(0, 100), {});
    const QCPGraph* high = bandHigh(plots.plot());
    QVERIFY(high);
    const QCPGraph* low = high->channelFillGraph();
    QVERIFY(high->brush().style() != Qt::NoBrush && high->brush().color().alpha() < 255);
    // target(57) = 0.3 + 0.057
    QVERIFY(qFuzzyCompare(valueAt(high, 57), 0.357 + 0.12));
    QVERIFY(qFuzzyCompare(valueAt(low, 57), 0.357 - 0.12));
    // a new threshold redraws the band of the points held
    plots.setThreshold(0.2);
    QVERIFY(qFuzzyCompare(valueAt(high, 57), 0.357 + 0.2));
    QVERIFY(qFuzzyCompare(valueAt(low, 57), 0.357 - 0.2));
  }

  void theIntentIsMuAndMuPlusMinusSigmaFromTheLearnerBeforeTheStep() {
    // the task's defaults: start at 0.35 rad, displacement clipped to ±0.1, joint
    // [0.0349, 1.5446]; each intent starts from the learner's angle before its step
    ui::LivePlots plots;
    MirrorTaskConfig task;
    plots.setTask(task);
    std::vector<StepRecord> rs(3);
    for (int i = 0; i < 3; ++i) rs[static_cast<std::size_t>(i)].step = i;
    rs[0].mu = 0.02, rs[0].sigma = 0.01, rs[0].learnerRad = 0.37;
    rs[1].mu = -0.05, rs[1].sigma = 0.2, rs[1].learnerRad = 0.33;
    rs[2].mu = 0.5, rs[2].sigma = 0.0, rs[2].learnerRad = 0.43;
    plots.append(rs, {});
    const QCPGraph* mean = plots.intentMeanGraph();
    const QCPGraph* low = plots.intentLowGraph();
    const QCPGraph* high = plots.intentHighGraph();
    // step 0: 0.35 + 0.02, ± 0.01
    QVERIFY(qFuzzyCompare(valueAt(mean, 0), 0.37));
    QVERIFY(qFuzzyCompare(valueAt(low, 0), 0.36));
    QVERIFY(qFuzzyCompare(valueAt(high, 0), 0.38));
    // step 1: from 0.37; mu - sigma = -0.25 and mu + sigma = 0.15 are clipped to ±0.1
    QVERIFY(qFuzzyCompare(valueAt(mean, 1), 0.32));
    QVERIFY(qFuzzyCompare(valueAt(low, 1), 0.27));
    QVERIFY(qFuzzyCompare(valueAt(high, 1), 0.47));
    // step 2: from 0.33, mu 0.5 clipped to 0.1
    QVERIFY(qFuzzyCompare(valueAt(mean, 2), 0.43));
    QVERIFY(qFuzzyCompare(valueAt(low, 2), 0.43));
    // the band is filled between its edges, translucent, and the legend names both
    QCOMPARE(high->channelFillGraph(), low);
    QVERIFY(high->brush().color().alpha() < 255);
    auto* legend = qobject_cast<QCPLegend*>(plots.plot()->axisRect(0)->insetLayout()->elementAt(0));
    QVERIFY(legend);
    QVERIFY(legend->hasItemWithPlottable(mean));
    QVERIFY(legend->hasItemWithPlottable(high));
    QVERIFY(!legend->hasItemWithPlottable(low));
    QCOMPARE(mean->name(), QString("intent μ"));
    QCOMPARE(high->name(), QString("intent μ ± σ"));
    // the target band is still the first filled graph, under the intent
    QVERIFY(bandHigh(plots.plot()) != high);
  }

  void theIntentOfALaterWindowStartsFromTheLearnerBeforeIt() {
    ui::LivePlots plots;
    plots.setTask(MirrorTaskConfig{});
    StepRecord r;
    r.step = 500;
    r.mu = 0.05;
    r.sigma = 0.02;
    plots.setLearnerBefore(1.0);
    plots.append({r}, {});
    QVERIFY(qFuzzyCompare(valueAt(plots.intentMeanGraph(), 500), 1.05));
    QVERIFY(qFuzzyCompare(valueAt(plots.intentHighGraph(), 500), 1.07));
    // after clear() the intent starts from the task's initial angle again
    plots.clear();
    r.step = 0;
    plots.append({r}, {});
    QVERIFY(qFuzzyCompare(valueAt(plots.intentMeanGraph(), 0), 0.40));
  }

  void clearEmptiesEveryGraph() {
    ui::LivePlots plots;
    plots.append(records(0, 50), {press(5, 1.0)});
    plots.appendEnvelope(49, 0.3);
    QVERIFY(plots.pointCount() > 0);
    plots.clear();
    QCOMPARE(plots.pointCount(), 0);
    for (const QCPGraph* graph : plots.plot()->axisRect(0)->graphs())
      QVERIFY(graph->data()->isEmpty());
    verifySharedXRange(plots.plot(), 0, 799);
  }

  void windowStepsSetsTheVisibleRange() {
    ui::LivePlots plots;
    plots.setWindowSteps(200);
    plots.append(records(0, 1000), {});
    verifySharedXRange(plots.plot(), 800, 999);
    QVERIFY(plots.pointCount() <= 201);
    plots.setWindowSteps(50);
    verifySharedXRange(plots.plot(), 950, 999);
    QVERIFY(plots.pointCount() <= 51);
  }

  void onlyTheBottomPlotLabelsTheSteps() {
    ui::LivePlots plots;
    const QList<QCPAxisRect*> rects = plots.plot()->axisRects();
    QVERIFY(!rects[0]->axis(QCPAxis::atBottom)->tickLabels());
    QVERIFY(!rects[1]->axis(QCPAxis::atBottom)->tickLabels());
    QVERIFY(rects[2]->axis(QCPAxis::atBottom)->tickLabels());
  }

  void theAngleRangeIsTheJointRangeWithAMargin() {
    ui::LivePlots plots;
    plots.setAngleRange(1.0, 0.2);
    const QCPRange range = plots.plot()->axisRect(0)->axis(QCPAxis::atLeft)->range();
    // 5 % of the 0.8 rad span each side
    QVERIFY(qFuzzyCompare(range.lower, 0.16));
    QVERIFY(qFuzzyCompare(range.upper, 1.04));
  }

  void theRewardRangeGrowsToFitTheWindow() {
    ui::LivePlots plots;
    QCPAxis* y = plots.plot()->axisRect(2)->axis(QCPAxis::atLeft);
    plots.append(records(0, 10), {});
    QVERIFY(y->range().lower < -1.0 && y->range().lower > -1.5);
    std::vector<StepRecord> far = records(10, 1);
    far[0].rewardMdp = -1.4;  // an error of 1.4 rad
    plots.append(far, {});
    QVERIFY(y->range().lower < -1.4);
    // once it scrolls out of the window, the range shrinks back
    plots.append(records(11, 1000), {});
    QVERIFY(y->range().lower > -1.4);
  }

  void theEnvelopeShowsOnceFed() {
    ui::LivePlots plots;
    plots.append(records(0, 20), {});
    const QList<QCPGraph*> emgGraphs = plots.plot()->axisRect(1)->graphs();
    QCOMPARE(emgGraphs.size(), 3);
    QCPGraph* envelope = emgGraphs.last();
    QVERIFY(!envelope->visible());
    plots.appendEnvelope(19, 0.3);
    plots.appendEnvelope(19, 0.6);  // same step: replaces
    plots.appendEnvelope(20, 0.7);
    QVERIFY(envelope->visible());
    QCOMPARE(keys(envelope), QList<double>({19, 20}));
    QCOMPARE(valueAt(envelope, 19), 0.6);
  }

  // In a narrow window (the participant's, with its plots) every legend entry stays inside its
  // plot: the entries wrap to more rows; in a wide one the angle plot's five share one row.
  void theLegendsWrapToFitTheirPlot() {
    for (const int width : {1200, 520, 360}) {
      ui::LivePlots plots;
      plots.resize(width, 600);
      plots.show();
      plots.append(records(0, 20), {});
      plots.plot()->replot();
      for (int r = 0; r < 3; ++r) {
        QCPAxisRect* rect = plots.plot()->axisRect(r);
        QCPLegend* legend = nullptr;
        for (int i = 0; i < rect->insetLayout()->elementCount(); ++i)
          if (auto* l = qobject_cast<QCPLegend*>(rect->insetLayout()->elementAt(i))) legend = l;
        QVERIFY(legend);
        for (int i = 0; i < legend->elementCount(); ++i) {
          if (!legend->elementAt(i)) continue;  // an empty cell of the wrapped grid
          const QRect item = legend->elementAt(i)->outerRect();
          QVERIFY2(item.right() <= plots.plot()->width(),
                   qPrintable(QStringLiteral("width %1, plot %2, entry %3 ends at %4")
                                  .arg(width)
                                  .arg(r)
                                  .arg(i)
                                  .arg(item.right())));
        }
        if (r == 0 && width == 1200) QCOMPARE(legend->columnCount(), legend->itemCount());
        if (r == 0 && width == 360) QVERIFY(legend->rowCount() > 1);
      }
    }
  }

  void appendsQueueOneReplot() {
    ui::LivePlots plots;
    plots.show();
    QCoreApplication::processEvents();
    QSignalSpy replots(plots.plot(), &QCustomPlot::afterReplot);
    for (int step = 0; step < 3; ++step) plots.append(records(step, 1), {});
    QCOMPARE(replots.count(), 0);
    QTRY_COMPARE(replots.count(), 1);
    QTest::qWait(50);
    QCOMPARE(replots.count(), 1);
  }

  void aGrabOfASimulatedRunIsNotBlank() {
    // the last window of a sim(C+F) run with the defaults of docs/design.md section 3, Parameters
    const RunResult run = simulateRun(Parameters{}, *findCondition("simCF"), 3);
    ui::LivePlots plots;
    plots.resize(1000, 600);
    plots.show();
    for (std::size_t i = 0; i < run.records.size(); i += 2) {
      std::vector<StepRecord> batch;
      std::vector<PressEvent> presses;
      for (std::size_t j = i; j < std::min(i + 2, run.records.size()); ++j) {
        batch.push_back(run.records[j]);
        if (run.records[j].pressCount > 0)
          presses.push_back(press(run.records[j].step, run.records[j].presses));
      }
      plots.append(batch, presses);
    }
    plots.plot()->replot();
    const QImage image = plots.grab().toImage().convertToFormat(QImage::Format_RGB32);
    const QString path = QDir(QCoreApplication::applicationDirPath()).filePath("live_plots.png");
    QVERIFY(image.save(path));
    qInfo("screenshot: %s", qPrintable(path));

    // colours, to 4 bits a channel (antialiasing blends the rest)
    QSet<QRgb> colours;
    int learner = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const QColor c = QColor::fromRgb(image.pixel(x, y));
        colours.insert(qRgb(c.red() & 0xf0, c.green() & 0xf0, c.blue() & 0xf0));
        learner += c.red() > 230 && c.green() > 120 && c.green() < 160 && c.blue() < 60;
      }
    QVERIFY2(colours.size() >= 12, qPrintable(QString::number(colours.size())));
    QVERIFY2(learner > 500, qPrintable(QString::number(learner)));
  }
};

QTEST_MAIN(LivePlotsTest)
#include "test_live_plots.moc"

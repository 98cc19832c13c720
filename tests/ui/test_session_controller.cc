// The session controller's live metrics: the last window is one cycle of the run's target
// (trajectoryPeriod), so that a multi trajectory's window spans all its set points.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <vector>

#include "core/store/study_database.h"
#include "core/study/conditions.h"
#include "core/study/parameters.h"
#include "core/task/trajectory.h"
#include "ui/session/session_controller.h"

using namespace acrl;

namespace {

// Mean |error| over the last `n` of `records`, computed here from the records themselves.
double meanAbsErrorOfLast(const std::vector<StepRecord>& records, std::size_t n) {
  double sum = 0.0;
  for (std::size_t i = records.size() - n; i < records.size(); ++i)
    sum += std::abs(records[i].errorRad);
  return sum / static_cast<double>(n);
}

}  // namespace

class SessionControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void theLastWindowIsOneCycleOfAMultiTrajectory() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    store::StudyDatabase db(dir.filePath("study.sqlite").toStdString());
    ui::SessionController controller(db);
    std::vector<StepRecord> seen;
    bool finished = false;  // as the windows hear it
    connect(&controller, &ui::SessionController::stateChanged, this,
            [&finished](SessionState s) { finished = finished || s == SessionState::kFinished; });
    connect(&controller, &ui::SessionController::batch, this,
            [&seen](const std::vector<StepRecord>& records, const std::vector<PressEvent>&) {
              seen.insert(seen.end(), records.begin(), records.end());
            });

    ui::SessionSetup setup;
    setup.params.task.trajectory.kind = TrajectoryKind::kMulti;
    setup.params.task.trajectory.setPoints = {0.35, 0.8, 1.22};
    setup.params.task.trajectory.windowSteps = 20;
    setup.params.task.trajectory.rampSteps = 0;
    setup.params.steps = 70;
    setup.params.stepMs = 2;
    setup.condition = findCondition("simC");
    setup.seed = 5;
    setup.softwareVersion = "test";
    // three set points, each held half a window: a cycle of 30 steps, not 20 and not 800
    QCOMPARE(trajectoryPeriod(setup.params.task.trajectory), std::int64_t(30));
    QString error;
    QVERIFY2(controller.prepare(std::move(setup), &error), qPrintable(error));
    QVERIFY2(controller.start(&error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(finished, 20000);
    QCOMPARE(seen.size(), std::size_t(70));  // every step reached the windows by then

    const LiveMetrics& m = controller.metrics();
    QCOMPARE(m.steps(), std::int64_t(70));
    const double lastCycle = meanAbsErrorOfLast(seen, 30);
    QVERIFY(std::abs(m.maeLastWindow() - lastCycle) < 1e-9);
    // the window is told apart: the whole run (an 800-step window) and windowSteps differ
    QVERIFY(std::abs(meanAbsErrorOfLast(seen, 70) - lastCycle) > 1e-6);
    QVERIFY(std::abs(meanAbsErrorOfLast(seen, 20) - lastCycle) > 1e-6);
    QVERIFY(std::abs(m.maeSoFar() - meanAbsErrorOfLast(seen, 70)) < 1e-9);
  }
};

QTEST_GUILESS_MAIN(SessionControllerTest)
#include "test_session_controller.moc"

// What the participant sees (the paper's display channel D): the participant's window shows
// the target ghost, the band, the agent's intent arc and the plots as the run's DisplayConfig
// says; with a feedback budget, both windows count the presses left and a press beyond it is
// refused, unlit and noted; the new study dialog offers the choices and the review shows them.
#include <QCheckBox>
#include <QSignalSpy>
#include <QSpinBox>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>
#include <chrono>
#include <functional>

#include <qcustomplot.h>

#include "core/store/study_database.h"
#include "ui/arm_view/arm_view.h"
#include "ui/arm_view/intent_arc.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/live_plots/live_plots.h"
#include "ui/main_window/main_window.h"
#include "ui/main_window/participant_window.h"
#include "ui/review/replay_pane.h"
#include "ui/study/new_study_dialog.h"

using namespace acrl;

namespace {

// Pixels where `with` differs from `without` (same size) and is bluer there: the intent's blue
// violet (kIntentColour), translucent over the background or an arm.
int bluerPixels(const QImage& with, const QImage& without) {
  if (with.size() != without.size()) return -1;
  int n = 0;
  const QImage a = with.convertToFormat(QImage::Format_RGB32);
  const QImage b = without.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QColor p = QColor::fromRgb(a.pixel(x, y)), q = QColor::fromRgb(b.pixel(x, y));
      n += (p.blue() - p.red()) - (q.blue() - q.red()) > 15;
    }
  return n;
}

// Pixels of the ghost's and band's green (kGhostColour, kBandColour over the background).
int greenPixels(const QImage& image) {
  int n = 0;
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < rgb.height(); ++y)
    for (int x = 0; x < rgb.width(); ++x) {
      const QColor c = QColor::fromRgb(rgb.pixel(x, y));
      n += c.green() > c.red() + 40 && c.green() > c.blue() + 40;
    }
  return n;
}

// A scene with the learner well away from the target, so ghost and band stand apart.
ArmScene scene() {
  ArmScene s;
  s.leftFlexionRad = 0.4;
  s.rightFlexionRad = 1.2;
  s.targetFlexionRad = 1.2;
  s.thresholdRad = 0.05;
  return s;
}

// The arm view's frame after `change`, once frames settle (a change of the plots' visibility
// resizes the view, which draws again).
QImage nextFrame(ui::ParticipantWindow& window, const std::function<void()>& change) {
  QSignalSpy shown(window.armView(), &ui::ArmView::frameShown);
  change();
  if (!shown.wait(5000)) return {};
  QTest::qWait(300);
  return window.armView()->lastFrame();
}

}  // namespace

class ParticipantDisplayTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  std::unique_ptr<store::StudyDatabase> m_db;

  QStringList runNotes(std::int64_t runId) {
    QStringList notes;
    {
      QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "notes-reader");
      db.setDatabaseName(m_dir.filePath("study.sqlite"));
      if (!db.open()) return notes;
      QSqlQuery q(db);
      q.prepare("SELECT note FROM run_notes WHERE run_id = ? ORDER BY id");
      q.addBindValue(QVariant::fromValue<qlonglong>(runId));
      q.exec();
      while (q.next()) notes << q.value(0).toString();
    }
    QSqlDatabase::removeDatabase("notes-reader");
    return notes;
  }

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_db = std::make_unique<store::StudyDatabase>(m_dir.filePath("study.sqlite").toStdString());
  }

  void theDefaultsShowTheTargetAndBandOnly() {
    ui::ParticipantWindow window(ArmModel::nao());
    QVERIFY(window.armView()->options().ghost);
    QVERIFY(window.armView()->options().band);
    QVERIFY(window.plots()->isHidden());
    window.setIntent(ui::ArmIntent{true, 0.5, 0.45, 0.55});
    QVERIFY(!window.armView()->intent().shown);  // showIntent is off by default
    QVERIFY(window.pressesLeftText().isEmpty());
  }

  void eachDisplayOptionShowsOrHidesItsPart() {
    ui::ParticipantWindow window(ArmModel::nao());
    DisplayConfig d;
    d.showTarget = false;
    d.showBand = true;
    d.showIntent = true;
    d.showPlots = true;
    window.setDisplay(d);
    QVERIFY(!window.armView()->options().ghost);
    QVERIFY(window.armView()->options().band);
    QVERIFY(!window.plots()->isHidden());
    window.setIntent(ui::ArmIntent{true, 0.5, 0.45, 0.55});
    QVERIFY(window.armView()->intent().shown);
    QCOMPARE(window.armView()->intent().lowRad, 0.45);
    d = {};
    d.showTarget = true;
    d.showBand = false;
    window.setDisplay(d);  // the intent goes with its option
    QVERIFY(window.armView()->options().ghost);
    QVERIFY(!window.armView()->options().band);
    QVERIFY(!window.armView()->intent().shown);
    QVERIFY(window.plots()->isHidden());
  }

  void theFramesShowWhatTheDisplayChooses() {
    ui::ParticipantWindow window(ArmModel::nao());
    window.resize(1024, 768);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.armView()->setScene(scene());
    const ui::ArmIntent intent{true, 0.45, 0.35, 0.55};
    DisplayConfig everything;
    everything.showIntent = true;
    everything.showPlots = true;
    const QImage all = nextFrame(window, [&] {
      window.setDisplay(everything);
      window.setIntent(intent);
    });
    QVERIFY(QFileInfo::exists("/tmp") && window.grab().save("/tmp/participant-display-all.png"));
    DisplayConfig sPlusOnly = everything;  // the same size: the plots stay
    sPlusOnly.showIntent = false;
    const QImage noIntent = nextFrame(window, [&] {
      window.setDisplay(sPlusOnly);
      window.setIntent(intent);
    });
    DisplayConfig nothing;
    nothing.showTarget = nothing.showBand = false;
    const QImage none = nextFrame(window, [&] {
      window.setDisplay(nothing);
      window.setIntent(intent);
    });
    QVERIFY(window.grab().save("/tmp/participant-display-none.png"));
    QVERIFY(!all.isNull() && !noIntent.isNull() && !none.isNull());
    QVERIFY(all.save("/tmp/participant-arm-all.png"));
    QVERIFY(none.save("/tmp/participant-arm-none.png"));

    // the intent arc is drawn only when shown; ghost and band are green, the arms are not
    const int arc = bluerPixels(all, noIntent);
    QVERIFY2(arc > 1000, qPrintable(QString::number(arc)));
    QVERIFY2(greenPixels(all) > 1000, qPrintable(QString::number(greenPixels(all))));
    QVERIFY2(greenPixels(noIntent) > 1000, qPrintable(QString::number(greenPixels(noIntent))));
    QCOMPARE(greenPixels(none), 0);
  }

  void theIntentArcSpansMuPlusMinusSigma() {
    // a wide arc covers more of the frame than a narrow one about the same mean
    ui::ParticipantWindow window(ArmModel::nao());
    window.resize(800, 600);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    DisplayConfig d;
    d.showTarget = d.showBand = false;
    d.showIntent = true;
    window.setDisplay(d);
    window.armView()->setScene(scene());
    const QImage bare = nextFrame(window, [&] { window.setIntent({}); });
    const QImage wide = nextFrame(window, [&] { window.setIntent({true, 0.8, 0.5, 1.1}); });
    const QImage narrow = nextFrame(window, [&] { window.setIntent({true, 0.8, 0.75, 0.85}); });
    QVERIFY(!bare.isNull() && !wide.isNull() && !narrow.isNull());
    const int w = bluerPixels(wide, bare), n = bluerPixels(narrow, bare);
    QVERIFY2(n > 0 && w > 3 * n, qPrintable(QString("%1 vs %2").arg(w).arg(n)));
  }

  void thePressesLeftCountDownAndABudgetSpentRefusesAndNotes() {
    ui::MainWindowOptions options;
    options.conditionCode = "F";
    options.version = "test";
    options.params.feedback.budget = 3;
    options.params.display.showIntent = true;
    ui::MainWindow window(*m_db, new ui::EmgSourcePanel("simulated"), options);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.showParticipantWindow();
    ui::ParticipantWindow* participant = window.participantWindow();
    QVERIFY(participant);
    QVERIFY(participant->display().showIntent);         // the window follows the parameters
    QVERIFY(participant->pressesLeftText().isEmpty());  // no run yet
    QVERIFY(window.startSession());
    QTRY_VERIFY(window.controller().status().step >= 5);
    QCOMPARE(participant->pressesLeftText(), QString("3 presses left"));
    ui::FeedbackPad* pad = participant->pad();
    QTest::mouseClick(pad->rewardButton(), Qt::LeftButton);
    QCOMPARE(participant->pressesLeftText(), QString("2 presses left"));
    QVERIFY(participant->grab().save("/tmp/participant-budget-2-left.png"));
    QTest::mouseClick(pad->punishButton(), Qt::LeftButton);
    QTest::mouseClick(window.pad()->rewardButton(), Qt::LeftButton);  // the experimenter's
    QCOMPARE(participant->pressesLeftText(),
             QString("No presses left: the feedback budget is spent."));
    // beyond the budget: refused at once, the pad stays dark, the buttons stay clickable
    QTest::qWait(400);  // the flashes of the counted presses end
    QVERIFY(pad->rewardButton()->isEnabled());
    QTest::mouseClick(pad->rewardButton(), Qt::LeftButton);
    QVERIFY(!pad->isLit(ui::FeedbackPad::Button::kReward));
    QVERIFY(participant->grab().save("/tmp/participant-budget-spent.png"));
    const qint64 now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                           std::chrono::steady_clock::now().time_since_epoch())
                           .count();
    QCOMPARE(window.controller().press(-0.5, now), PressOutcome::kRefusedBudget);
    QTRY_VERIFY(window.findChild<QLabel*>("feedbackLabel")->text().contains("budget: 0 left"));
    window.controller().stop();
    QTRY_VERIFY(window.controller().status().state == SessionState::kStopped);
    const QStringList notes = runNotes(window.controller().runId());
    QCOMPARE(notes.filter("press refused: the feedback budget is spent (3 presses)").size(), 2);
  }

  void theNewStudyDialogOffersTheDisplayAndTheBudget() {
    ui::NewStudyDialog dialog(7);
    Parameters start;
    start.display.showPlots = true;
    start.feedback.budget = 40;
    dialog.setParameters(start);
    QVERIFY(dialog.showTargetBox()->isChecked());
    QVERIFY(dialog.showBandBox()->isChecked());
    QVERIFY(!dialog.showIntentBox()->isChecked());
    QVERIFY(dialog.showPlotsBox()->isChecked());
    QCOMPARE(dialog.budgetBox()->value(), 40);
    QCOMPARE(dialog.budgetBox()->objectName(), QString("feedbackBudget"));
    QVERIFY(dialog.showIntentBox()->text().contains("intent"));
    dialog.showBandBox()->setChecked(false);
    dialog.showIntentBox()->setChecked(true);
    dialog.budgetBox()->setValue(0);
    QCOMPARE(dialog.budgetBox()->text(), QString("unlimited"));
    Parameters chosen;
    dialog.applyTo(chosen);
    QVERIFY(chosen.display.showTarget);
    QVERIFY(!chosen.display.showBand);
    QVERIFY(chosen.display.showIntent);
    QVERIFY(chosen.display.showPlots);
    QCOMPARE(chosen.feedback.budget, std::int64_t(0));
    QCOMPARE(QString::fromStdString(chosen.arm), QString("simbody"));
    // recorded with the study's (and so each run's) parameters
    const Parameters back = Parameters::fromJson(chosen.toJson());
    QVERIFY(!back.display.showBand);
    QVERIFY(back.display.showIntent);
  }

  // the task variants (docs/design.md sections 3.1 and 3.5): read from the given parameters,
  // and what is chosen is what the study records
  void theNewStudyDialogOffersTheTaskVariants() {
    ui::NewStudyDialog dialog(7);
    QCOMPARE(dialog.punishmentBox()->currentData().toString(), QString("proportional"));
    QCOMPARE(dialog.trajectoryBox()->currentData().toString(), QString("setpoints"));
    QCOMPARE(dialog.setPointsEdit()->text(), QString("0.35,0.8,1.22"));
    QVERIFY(!dialog.constantPunishmentBox()->isEnabled());
    QVERIFY(!dialog.setPointsEdit()->isEnabled());
    Parameters start;
    start.set("punishment", "constant");
    start.set("constantPunishment", "2");
    start.set("trajectory", "fluid");
    start.set("setPoints", "0.5,1");
    dialog.setParameters(start);
    QCOMPARE(dialog.punishmentBox()->currentData().toString(), QString("constant"));
    QCOMPARE(dialog.constantPunishmentBox()->value(), 2.0);
    QVERIFY(dialog.constantPunishmentBox()->isEnabled());
    QCOMPARE(dialog.trajectoryBox()->currentData().toString(), QString("fluid"));
    QCOMPARE(dialog.setPointsEdit()->text(), QString("0.5,1"));
    QVERIFY(!dialog.setPointsEdit()->isEnabled());
    QVERIFY(dialog.punishmentBox()->itemText(0).contains("proportional to the error"));
    QCOMPARE(dialog.setPointsEdit()->accessibleName(), QString("Set points in radians"));
    QVERIFY(dialog.setPointsEdit()->toolTip().contains("setPoints"));

    // multi with typed set points, spaces and all; the constant punishment halved
    dialog.constantPunishmentBox()->setValue(0.5);
    dialog.trajectoryBox()->setCurrentIndex(dialog.trajectoryBox()->findData("multi"));
    QVERIFY(dialog.setPointsEdit()->isEnabled());
    dialog.setPointsEdit()->setText("0.4, 1.1, 0.7");
    Parameters chosen;
    dialog.applyTo(chosen);
    QCOMPARE(chosen.task.reward.punishment, Punishment::kConstant);
    QCOMPARE(chosen.task.reward.constantPunishment, 0.5);
    QCOMPARE(chosen.task.trajectory.kind, TrajectoryKind::kMulti);
    QCOMPARE(chosen.task.trajectory.setPoints, (std::vector<double>{0.4, 1.1, 0.7}));
    const Parameters back = Parameters::fromJson(chosen.toJson());
    QCOMPARE(back.get("setPoints"), std::string("0.4,1.1,0.7"));
    QCOMPARE(back.get("punishment"), std::string("constant"));

    // proportional and the paper's two set points: the other fields keep the given values
    dialog.punishmentBox()->setCurrentIndex(0);
    dialog.trajectoryBox()->setCurrentIndex(0);
    Parameters paper;
    paper.task.reward.constantPunishment = 3.0;
    dialog.applyTo(paper);
    QCOMPARE(paper.task.reward.punishment, Punishment::kProportional);
    QCOMPARE(paper.task.reward.constantPunishment, 3.0);
    QCOMPARE(paper.task.trajectory.kind, TrajectoryKind::kSetPoints);
    QCOMPARE(paper.get("setPoints"), std::string("0.35,0.8,1.22"));
  }

  void theReviewSaysWhatTheParticipantSaw() {
    DisplayConfig d;
    QCOMPARE(ui::ReplayPane::displayText(d), QString("Participant saw: the arms, target, band."));
    d.showTarget = d.showBand = false;
    QCOMPARE(ui::ReplayPane::displayText(d), QString("Participant saw: the arms only."));
    d.showIntent = d.showPlots = true;
    QCOMPARE(ui::ReplayPane::displayText(d),
             QString("Participant saw: the arms, the agent's intent, plots."));

    // a run recorded with showIntent: its replay says so
    Parameters params;
    params.display.showIntent = true;
    store::RunRow run;
    run.id = 9;
    run.status = store::RunStatus::kComplete;
    run.info.condition = "CF";
    run.info.kind = store::RunKind::kSession;
    run.info.parametersJson = params.toJson().dump();
    std::vector<StepRecord> records(3);
    for (int i = 0; i < 3; ++i) {
      StepRecord& r = records[static_cast<std::size_t>(i)];
      r.step = i;
      r.learnerRad = 0.4 + 0.1 * i;  // 0.4, 0.5, 0.6
      r.mu = 0.03;
      r.sigma = 0.01;
    }
    ui::ReplayPane pane;
    QVERIFY(pane.setRun(run, records, {}));
    // the replay's plot and arm show the intent: at step 2, from the learner at step 1 (0.5)
    pane.scrubTo(2);
    auto valueAt = [](const QCPGraph* g, double key) {
      for (const QCPGraphData& p : *g->data())
        if (p.key == key) return p.value;
      return -1.0;
    };
    QVERIFY(qFuzzyCompare(valueAt(pane.plots()->intentMeanGraph(), 2), 0.53));
    QVERIFY(qFuzzyCompare(valueAt(pane.plots()->intentHighGraph(), 2), 0.54));
    QVERIFY(qFuzzyCompare(valueAt(pane.plots()->intentMeanGraph(), 0), 0.38));  // 0.35 + 0.03
    QVERIFY(pane.armView()->intent().shown);
    QVERIFY(qFuzzyCompare(pane.armView()->intent().lowRad, 0.52));
    QVERIFY2(pane.metricsLabel()->text().contains(
                 "Participant saw: the arms, target, band, the agent's intent."),
             qPrintable(pane.metricsLabel()->text()));
    // a simulated run had nobody watching
    run.info.kind = store::RunKind::kSimulated;
    QVERIFY(pane.setRun(run, records, {}));
    QVERIFY(!pane.metricsLabel()->text().contains("Participant saw"));
  }
};

QTEST_MAIN(ParticipantDisplayTest)
#include "test_participant_display.moc"

// The run's notes in the review's replay: a marker on the timeline at each note's step, its
// text the tooltip there, and a list of the notes (step, the run's time, text) in which a click
// seeks the replay to the note's step; a note on the whole run is listed and seeks nowhere.
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

#include "core/store/study_database.h"
#include "ui/review/replay_pane.h"
#include "ui/review/review_window.h"
#include "ui/review/timeline_slider.h"

using namespace acrl;

class ReplayNotesTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  QString m_path;
  std::int64_t m_run = 0;

  // the list's row whose text column is `note`
  static QTreeWidgetItem* row(QTreeWidget* list, const QString& note) {
    for (int i = 0; i < list->topLevelItemCount(); ++i)
      if (list->topLevelItem(i)->text(2) == note) return list->topLevelItem(i);
    return nullptr;
  }
  static void click(QTreeWidget* list, QTreeWidgetItem* item) {
    const QRect cell = list->visualItemRect(item);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, cell.center());
  }

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_path = m_dir.filePath("study.sqlite");
    store::StudyDatabase db(m_path.toStdString());
    Parameters params;
    params.stepMs = 25.0;  // step 2400 is 60 s into the run
    store::RunInfo info;
    info.condition = "CF";
    info.parametersJson = params.toJson().dump();
    info.softwareVersion = "test";
    info.arm = "kinematic";
    info.emgSource = "simulated";
    info.feedbackSource = "participant";
    info.stepsPlanned = 3000;
    m_run = db.createRun(info);
    std::vector<StepRecord> steps(3000);
    for (std::size_t t = 0; t < steps.size(); ++t) {
      steps[t].step = static_cast<std::int64_t>(t);
      steps[t].timeS = 0.025 * static_cast<double>(t);
    }
    db.append(m_run, steps, {}, {},
              {{"", 600, "participant sneezed"},
               {"", 2400, "electrode re-seated"},
               {"", -1, "copied from elsewhere"}});
    db.finishRun(m_run, store::RunStatus::kComplete);
  }

  void theNotesAreListedWithTheirStepAndTime() {
    ui::ReviewWindow w;
    w.show();
    QVERIFY(w.openDatabase(m_path));
    QVERIFY(w.openRun(m_run));
    QTreeWidget* list = w.replayPane()->notesList();
    QVERIFY(list->isVisible());
    QCOMPARE(list->topLevelItemCount(), 3);
    QTreeWidgetItem* sneeze = row(list, "participant sneezed");
    QVERIFY(sneeze);
    QCOMPARE(sneeze->text(0), QString("600"));
    QCOMPARE(sneeze->text(1), QString("00:15"));  // 600 steps of 25 ms
    QTreeWidgetItem* seated = row(list, "electrode re-seated");
    QVERIFY(seated);
    QCOMPARE(seated->text(0), QString("2400"));
    QCOMPARE(seated->text(1), QString("01:00"));
    QVERIFY(row(list, "copied from elsewhere"));
  }

  void theTimelineMarksEachNoteAtItsStep() {
    ui::ReviewWindow w;
    w.resize(1400, 860);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openDatabase(m_path));
    QVERIFY(w.openRun(m_run));
    ui::TimelineSlider* timeline = w.replayPane()->timeline();
    const std::vector<ui::TimelineSlider::Marker>& markers = timeline->markers();
    QCOMPARE(markers.size(), std::size_t(2));  // the note on the whole run has no step
    QCOMPARE(markers[0].value, 600);
    QCOMPARE(markers[1].value, 2400);
    // the marker's tooltip is its note; between the markers there is none
    QCOMPARE(timeline->markerTextAt(timeline->xOf(2400)),
             QString("Step 2400: electrode re-seated"));
    QCOMPARE(timeline->markerTextAt(timeline->xOf(1500)), QString());
    // and the x-coordinate is where a click on the timeline goes to that step
    QVERIFY(std::abs(timeline->valueAt(timeline->xOf(2400)) - 2400) <= 3);
  }

  void aClickOnANoteSeeksTheReplayThere() {
    ui::ReviewWindow w;
    w.resize(1400, 860);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openDatabase(m_path));
    QVERIFY(w.openRun(m_run));
    QCOMPARE(w.cursor(), std::int64_t(0));
    QTreeWidget* list = w.replayPane()->notesList();
    click(list, row(list, "electrode re-seated"));
    QCOMPARE(w.cursor(), std::int64_t(2400));
    QCOMPARE(w.replayPane()->timeline()->value(), 2400);
    click(list, row(list, "participant sneezed"));
    QCOMPARE(w.cursor(), std::int64_t(600));
    click(list, row(list, "copied from elsewhere"));  // no step: the cursor stays
    QCOMPARE(w.cursor(), std::int64_t(600));
  }

  void aRunWithoutNotesShowsNoList() {
    ui::ReplayPane pane;
    pane.show();
    store::RunRow run;
    run.id = 9;
    run.info.condition = "simCF";
    std::vector<StepRecord> steps(10);
    for (std::size_t t = 0; t < steps.size(); ++t) steps[t].step = static_cast<std::int64_t>(t);
    QVERIFY(pane.setRun(run, steps, {}, {{"", 4, "one"}}));
    QVERIFY(pane.notesList()->isVisible());
    QVERIFY(pane.setRun(run, steps, {}));
    QVERIFY(!pane.notesList()->isVisible());
    QCOMPARE(pane.notesList()->topLevelItemCount(), 0);
    QVERIFY(pane.timeline()->markers().empty());
  }
};

QTEST_MAIN(ReplayNotesTest)
#include "test_replay_notes.moc"

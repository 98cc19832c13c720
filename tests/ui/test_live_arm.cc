// Sessions people watch run the Simbody arm by default (the studio starts the main window with
// liveDefaults()), each run records the arm it really ran, and the review window shows it in
// the run list and in the run's line.
#include <QHeaderView>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

#include "core/io/json.h"
#include "core/store/study_database.h"
#include "core/study/live_parameters.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/main_window/main_window.h"
#include "ui/review/review_window.h"

using namespace acrl;

namespace {

// The run list's row of run `id` (the items under the group items).
QTreeWidgetItem* rowOf(QTreeWidget* list, std::int64_t id) {
  for (int g = 0; g < list->topLevelItemCount(); ++g)
    for (int i = 0; i < list->topLevelItem(g)->childCount(); ++i)
      if (list->topLevelItem(g)->child(i)->data(0, Qt::UserRole).toLongLong() == id)
        return list->topLevelItem(g)->child(i);
  return nullptr;
}

int columnNamed(QTreeWidget* list, const QString& name) {
  for (int c = 0; c < list->columnCount(); ++c)
    if (list->headerItem()->text(c) == name) return c;
  return -1;
}

}  // namespace

class LiveArmTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  std::unique_ptr<store::StudyDatabase> m_db;

  // Runs a short sim(C+F) session from the main window with `params`; returns its run id.
  std::int64_t runSession(const Parameters& params) {
    ui::MainWindowOptions options;
    options.conditionCode = "simCF";
    options.version = "test";
    options.params = params;
    ui::MainWindow window(*m_db, new ui::EmgSourcePanel("simulated"), options);
    window.show();
    if (!window.startSession()) return 0;
    if (!QTest::qWaitFor([&] { return window.controller().status().step >= 20; }, 20000)) return 0;
    window.controller().stop();
    if (!QTest::qWaitFor(
            [&] { return window.controller().status().state == SessionState::kStopped; }, 5000))
      return 0;
    QTest::qWait(100);  // the last batch reaches the database
    return m_db->runs().back().id;
  }

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_db = std::make_unique<store::StudyDatabase>(m_dir.filePath("study.sqlite").toStdString());
  }

  void liveDefaultsRunAndRecordTheSimbodyArm() {
    const std::int64_t id = runSession(liveDefaults());
    QVERIFY(id > 0);
    const store::RunRow run = m_db->runs().back();
    QCOMPARE(QString::fromStdString(run.info.arm), QString("simbody"));
    QCOMPARE(QString::fromStdString(parseJson(run.info.parametersJson).at("arm").asString()),
             QString("simbody"));
  }

  void aParametersFileChoosingTheServoRecordsIt() {
    const std::int64_t id = runSession(liveParameters("arm=kinematic\n"));
    QVERIFY(id > 0);
    QCOMPARE(QString::fromStdString(m_db->runs().back().info.arm), QString("kinematic"));
  }

  void reviewShowsEachRunsArm() {
    ui::ReviewWindow review;
    QVERIFY(review.openDatabase(QString::fromStdString(m_db->path())));
    QTreeWidget* list = review.runList();
    const int arm = columnNamed(list, "Arm");
    QVERIFY(arm >= 0);
    const std::vector<store::RunRow> runs = m_db->runs();
    QCOMPARE(runs.size(), std::size_t(2));
    for (const store::RunRow& r : runs) {
      QTreeWidgetItem* row = rowOf(list, r.id);
      QVERIFY(row);
      QCOMPARE(row->text(arm), QString::fromStdString(r.info.arm));
    }
    QVERIFY(review.openRun(runs.front().id));
    QVERIFY2(review.metricsLabel()->text().contains("on the simbody arm"),
             qPrintable(review.metricsLabel()->text()));
  }
};

QTEST_MAIN(LiveArmTest)
#include "test_live_arm.moc"

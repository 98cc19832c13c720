#include "ui/study/simulated_runs.h"

#include <QCoreApplication>
#include <QPromise>
#include <QtConcurrent>

#include "core/store/run_results.h"
#include "core/study/parameters.h"
#include "core/study/run.h"

namespace acrl {
namespace ui {

SimulatedRuns::SimulatedRuns(QWidget* parent) : QObject(parent), m_parent(parent) {
  connect(&m_watcher, &QFutureWatcher<void>::progressValueChanged, this, [this](int value) {
    if (m_progress) m_progress->setValue(value);
  });
  connect(&m_watcher, &QFutureWatcher<void>::finished, this, [this] {
    if (m_progress) m_progress->deleteLater();
    emit finished(m_outcome->stored, QString::fromStdString(m_outcome->error));
  });
}

SimulatedRuns::~SimulatedRuns() {
  m_watcher.cancel();
  m_watcher.waitForFinished();
}

bool SimulatedRuns::start(const std::string& path, const store::StudyRow& study,
                          const std::vector<PlannedRun>& runs) {
  if (running()) return false;
  m_outcome = std::make_shared<Outcome>();
  m_progress = new QProgressDialog(tr("Running sim(C+F) and sim(C)…"), tr("Cancel"), 0,
                                   static_cast<int>(runs.size()), m_parent);
  m_progress->setWindowModality(Qt::WindowModal);
  m_progress->setMinimumDuration(0);
  m_progress->setAutoClose(false);
  connect(m_progress, &QProgressDialog::canceled, &m_watcher, &QFutureWatcher<void>::cancel);
  m_progress->show();
  const std::string version = QCoreApplication::applicationVersion().toStdString();
  m_watcher.setFuture(
      QtConcurrent::run([outcome = m_outcome, path, study, runs, version](QPromise<void>& promise) {
        promise.setProgressRange(0, static_cast<int>(runs.size()));
        try {
          store::StudyDatabase db(path);  // this thread's own connection
          const Parameters params = Parameters::fromJson(parseJson(study.parametersJson));
          for (const PlannedRun& run : runs) {
            if (promise.isCanceled()) return;
            const RunResult result = simulateRun(params, *run.condition, run.seed);
            store::storeSimulatedRun(db, study, std::string(run.condition->code), run.seed, result,
                                     version);
            promise.setProgressValue(++outcome->stored);
          }
        } catch (const std::exception& e) {
          outcome->error = e.what();
        }
      }));
  return true;
}

}  // namespace ui
}  // namespace acrl

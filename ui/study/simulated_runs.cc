#include "ui/study/simulated_runs.h"

#include <QCoreApplication>
#include <QFileDialog>
#include <QInputDialog>
#include <QMessageBox>
#include <QtConcurrent>
#include <algorithm>

#include "core/store/run_results.h"
#include "core/study/parameters.h"
#include "core/study/randomizer.h"
#include "core/study/run.h"
#include "core/study/simulated_participant.h"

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

bool SimulatedRuns::launch(const QString& label, int runs, const std::string& path, Work work) {
  if (running()) return false;
  m_outcome = std::make_shared<Outcome>();
  m_progress = new QProgressDialog(label, tr("Cancel"), 0, runs, m_parent);
  m_progress->setWindowModality(Qt::WindowModal);
  m_progress->setMinimumDuration(0);
  m_progress->setAutoClose(false);
  connect(m_progress, &QProgressDialog::canceled, &m_watcher, &QFutureWatcher<void>::cancel);
  m_progress->show();
  m_watcher.setFuture(QtConcurrent::run(
      [outcome = m_outcome, path, runs, work = std::move(work)](QPromise<void>& promise) {
        promise.setProgressRange(0, runs);
        try {
          store::StudyDatabase db(path);  // this thread's own connection
          work(db, promise, *outcome);
        } catch (const std::exception& e) {
          outcome->error = e.what();
        }
      }));
  return true;
}

bool SimulatedRuns::start(const std::string& path, const store::StudyRow& study,
                          const std::vector<PlannedRun>& runs) {
  const std::string version = QCoreApplication::applicationVersion().toStdString();
  return launch(
      tr("Running sim(C+F) and sim(C)…"), static_cast<int>(runs.size()), path,
      [study, runs, version](store::StudyDatabase& db, QPromise<void>& promise, Outcome& outcome) {
        const Parameters params = Parameters::fromJson(parseJson(study.parametersJson));
        for (const PlannedRun& run : runs) {
          if (promise.isCanceled()) return;
          const RunResult result = simulateRun(params, *run.condition, run.seed);
          store::storeSimulatedRun(db, study, std::string(run.condition->code), run.seed, result,
                                   version);
          promise.setProgressValue(++outcome.stored);
        }
      });
}

bool SimulatedRuns::startParticipants(const std::string& path, const store::StudyRow& study,
                                      const human::Population& population, int participants) {
  const std::string version = QCoreApplication::applicationVersion().toStdString();
  const QString label = tr("Piloting %n simulated participant(s) of %1…", nullptr, participants)
                            .arg(QString::fromStdString(population.name));
  return launch(label, 3 * participants, path,
                [study, population, participants, version](
                    store::StudyDatabase& db, QPromise<void>& promise, Outcome& outcome) {
                  const Parameters params = Parameters::fromJson(parseJson(study.parametersJson));
                  // drawn after those already enrolled, so that a second pilot brings new people
                  const int enrolled = static_cast<int>(db.participants(study.id).size());
                  const std::vector<SimulatedParticipant> people =
                      simulatedParticipants(population, enrolled + participants, study.seed);
                  for (int i = enrolled; i < enrolled + participants; ++i)
                    if (!store::storeSimulatedParticipant(
                            db, study.id, params, people[static_cast<std::size_t>(i)], version,
                            [&promise] { return promise.isCanceled(); },
                            [&outcome, &promise] { promise.setProgressValue(++outcome.stored); }))
                      return;
                });
}

QStringList SimulatedRuns::populationChoices() {
  std::vector<std::string> names = human::builtinPopulationNames();
  // the default first
  std::stable_partition(names.begin(), names.end(),
                        [](const std::string& n) { return n == "paper2017"; });
  QStringList out;
  for (const std::string& n : names) out << QString::fromStdString(n);
  out << tr("Population file…");
  return out;
}

std::optional<human::Population> SimulatedRuns::askPopulation(QWidget* parent) {
  bool ok = false;
  const QStringList choices = populationChoices();
  const QString chosen = QInputDialog::getItem(parent, tr("Simulated participants"),
                                               tr("Population the participants are drawn from:"),
                                               choices, 0, false, &ok);
  if (!ok) return std::nullopt;
  std::string source = chosen.toStdString();
  if (chosen == choices.back()) {
    const QString file = QFileDialog::getOpenFileName(parent, tr("Population file"), {},
                                                      tr("Population files (*.json)"));
    if (file.isEmpty()) return std::nullopt;
    source = file.toStdString();
  }
  try {
    return human::loadPopulation(source);
  } catch (const std::exception& e) {
    QMessageBox::warning(parent, tr("Population file"), QString::fromStdString(e.what()));
    return std::nullopt;
  }
}

}  // namespace ui
}  // namespace acrl

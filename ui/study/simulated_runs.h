#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QPointer>
#include <QProgressDialog>
#include <QPromise>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/human/population.h"
#include "core/store/study_database.h"
#include "core/study/study_workflow.h"

namespace acrl {
namespace ui {

/// A study's simulated conditions, and pilots of simulated participants, computed and stored on
/// a worker thread (QtConcurrent) with its own database connection, while a progress dialog,
/// window-modal on `parent`, shows how far they are and can cancel them. The GUI thread never
/// waits: finished() reports.
///
/// Thread contract: start(), startParticipants(), running() and the destructor on the GUI
/// thread. The worker touches only what it was given by value and the shared outcome (an atomic
/// count, and an error it writes before it finishes and the GUI thread reads after).
class SimulatedRuns : public QObject {
  Q_OBJECT

 public:
  explicit SimulatedRuns(QWidget* parent);
  /// Cancels runs still going and waits for the one in progress.
  ~SimulatedRuns() override;

  /// Starts `runs` of study `study` (its current parameters) into the database at `path`.
  /// False when runs are already going.
  bool start(const std::string& path, const store::StudyRow& study,
             const std::vector<PlannedRun>& runs);
  /// Pilots the study in simulation (README.md, Piloting a study in simulation): enrols
  /// `participants` simulated participants of `population` in study `study` and takes each
  /// through C, C+F and F in their counterbalanced order, as acrl-cli demo-study does, into the
  /// database at `path`. Drawn with the study's seed, after the participants already enrolled.
  /// False when runs are already going.
  bool startParticipants(const std::string& path, const store::StudyRow& study,
                         const human::Population& population, int participants);
  bool running() const { return m_watcher.isRunning(); }

  /// The choices of askPopulation(): the built-in populations (paper2017 first, the default),
  /// then "Population file…".
  static QStringList populationChoices();
  /// Asks where simulated participants come from: a built-in population or a population file
  /// (a file dialog). nullopt when cancelled, or when the file is refused (a message says why,
  /// naming the file, line and key).
  static std::optional<human::Population> askPopulation(QWidget* parent);

 signals:
  /// The runs ended: all done, cancelled, or stopped by `error` (empty when none). `stored`
  /// counts the runs stored.
  void finished(int stored, const QString& error);

 private:
  struct Outcome {
    std::atomic<int> stored{0};
    std::string error;
  };
  /// The work on the worker thread, with its own connection; it counts each run it stores.
  using Work =
      std::function<void(store::StudyDatabase& db, QPromise<void>& promise, Outcome& outcome)>;

  bool launch(const QString& label, int runs, const std::string& path, Work work);

  QWidget* m_parent;
  QFutureWatcher<void> m_watcher;
  QPointer<QProgressDialog> m_progress;
  std::shared_ptr<Outcome> m_outcome;
};

}  // namespace ui
}  // namespace acrl

#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QPointer>
#include <QProgressDialog>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/store/study_database.h"
#include "core/study/study_workflow.h"

namespace acrl {
namespace ui {

/// A study's simulated conditions, computed and stored on a worker thread (QtConcurrent) with
/// its own database connection, while a progress dialog, window-modal on `parent`, shows how
/// far they are and can cancel them. The GUI thread never waits: finished() reports.
///
/// Thread contract: start(), running() and the destructor on the GUI thread. The worker
/// touches only what it was given by value and the shared outcome (an atomic count, and an
/// error it writes before it finishes and the GUI thread reads after).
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
  bool running() const { return m_watcher.isRunning(); }

 signals:
  /// The runs ended: all done, cancelled, or stopped by `error` (empty when none).
  void finished(int stored, const QString& error);

 private:
  struct Outcome {
    std::atomic<int> stored{0};
    std::string error;
  };

  QWidget* m_parent;
  QFutureWatcher<void> m_watcher;
  QPointer<QProgressDialog> m_progress;
  std::shared_ptr<Outcome> m_outcome;
};

}  // namespace ui
}  // namespace acrl

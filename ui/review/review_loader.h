#pragma once

#include <QFuture>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/figure_data.h"
#include "core/analysis/study_data.h"
#include "core/store/study_database.h"
#include "ui/figures/figure_list.h"

namespace acrl {
namespace ui {

/// Everything the analyses pane shows of one study, computed off the GUI thread.
struct StudyAnalyses {
  analysis::StudyData study;
  /// The paper's six figures, from the list the report draws too; their draws run on the GUI
  /// thread.
  std::vector<StudyFigure> figures;
  std::string statisticsMarkdown;
};

/// Reads all the steps of one study: loads it, and computes its figures' data and statistics.
/// Throws analysis::AnalysisError. Any thread, with a connection of its own; `cancelled` is
/// checked between runs (an empty function: never cancelled).
StudyAnalyses analyseStudy(const store::StudyDatabase& db, std::int64_t studyId,
                           const std::function<bool()>& cancelled = {});

/// The review's reading of steps, off the GUI thread (docs/design.md, "Thread contracts"): the
/// metrics of runs stored without them, and a study's analyses. Each job opens a read-only
/// connection of its own (StudyDatabase(file, kReading)) on a pool thread; its results are
/// handed to the callbacks on the GUI thread, one run at a time, as they arrive. A new job of
/// the same sort, cancel() or the destructor drops the one under way: its results never arrive.
///
/// GUI thread only (the jobs aside).
class ReviewLoader : public QObject {
  Q_OBJECT

 public:
  /// A run's step count and metrics, or why they cannot be computed (`error` set).
  using MetricsCallback =
      std::function<void(std::int64_t runId, std::int64_t steps,
                         std::optional<store::StoredMetrics> metrics, const QString& error)>;
  /// A study's analyses, or (null) why they cannot be made.
  using AnalysesCallback =
      std::function<void(std::shared_ptr<const StudyAnalyses> analyses, const QString& error)>;

  explicit ReviewLoader(QObject* parent = nullptr);
  ~ReviewLoader() override;

  /// Computes the metrics of `runIds` from `file` (the file the review's connection reads).
  void computeMetrics(const std::string& file, std::vector<std::int64_t> runIds,
                      MetricsCallback done);
  /// Analyses study `studyId` of `file`.
  void analyse(const std::string& file, std::int64_t studyId, AnalysesCallback done);
  /// Drops every job under way; waits for none.
  void cancel();
  /// Waits until every job has ended (the destructor's wait), for the tests.
  void waitForIdle();

 private:
  struct Job {
    std::shared_ptr<std::atomic<bool>> cancelled = std::make_shared<std::atomic<bool>>(false);
    QFuture<void> future;
  };
  static void drop(Job& job);

  // Its own threads, not the global pool: Qt's raster painting hands work to that pool and
  // waits for it, so long jobs there would stall the GUI thread's painting until they end.
  QThreadPool m_pool;
  Job m_metrics;
  Job m_analyses;
};

}  // namespace ui
}  // namespace acrl

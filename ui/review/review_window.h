#pragma once

#include <QLabel>
#include <QMainWindow>
#include <QStringList>
#include <QTreeWidget>
#include <memory>
#include <vector>

#include "core/store/study_database.h"
#include "ui/review/review_timing.h"

class QCustomPlot;

namespace acrl {
namespace ui {

class AnalysesPane;
class ArmView;
class LivePlots;
class ReplayPane;
class ReviewLoader;
class RunBrowser;

/// Offline review of a study database, in three panes: the run browser (every participant's
/// runs and the simulated ones, with status, condition and the paper's metrics), the replay of
/// one run, and the analyses (the six figures and the statistics of one study). This window is
/// the shell: the menu, the recent files, the layout, and the wiring between the panes.
///
/// Opening reads only the run list: metrics stored with the runs are shown at once, those of
/// runs ended before they were stored, and the analyses, are read in the background
/// (ReviewLoader) and shown as they arrive. A damaged database gives a clear message, and
/// whatever can still be read is shown.
///
/// GUI thread only. Opens its own connection to the file, read-only.
class ReviewWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit ReviewWindow(QWidget* parent = nullptr);
  ~ReviewWindow() override;

  /// Opens `path` for review (never creating it) and shows its run list; the missing metrics
  /// and the analyses of its first study follow. Returns false, after saying why, when nothing
  /// of it can be read.
  bool openDatabase(const QString& path);
  /// Shows run `runId` at its first step. False if it has no readable steps.
  bool openRun(std::int64_t runId);
  /// Moves the replay cursor to `step` (clamped).
  void scrubTo(std::int64_t step);
  void setPlaying(bool playing);
  /// 1, 4 or 16 steps of the run per 30 ms.
  void setSpeed(int factor);

  std::int64_t cursor() const;
  const std::vector<StepRecord>& records() const;
  ArmView* armView() const;
  LivePlots* plots() const;
  QTreeWidget* runList() const;
  QLabel* metricsLabel() const;
  RunBrowser* runBrowser() const { return m_browser; }
  ReplayPane* replayPane() const { return m_replay; }
  AnalysesPane* analysesPane() const { return m_analyses; }
  /// Starts drawing the paper's Figures 1–6 and the statistics of study `studyId` in the
  /// analyses pane; they arrive later (analysesReady()). False without an open database.
  bool showAnalyses(std::int64_t studyId);
  /// True once the analyses asked for last are on screen (or why they cannot be).
  bool analysesReady() const;
  /// The runs whose metrics are still being computed.
  int metricsPending() const { return m_metricsPending; }
  /// The six figures of the analyses pane, in the paper's order.
  std::vector<QCustomPlot*> figures() const;
  QString analysesText() const;

  /// The problems met while reading the file, for the status line and the tests.
  const QStringList& problems() const { return m_problems; }

  /// The recently opened databases, newest first (QSettings "review/recent").
  static QStringList recentDatabases();

 signals:
  /// The analyses asked for last are on screen.
  void analysesShown();

 private:
  void buildUi();
  void buildMenu();
  void showRuns();
  void computeMissingMetrics();
  void metricsArrived(std::int64_t runId, std::int64_t steps,
                      const std::optional<store::StoredMetrics>& metrics, const QString& error);
  void showStatus();
  void rememberRecent(const QString& path);

  std::unique_ptr<store::StudyDatabase> m_db;
  std::vector<store::RunRow> m_runRows;
  QStringList m_problems;
  int m_metricsPending = 0;

  RunBrowser* m_browser;
  ReplayPane* m_replay;
  AnalysesPane* m_analyses;
  ReviewLoader* m_loader;
  ReviewTiming m_timing;
};

}  // namespace ui
}  // namespace acrl

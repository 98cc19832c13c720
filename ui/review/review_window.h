#pragma once

#include <QComboBox>
#include <QLabel>
#include <QMainWindow>
#include <QPushButton>
#include <QSlider>
#include <QTextBrowser>
#include <QTimer>
#include <QTreeWidget>
#include <memory>
#include <optional>

#include "core/store/study_database.h"
#include "core/study/metrics.h"
#include "core/study/parameters.h"
#include "ui/review/review_timing.h"

class QCustomPlot;

namespace acrl {
namespace ui {

class ArmView;
class LivePlots;

/// Offline review of a study database: every participant's runs and the simulated ones, with
/// status, condition and the paper's metrics; and the replay of one run with a timeline
/// scrubber, play/pause and 1×, 4× or 16× speed, in which the arm view shows the logged angles
/// and the three plots follow the cursor. Interrupted and aborted runs open too, flagged. A
/// damaged database gives a clear message, and whatever can still be read is shown.
///
/// GUI thread only. Opens its own connection to the file.
class ReviewWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit ReviewWindow(QWidget* parent = nullptr);
  ~ReviewWindow() override;

  /// Opens `path` for review (never creating it). Returns false, after saying why, when nothing
  /// of it can be read.
  bool openDatabase(const QString& path);
  /// Shows run `runId` at its first step. False if it has no readable steps.
  bool openRun(std::int64_t runId);
  /// Moves the replay cursor to `step` (clamped).
  void scrubTo(std::int64_t step);
  void setPlaying(bool playing);
  /// 1, 4 or 16 steps of the run per 30 ms.
  void setSpeed(int factor);

  std::int64_t cursor() const { return m_cursor; }
  const std::vector<StepRecord>& records() const { return m_records; }
  ArmView* armView() const { return m_armView; }
  LivePlots* plots() const { return m_plots; }
  QTreeWidget* runList() const { return m_runs; }
  QLabel* metricsLabel() const { return m_metrics; }
  /// Draws the paper's Figures 1–6 and the statistics of study `studyId` in the analyses tab.
  /// False, with the reason shown, if the study cannot be analysed.
  bool showAnalyses(std::int64_t studyId);
  /// The six figures of the analyses tab, in the paper's order.
  const std::vector<QCustomPlot*>& figures() const { return m_figures; }
  QString analysesText() const;

  /// The problems met while reading the file, for the status line and the tests.
  const QStringList& problems() const { return m_problems; }

  /// The recently opened databases, newest first (QSettings "review/recent").
  static QStringList recentDatabases();

 private:
  void buildUi();
  void buildMenu();
  void buildControls();
  QWidget* buildReplay();
  QWidget* buildAnalyses();
  void fillRuns();
  void showCursor();
  void tick();
  void rememberRecent(const QString& path);

  std::unique_ptr<store::StudyDatabase> m_db;
  std::vector<store::RunRow> m_runRows;
  std::vector<StepRecord> m_records;
  std::vector<PressEvent> m_presses;
  Parameters m_params;
  std::int64_t m_cursor = 0;
  int m_speed = 1;
  QStringList m_problems;

  QTreeWidget* m_runs;
  ArmView* m_armView;
  LivePlots* m_plots;
  QSlider* m_slider;
  QPushButton* m_play;
  QComboBox* m_speedBox;
  QLabel* m_stepLabel;
  QLabel* m_metrics;
  QTimer m_timer;
  QComboBox* m_studyBox;
  std::vector<QCustomPlot*> m_figures;
  QTextBrowser* m_statistics;
  ReviewTiming m_timing;
};

}  // namespace ui
}  // namespace acrl

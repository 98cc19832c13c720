#pragma once

#include <cstdint>
#include <vector>

#include <QWidget>

#include "core/session/press_queue.h"
#include "core/study/step_record.h"
#include "core/task/mirror_task.h"

class QCPAxisRect;
class QCPGraph;
class QCPLegend;
class QCustomPlot;

namespace acrl {
namespace ui {

/// The experimenter's live plots: three plots stacked on one shared step axis (x = step index),
/// scrolling over the last windowSteps() steps.
///   1. angle (rad): the target (right elbow), the learner (left elbow), the band
///      target ± threshold, and the agent's intent: the angle its mean action mu aims at and
///      the band mu ± sigma spans (AgentIntent, core/session/agent_intent.h: the learner's
///      angle before the step plus the clipped displacement, clamped to the joint);
///   2. EMG (0..1): the ideal signal, the signal in use and, once fed, the raw Myo envelope;
///   3. reward: the MDP reward, the smeared human reward h_t and the + / − presses.
/// Each graph holds at most maxPointsPerGraph() points: older ones are dropped as new ones
/// arrive, so memory stays flat over a whole run. Every append queues one replot, which Qt
/// runs from the event loop.
///
/// Thread contract: GUI thread only. Feed it from a timer with what the session log's reader
/// returned since the last tick.
class LivePlots : public QWidget {
  Q_OBJECT

 public:
  /// One target window of 800 steps (docs/design.md section 3.1, Timing and the task).
  static constexpr int kDefaultWindowSteps = 800;
  /// The MDP reward's threshold, rad (docs/design.md section 3.5, Reward and human feedback).
  static constexpr double kDefaultThresholdRad = 0.05;
  /// The right elbow's range, rad (docs/design.md section 3.1, Timing and the task).
  static constexpr double kDefaultAngleMinRad = 0.0349;
  static constexpr double kDefaultAngleMaxRad = 1.5446;

  explicit LivePlots(QWidget* parent = nullptr);
  ~LivePlots() override;

  /// Adds the steps' records (in step order) and the presses among them; a press is drawn at
  /// (appliedStep, value), and one not yet applied (appliedStep < 0) or of value 0 is skipped.
  /// Scrolls the x range to end at the latest step, drops points left of it and queues a replot.
  void append(const std::vector<StepRecord>& records, const std::vector<PressEvent>& presses);
  /// Adds one value of the raw Myo envelope (0..1) at `step`. The graph shows from its first
  /// value on; a later value for the same step replaces the earlier one.
  void appendEnvelope(std::int64_t step, double value);

  /// Half-width of the band around the target, rad; redraws the band of the points held.
  void setThreshold(double rad);
  double threshold() const { return m_thresholdRad; }
  /// Number of steps shown; values below 2 count as 2. Points already dropped stay dropped.
  void setWindowSteps(int steps);
  int windowSteps() const { return m_windowSteps; }
  /// The angle plot's y range is [minRad, maxRad] plus a margin of 5 % of the span each side.
  /// The bounds may come in either order.
  void setAngleRange(double minRad, double maxRad);
  /// The task the records come from: its threshold (setThreshold()), joint range
  /// (setAngleRange()), and the clipping and starting angle that map mu and sigma to angles.
  void setTask(const MirrorTaskConfig& task);
  /// The learner's angle before the next record appended (its intent starts there); after
  /// clear(), the task's initial angle. For a window that starts later than step 0.
  void setLearnerBefore(double rad) { m_learnerBeforeRad = rad; }
  /// Drops every point and starts the x range again at step 0.
  void clear();

  /// The most points any one graph holds: the window plus a lead-in point left of it, so that
  /// lines run in from the left edge.
  int maxPointsPerGraph() const { return m_windowSteps + kLeadInSteps; }
  /// The largest number of points held by any graph.
  int pointCount() const;

  QCustomPlot* plot() { return m_plot; }
  /// The intent's graphs: its mean, and the lower and upper edges of mu ± sigma.
  const QCPGraph* intentMeanGraph() const { return m_intentMean; }
  const QCPGraph* intentLowGraph() const { return m_intentLow; }
  const QCPGraph* intentHighGraph() const { return m_intentHigh; }
  QSize sizeHint() const override { return {900, 600}; }

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  // each legend's entries in as many columns as the plot's width holds
  void wrapLegends();
  static constexpr int kLeadInSteps = 1;

  void setUpAxes();
  void setUpGraphs();
  /// Scrolls all three x ranges to end at m_latestStep and drops the points left of them.
  void scrollAndTrim();
  void fitRewardRange();
  void redrawBand();

  QCustomPlot* m_plot;
  QCPAxisRect* m_angleRect = nullptr;
  QCPAxisRect* m_emgRect = nullptr;
  QCPAxisRect* m_rewardRect = nullptr;
  std::vector<QCPLegend*> m_legends;  // the three plots' legends
  QCPLegend* m_emgLegend = nullptr;   // the envelope joins it with its first value

  QCPGraph* m_bandLow = nullptr;     // target - threshold
  QCPGraph* m_bandHigh = nullptr;    // target + threshold, filled down to m_bandLow
  QCPGraph* m_intentLow = nullptr;   // the intent's mu - sigma
  QCPGraph* m_intentHigh = nullptr;  // mu + sigma, filled down to m_intentLow
  QCPGraph* m_intentMean = nullptr;  // mu
  QCPGraph* m_target = nullptr;
  QCPGraph* m_learner = nullptr;
  QCPGraph* m_idealEmg = nullptr;
  QCPGraph* m_emg = nullptr;
  QCPGraph* m_envelope = nullptr;
  QCPGraph* m_rewardMdp = nullptr;
  QCPGraph* m_rewardHuman = nullptr;
  QCPGraph* m_pressPlus = nullptr;
  QCPGraph* m_pressMinus = nullptr;
  std::vector<QCPGraph*> m_graphs;  // all of the above

  double m_thresholdRad = kDefaultThresholdRad;
  MirrorTaskConfig m_task;
  double m_learnerBeforeRad = m_task.initialAngleRad;
  int m_windowSteps = kDefaultWindowSteps;
  std::int64_t m_latestStep = -1;  // -1: nothing appended yet
};

}  // namespace ui
}  // namespace acrl

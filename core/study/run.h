#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/learning/actor_critic.h"
#include "core/learning/tile_coder.h"
#include "core/random/rng.h"
#include "core/robot/arm.h"
#include "core/signals/control_source.h"
#include "core/signals/feedback_source.h"
#include "core/signals/feedback_trace.h"
#include "core/signals/scripted_feedback.h"
#include "core/study/conditions.h"
#include "core/study/metrics.h"
#include "core/study/parameters.h"
#include "core/study/step_record.h"
#include "core/task/mirror_task.h"

namespace acrl {

/// A run that cannot start: invalid parameters, or an input stream that is missing or short.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where a run diverged: the first step whose agent produced a non-finite value, and which
/// value (nonFiniteAgentValue()). step < 0: it did not.
struct RunDivergence {
  std::int64_t step = -1;
  std::string value;
  bool happened() const { return step >= 0; }
  /// "diverged at step 123 (delta is not finite)"
  std::string text() const;
};

/// One run of the mirrored-elbow task with an actor-critic learner, stepped one control step at
/// a time. Each step t:
///   1. the agent's policy at s_t = (emg_t, learner angle) gives mu, sigma; a ~ N(mu, sigma);
///   2. the task applies a (clipped) and the arms move;
///   3. the feedback source's presses go into the smear trace: r = r_MDP + h_t;
///   4. s_{t+1} is read (the next control value, the new angle) and Algorithm 1 updates.
/// Given the same parameters, seed and input streams, the records are identical bit for bit.
///
/// The run keeps references to the arm and sources, which must outlive it. step() allocates
/// nothing. Not thread-safe: a live session steps it from one thread only.
class Run {
 public:
  /// Throws RunError if the parameters are invalid or the control stream is shorter than
  /// params.steps.
  Run(const Parameters& params, Arm& arm, ControlSource& control, FeedbackSource& feedback,
      std::uint64_t seed);

  /// All steps run, or the run diverged (see divergence()).
  bool done() const { return m_step >= m_params.steps || m_divergence.happened(); }
  /// Set by the step whose agent produced a non-finite value (mu, sigma, action, delta, the
  /// learner's angle or the weights it updated): that step's record, the last, shows it, and
  /// the run stops there. A caller records the run as diverged at divergence().step.
  const RunDivergence& divergence() const { return m_divergence; }
  /// Index of the next step to run.
  std::int64_t stepIndex() const { return m_step; }
  /// Runs step stepIndex() and returns its record. Throws std::logic_error once done().
  StepRecord step();

  const ActorCritic& agent() const { return m_agent; }
  const Parameters& parameters() const { return m_params; }
  /// Presses counted so far; with a feedback budget, at most feedback.budget.
  std::int64_t pressesCounted() const { return m_pressesCounted; }

 private:
  // `presses` with those beyond the feedback budget moved to `refused`
  Presses withinBudget(Presses presses);

  Parameters m_params;
  Arm& m_arm;
  ControlSource& m_control;
  FeedbackSource& m_feedback;
  TileCoder m_tiles;
  ActorCritic m_agent;
  MirrorTask m_task;
  FeedbackTrace m_trace;
  Rng m_rng;

  std::int64_t m_step = 0;
  std::int64_t m_pressesCounted = 0;
  RunDivergence m_divergence;
  double m_emg = 0.0;  // control signal of the current state s_t
  double m_previousAbsError = 0.0;
  std::vector<int> m_x, m_xNext;  // active features of s_t and s_{t+1}
};

/// Caller-supplied streams for the conditions a participant takes part in.
struct RunInputs {
  std::optional<std::vector<double>> control;  ///< per-step control signal (C, C+F)
  /// Where `control` came from, recorded as the run's control source (e.g. "file:pilot.csv");
  /// empty: "scripted".
  std::string controlName;
  std::optional<std::vector<ScriptedPress>> presses;  ///< button presses (C+F, F)
};

/// A finished run: every step's record, its metrics, and what produced it.
struct RunResult {
  std::vector<StepRecord> records;
  RunMetrics metrics;
  std::string arm;
  std::string controlSource;
  std::string feedbackSource;
  /// Set when the run stopped at a non-finite value; records then ends with that step, and
  /// metrics are those of the steps before it.
  RunDivergence divergence;
};

/// The arm the parameters name, from core/robot's factory (arm_factory.h). Throws RunError for
/// an unknown arm or a robot model that cannot be used.
std::unique_ptr<Arm> makeArm(const Parameters& params);

/// Checks, without running, that simulateRun() can start: valid parameters, and every input
/// stream the condition needs present and long enough. Throws RunError.
void checkRunInputs(const Parameters& params, const Condition& condition, const RunInputs& inputs);

/// Sets result.divergence and result.metrics from the finished `run` and result.records (a
/// diverged run's metrics leave out its last, non-finite step).
void measureRun(const Run& run, RunResult& result);

/// Runs a whole condition: simulated sources where the condition simulates, the supplied
/// inputs where a participant takes part. Throws RunError if an input the condition needs is
/// missing or too short.
RunResult simulateRun(const Parameters& params, const Condition& condition, std::uint64_t seed,
                      const RunInputs& inputs = {});
/// The same run, its records kept in the memory of `records` (whatever it holds is dropped):
/// a caller that runs many, such as a batch worker, hands back the last run's records, and the
/// run fills pages already in use rather than new ones the kernel must map and clear.
RunResult simulateRun(const Parameters& params, const Condition& condition, std::uint64_t seed,
                      const RunInputs& inputs, std::vector<StepRecord> records);

}  // namespace acrl

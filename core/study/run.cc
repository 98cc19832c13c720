#include "core/study/run.h"

#include <algorithm>
#include <cmath>

#include "core/learning/divergence.h"
#include "core/robot/arm_factory.h"
#include "core/signals/scripted_control.h"
#include "core/signals/simulated_emg.h"
#include "core/signals/simulated_trainer.h"
#include "core/study/learner_config.h"

namespace acrl {
namespace {

const Parameters& checked(const Parameters& params) {
  const std::vector<std::string> errors = params.validate();
  if (!errors.empty()) {
    std::string text = "invalid parameters:";
    for (const std::string& e : errors) text += "\n  " + e;
    throw RunError(text);
  }
  return params;
}

}  // namespace

std::string RunDivergence::text() const {
  return "diverged at step " + std::to_string(step) + " (" + value + " is not finite)";
}

Run::Run(const Parameters& params, Arm& arm, ControlSource& control, FeedbackSource& feedback,
         std::uint64_t seed)
    : m_params(checked(params)),
      m_arm(arm),
      m_control(control),
      m_feedback(feedback),
      m_tiles(m_params.tiles),
      m_agent(learnerConfig(m_params)),
      m_task(m_params.task, m_arm),
      m_trace(m_params.feedback.smear),
      m_rng(seed, RngStream::kAgent),
      m_x(static_cast<std::size_t>(m_tiles.numActive())),
      m_xNext(static_cast<std::size_t>(m_tiles.numActive())) {
  if (const auto length = control.length(); length && *length < m_params.steps)
    throw RunError("the control stream has " + std::to_string(*length) + " values; the run needs " +
                   std::to_string(m_params.steps));
  m_task.reset();
  m_previousAbsError = std::abs(m_task.learnerAngle() - m_task.targetAngle());
  m_emg = m_control.signal(0);
  m_tiles.activeFeatures(m_emg, m_task.normalisedLearnerAngle(), m_x.data());
}

Presses Run::withinBudget(Presses presses) {
  const FeedbackConfig& f = m_params.feedback;
  if (f.budget > 0 && m_pressesCounted + presses.count > f.budget) {
    // the presses beyond the budget are refused: the step counts the rewards first, then the
    // punishments, up to what is left
    const auto left = static_cast<int>(f.budget - m_pressesCounted);
    const int rewards = std::min(presses.rewards, left);
    const int punishments = std::min(presses.punishments, left - rewards);
    presses.refused += presses.count - rewards - punishments;
    presses.rewards = rewards;
    presses.punishments = punishments;
    presses.count = rewards + punishments;
    presses.value = rewards * f.rewardValue + punishments * f.punishValue;
  }
  m_pressesCounted += presses.count;
  return presses;
}

StepRecord Run::step() {
  if (done()) throw std::logic_error("Run::step() after the last step");
  const std::int64_t t = m_step;
  const int n = m_tiles.numActive();

  // act: a ~ N(mu, sigma) at s_t
  const Policy pi = m_agent.policy(m_x.data(), n);
  const double a = pi.mu + pi.sigma * m_rng.normal();
  const TaskOutcome out = m_task.step(t, a);

  // reward: r = r_MDP + h_t, h_t = presses_t + smear·h_{t-1}
  const double absError = std::abs(out.errorRad);
  const Presses presses = withinBudget(m_feedback.presses(t, {absError, m_previousAbsError}));
  const double h = m_trace.update(presses.value);
  const double r = out.rewardMdp + h;

  // observe s_{t+1}; the last step bootstraps from its own control value
  const double emgNext = t + 1 < m_params.steps ? m_control.signal(t + 1) : m_emg;
  m_tiles.activeFeatures(emgNext, m_task.normalisedLearnerAngle(), m_xNext.data());
  const double delta = m_agent.update(m_x.data(), n, a, pi, r, m_xNext.data(), n);

  StepRecord rec;
  rec.step = t;
  rec.timeS = static_cast<double>(t) * m_params.stepMs / 1000.0;
  rec.targetRad = out.targetRad;
  rec.learnerRad = out.learnerRad;
  rec.errorRad = out.errorRad;
  rec.emg = m_emg;
  rec.idealEmg = idealEmg(m_params.task.trajectory, t);
  rec.action = a;
  rec.mu = pi.mu;
  rec.sigma = pi.sigma;
  rec.rewardMdp = out.rewardMdp;
  rec.presses = presses.value;
  rec.pressCount = presses.count;
  rec.rewardCount = presses.rewards;
  rec.punishCount = presses.punishments;
  rec.refusedCount = presses.refused;
  rec.rewardHuman = h;
  rec.rewardTotal = r;
  rec.delta = delta;
  const bool weightsFinite =
      m_agent.weightsFinite(m_x.data(), n) && m_agent.weightsFinite(m_xNext.data(), n);
  if (std::string bad =
          nonFiniteAgentValue({pi.mu, pi.sigma, a, delta, out.learnerRad, weightsFinite});
      !bad.empty())
    m_divergence = {t, std::move(bad)};

  m_x.swap(m_xNext);
  m_emg = emgNext;
  m_previousAbsError = absError;
  ++m_step;
  return rec;
}

namespace {

ArmSpec armSpec(const Parameters& params) {
  return {params.arm, params.armModel, params.stepMs / 1000.0, params.task.joint.minRad,
          params.task.joint.maxRad};
}

}  // namespace

std::unique_ptr<Arm> makeArm(const Parameters& params) {
  try {
    return makeArm(armSpec(params));
  } catch (const ArmSpecError& e) {  // a run that cannot start
    throw RunError(e.what());
  }
}

namespace {

// The checks of checkRunInputs() other than the robot model's, which makeArm() makes anyway.
// A caller-supplied stream under the name of where it came from.
class NamedScriptedControl final : public ControlSource {
 public:
  NamedScriptedControl(std::vector<double> values, std::string name)
      : m_inner(std::move(values)), m_name(std::move(name)) {}
  double signal(std::int64_t step) override { return m_inner.signal(step); }
  std::optional<std::int64_t> length() const override { return m_inner.length(); }
  std::string name() const override { return m_name; }

 private:
  ScriptedControl m_inner;
  std::string m_name;
};

void checkStreams(const Parameters& params, const Condition& condition, const RunInputs& inputs) {
  checked(params);
  if (params.arm != "simbody" && !params.armModel.empty())
    throw RunError("a robot model file only applies to the simbody arm (arm=simbody)");
  if (condition.control == ControlKind::kHuman) {
    if (!inputs.control)
      throw RunError("condition " + std::string(condition.label) +
                     " needs the participant's control signal as an input stream");
    if (static_cast<std::int64_t>(inputs.control->size()) < params.steps)
      throw RunError("the control stream has " + std::to_string(inputs.control->size()) +
                     " values; the run needs " + std::to_string(params.steps));
  }
  if (condition.feedback == FeedbackKind::kHuman && !inputs.presses)
    throw RunError("condition " + std::string(condition.label) +
                   " needs the participant's button presses as an input stream");
}

}  // namespace

void checkRunInputs(const Parameters& params, const Condition& condition, const RunInputs& inputs) {
  checkStreams(params, condition, inputs);
  if (params.arm != "simbody") return;
  try {
    robotModel(armSpec(params));
  } catch (const ArmSpecError& e) {
    throw RunError(e.what());
  }
}

void measureRun(const Run& run, RunResult& result) {
  result.divergence = run.divergence();
  if (result.divergence.happened() && !result.records.empty()) {  // the steps still finite
    const std::vector<StepRecord> finite(result.records.begin(), result.records.end() - 1);
    result.metrics = computeMetrics(finite, run.parameters());
  } else {
    result.metrics = computeMetrics(result.records, run.parameters());
  }
}

RunResult simulateRun(const Parameters& params, const Condition& condition, std::uint64_t seed,
                      const RunInputs& inputs) {
  return simulateRun(params, condition, seed, inputs, {});
}

RunResult simulateRun(const Parameters& params, const Condition& condition, std::uint64_t seed,
                      const RunInputs& inputs, std::vector<StepRecord> records) {
  checkStreams(params, condition, inputs);
  std::unique_ptr<Arm> arm = makeArm(params);  // loads and checks the robot model once

  std::unique_ptr<ControlSource> control;
  if (condition.control == ControlKind::kSimulated) {
    control = std::make_unique<SimulatedEmg>(params.emg, params.task.trajectory, seed);
  } else {
    control = std::make_unique<NamedScriptedControl>(
        *inputs.control, inputs.controlName.empty() ? "scripted" : inputs.controlName);
  }

  std::unique_ptr<FeedbackSource> feedback;
  switch (condition.feedback) {
    case FeedbackKind::kNone:
      feedback = std::make_unique<NoFeedback>();
      break;
    case FeedbackKind::kSimulatedTrainer:
      feedback = std::make_unique<SimulatedTrainer>(params.trainer, params.feedback,
                                                    params.task.reward.thresholdRad, seed);
      break;
    case FeedbackKind::kHuman:
      feedback = std::make_unique<ScriptedFeedback>(*inputs.presses, params.feedback);
      break;
  }

  Run run(params, *arm, *control, *feedback, seed);
  RunResult result;
  result.records = std::move(records);
  result.records.clear();
  result.records.reserve(static_cast<std::size_t>(params.steps));
  while (!run.done()) result.records.push_back(run.step());
  measureRun(run, result);
  result.arm = arm->name();
  result.controlSource = control->name();
  result.feedbackSource = feedback->name();
  return result;
}

}  // namespace acrl

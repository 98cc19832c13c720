#include "core/study/simulated_participant.h"

#include <memory>

#include "core/signals/feedback_source.h"

namespace acrl {

std::vector<SimulatedParticipant> simulatedParticipants(int count) {
  std::vector<SimulatedParticipant> out;
  for (int i = 0; i < count; ++i) {
    // u runs over [0, 1] across the participants; the second spread is offset so that a noisy
    // controller is not always also the most eager trainer
    const double u = count > 1 ? static_cast<double>(i) / (count - 1) : 0.5;
    const double v = count > 1 ? static_cast<double>((i + 1) % count) / (count - 1) : 0.5;
    SimulatedParticipant p;
    p.emg.noiseSd = 0.05 + 0.10 * u;
    p.emg.delaySteps = static_cast<int>(8 * v + 0.5);
    p.trainer.pGive = 0.05 + 0.10 * v;
    p.trainer.pCorrect = 0.7 + 0.2 * u;
    out.push_back(p);
  }
  return out;
}

RunResult simulateParticipantRun(const Parameters& params, const Condition& condition,
                                 const SimulatedParticipant& participant, std::uint64_t seed) {
  if (!condition.needsParticipant()) return simulateRun(params, condition, seed);
  std::unique_ptr<Arm> arm = makeArm(params);
  // the participant's control where the condition takes it, else the simulated default
  SimulatedEmg control(condition.control == ControlKind::kHuman ? participant.emg : params.emg,
                       params.task.trajectory, seed);
  std::unique_ptr<FeedbackSource> feedback;
  if (condition.humanFeedback())
    feedback = std::make_unique<SimulatedTrainer>(participant.trainer, params.feedback,
                                                  params.task.reward.thresholdRad, seed);
  else
    feedback = std::make_unique<NoFeedback>();

  Run run(params, *arm, control, *feedback, seed);
  RunResult result;
  result.records.reserve(static_cast<std::size_t>(params.steps));
  while (!run.done()) result.records.push_back(run.step());
  measureRun(run, result);
  result.arm = arm->name();
  result.controlSource =
      condition.control == ControlKind::kHuman ? "simulated participant" : control.name();
  result.feedbackSource = feedback->name();
  return result;
}

}  // namespace acrl

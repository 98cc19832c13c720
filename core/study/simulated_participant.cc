#include "core/study/simulated_participant.h"

#include <memory>

#include "core/human/dual_task.h"
#include "core/human/human_control.h"
#include "core/human/human_trainer.h"
#include "core/signals/feedback_source.h"
#include "core/signals/simulated_emg.h"

namespace acrl {

std::vector<SimulatedParticipant> simulatedParticipants(const human::Population& population,
                                                        int count, std::uint64_t seed) {
  std::vector<SimulatedParticipant> out;
  for (const human::HumanParams& h : human::drawParticipants(population, count, seed))
    out.push_back({h, population.name});
  return out;
}

std::vector<SimulatedParticipant> simulatedParticipants(int count) {
  // "even" draws nothing at random: the seed does not matter
  return simulatedParticipants(human::loadPopulation("even"), count, 0);
}

namespace {

std::string withPopulation(const std::string& source, const SimulatedParticipant& p) {
  return p.population.empty() ? source : source + " (" + p.population + ")";
}

}  // namespace

std::string simulatedParticipantSource(const SimulatedParticipant& participant) {
  return withPopulation("simulated participant", participant);
}

std::string simulatedTrainerSource(const SimulatedParticipant& participant) {
  return withPopulation("simulated trainer", participant);
}

RunResult simulateParticipantRun(const Parameters& params, const Condition& condition,
                                 const SimulatedParticipant& participant, std::uint64_t seed) {
  if (!condition.needsParticipant()) return simulateRun(params, condition, seed);
  std::unique_ptr<Arm> arm = makeArm(params);
  const bool humanControl = condition.control == ControlKind::kHuman;
  // C+F: both tasks at once, at the participant's own cost
  const human::HumanParams person = humanControl && condition.humanFeedback()
                                        ? human::underDualTask(participant.human)
                                        : participant.human;
  const TrajectoryConfig& trajectory = params.task.trajectory;
  std::unique_ptr<ControlSource> control;
  if (humanControl)
    control = std::make_unique<human::HumanControl>(person.control, trajectory, seed,
                                                    simulatedParticipantSource(participant));
  else
    control = std::make_unique<SimulatedEmg>(params.emg, trajectory, seed);
  std::unique_ptr<FeedbackSource> feedback;
  if (condition.humanFeedback())
    feedback = std::make_unique<human::HumanTrainer>(person.feedback, params.feedback,
                                                     params.task.reward.thresholdRad, trajectory,
                                                     seed, simulatedTrainerSource(participant));
  else
    feedback = std::make_unique<NoFeedback>();

  Run run(params, *arm, *control, *feedback, seed);
  RunResult result;
  result.records.reserve(static_cast<std::size_t>(params.steps));
  while (!run.done()) result.records.push_back(run.step());
  measureRun(run, result);
  result.arm = arm->name();
  result.controlSource = control->name();
  result.feedbackSource = feedback->name();
  return result;
}

}  // namespace acrl

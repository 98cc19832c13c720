#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/human/human_params.h"
#include "core/human/population.h"
#include "core/study/conditions.h"
#include "core/study/parameters.h"
#include "core/study/run.h"

namespace acrl {

/// A stand-in participant for demo studies and pilots without people (docs/design.md section 3.8,
/// The human model): their control signal is human::HumanControl, their feedback
/// human::HumanTrainer, both with their own parameters, drawn from a population.
struct SimulatedParticipant {
  human::HumanParams human;
  std::string population;  ///< the name of the population drawn from, recorded with each run
};

/// `count` participants of `population`, drawn with `seed`, in enrolment order.
std::vector<SimulatedParticipant> simulatedParticipants(const human::Population& population,
                                                        int count, std::uint64_t seed);
/// `count` participants of the built-in population "even": noise 0.05-0.15, delays 0-8 steps,
/// feedback rates 0.05-0.15 and accuracy 0.7-0.9, spread evenly (not drawn at random).
std::vector<SimulatedParticipant> simulatedParticipants(int count);

/// "simulated participant (POPULATION)", the name a run records for the participant's control
/// signal; "simulated participant" without a population name.
std::string simulatedParticipantSource(const SimulatedParticipant& participant);
/// "simulated trainer (POPULATION)", the same for their feedback.
std::string simulatedTrainerSource(const SimulatedParticipant& participant);

/// One run of a human condition (C, C+F or F) with `participant` in the person's place; for
/// the simulated conditions the same as simulateRun(). In C+F the participant is as
/// human::underDualTask() makes them. The run's control and feedback sources are named by
/// simulatedParticipantSource() and simulatedTrainerSource(); F's control is the simulated EMG.
RunResult simulateParticipantRun(const Parameters& params, const Condition& condition,
                                 const SimulatedParticipant& participant, std::uint64_t seed);

}  // namespace acrl

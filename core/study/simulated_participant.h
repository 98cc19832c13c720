#pragma once

#include <cstdint>
#include <vector>

#include "core/signals/simulated_emg.h"
#include "core/signals/simulated_trainer.h"
#include "core/study/conditions.h"
#include "core/study/parameters.h"
#include "core/study/run.h"

namespace acrl {

/// A stand-in participant for demo studies and pilots without people: their control signal is
/// the simulated EMG with their own noise and reaction delay, their feedback the simulated
/// trainer with their own rates. Participants differ, as real ones do, so a demo study's
/// figures and statistics have something to show.
struct SimulatedParticipant {
  SimulatedEmgConfig emg;  ///< used where the condition takes the participant's control (C, C+F)
  TrainerConfig trainer;   ///< used where it takes their feedback (C+F, F)
};

/// `count` participants with noise 0.05–0.15, delays 0–8 steps, feedback rates 0.05–0.15 and
/// accuracy 0.7–0.9, spread evenly (not drawn at random), in enrolment order.
std::vector<SimulatedParticipant> simulatedParticipants(int count);

/// One run of a human condition (C, C+F or F) with `participant` in the person's place; for
/// the simulated conditions the same as simulateRun(). The run's control and feedback sources
/// are named "simulated participant" and "simulated trainer".
RunResult simulateParticipantRun(const Parameters& params, const Condition& condition,
                                 const SimulatedParticipant& participant, std::uint64_t seed);

}  // namespace acrl

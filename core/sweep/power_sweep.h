#pragma once

#include <cstdint>
#include <vector>

#include "core/power/power_curve.h"
#include "core/power/power_design.h"
#include "core/sweep/sweep_collect.h"
#include "core/sweep/sweep_plan.h"
#include "core/sweep/sweep_task_result.h"

namespace acrl {

/// A power analysis as a sweep (docs/design.md section 4, Power analysis; "Parameter
/// sweeps"), so that `sweep run`, `sweep slurm`, `sweep status` and `sweep collect` take it as
/// they take a grid of runs: one grid key, "participants" (the study sizes), no conditions,
/// and `replications` tasks per size. Task (k, i) is replication i of the k-th size, with the
/// study seed power::replicationSeed(seed, size, i): the replication `acrl-cli power` runs in
/// one process with the same seed, to the same result.
/// Throws SweepError for what power::analysePower() refuses.
SweepPlan makePowerSweepPlan(const power::PowerDesign& design, const std::vector<int>& participants,
                             int replications, std::uint64_t seed);

/// The design a power plan carries; throws SweepError naming plan.json when it does not read.
power::PowerDesign powerDesignOf(const SweepPlan& plan);
/// The study sizes of a power plan, in its order.
std::vector<int> powerParticipantsOf(const SweepPlan& plan);

/// Runs one replication: the study of the task's seed simulated and tested as the report
/// tests it. A replication that throws is returned with status "failed" and the message.
SweepTaskResult runPowerTask(const power::PowerDesign& design, const SweepTask& task);

/// The collected replications of a power plan as the analysis `acrl-cli power` writes: the
/// points of the power curve and every replication, by size, then by index.
power::PowerAnalysis powerAnalysisOf(const SweepResults& results);

}  // namespace acrl

#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/human/population.h"
#include "core/io/json.h"
#include "core/study/conditions.h"
#include "core/study/parameters.h"
#include "core/study/simulated_participant.h"
#include "core/sweep/sweep_grid.h"

namespace acrl {

/// What a sweep's tasks are: simulated runs (a grid point, a condition and a seed each), or
/// the replications of a power analysis (docs/design.md section 4, Power analysis: a whole
/// simulated study each, at the study size its grid point gives).
enum class SweepKind { kRuns, kPower };

/// One numbered task of a sweep: a grid point, a condition and a seed. In a power plan the
/// condition is empty, `run` is the replication's index and `seed` its study seed.
struct SweepTask {
  int number = 0;  ///< 1-based, the order of plan.json's "tasks"
  int point = 0;   ///< 1-based grid point: the first grid key varies slowest
  std::string condition;
  int run = 0;  ///< 0-based run number within the point and condition
  std::uint64_t seed = 0;
  std::map<std::string, std::string> values;  ///< grid key -> value, as text
};

/// A planned sweep (docs/design.md, "Parameter sweeps"): base parameters, the grid, the
/// conditions, runs seeds from `seed` (run r: seed + r, the same at every point and condition,
/// as batch pairs them), and every grid point x condition x seed as a numbered task:
/// number = ((point - 1) x conditions + condition index) x runs + run + 1.
struct SweepPlan {
  SweepKind kind = SweepKind::kRuns;
  /// A power plan's design (core/power/power_task.h powerDesignJson()); its one grid key is
  /// "participants" and its `runs` the replications per study size.
  JsonValue powerDesign;
  Parameters base;
  std::vector<GridAxis> grid;
  /// Each value of the grid's "population" key (kPopulationKey), read when the plan was made
  /// and kept in plan.json, so that every node runs the same participants.
  std::map<std::string, human::Population> populations;
  std::vector<std::string> conditions;
  int runs = 1;
  std::uint64_t seed = 1;
  bool keepSteps = false;  ///< write each task's per-step CSV too
  std::vector<SweepTask> tasks;

  int pointCount() const;
  /// The parameters of `task`: the base with its grid values applied (not validated).
  Parameters parametersOf(const SweepTask& task) const;
};

/// Builds the plan's tasks from its grid, conditions, runs and seed (each point's parameters
/// validated). With a "population" grid key, the human conditions C, CF and F are run with
/// simulated participants (sweepParticipants()); without one they are refused. Throws
/// SweepError for an unknown condition, a key swept twice, no runs, a population that does not
/// load, or a point whose parameters are invalid together.
SweepPlan makeSweepPlan(Parameters base, std::vector<GridAxis> grid,
                        std::vector<std::string> conditions, int runs, std::uint64_t seed,
                        bool keepSteps);

/// The simulated participants of each population of a plan: participants[value][r] takes run r
/// (seed + r) of every point of that population and every condition, drawn with the plan's
/// seed (simulatedParticipants(population, runs, seed)), as a study's participants are the
/// same people in each condition.
std::map<std::string, std::vector<SimulatedParticipant>> sweepParticipants(const SweepPlan& plan);

/// Reads "simC,simCF" into condition codes; throws SweepError for an unknown or repeated one.
std::vector<std::string> parseSweepConditions(const std::string& list);

/// plan.json: {"format": "acrl-sweep-plan", "version": 1, "kind": "runs"|"power" (runs when
/// absent), "power_design": {...} (power plans), "populations": {value: population file}
/// (with a population key), "parameters": {...}, "grid":
/// [{"key", "values": [text...]}], "conditions": [...], "runs", "seed", "keep_steps",
/// "points", "task_count", "tasks": [{"task", "point", "condition", "run", "seed",
/// "values": {key: text}}]}.
JsonValue sweepPlanJson(const SweepPlan& plan);
/// Reads sweepPlanJson()'s format. The task list is what runs; each entry must name the grid's
/// keys and a planned condition, and be numbered in order. Throws SweepError naming the file.
SweepPlan sweepPlanFromJson(const JsonValue& json, const std::string& sourceName);

/// DIR/plan.json, written atomically; refused (SweepError) if it exists and !force.
void writeSweepPlan(const SweepPlan& plan, const std::filesystem::path& dir, bool force);
/// Reads DIR/plan.json. Throws SweepError (also for a missing or unreadable file).
SweepPlan readSweepPlan(const std::filesystem::path& dir);

}  // namespace acrl

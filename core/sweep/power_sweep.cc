#include "core/sweep/power_sweep.h"

#include <chrono>
#include <exception>
#include <stdexcept>

#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/power/power_task.h"
#include "core/power/replication.h"

namespace acrl {

namespace {
constexpr const char* kParticipantsKey = "participants";
}  // namespace

SweepPlan makePowerSweepPlan(const power::PowerDesign& design, const std::vector<int>& participants,
                             int replications, std::uint64_t seed) {
  try {
    power::checkDesign(design);
  } catch (const std::invalid_argument& e) {
    throw SweepError(e.what());
  }
  if (participants.empty()) throw SweepError("no study size given");
  if (replications < 1) throw SweepError("replications must be at least 1");
  const long long total = static_cast<long long>(participants.size()) * replications;
  if (total > 10000000)
    throw SweepError("the plan has " + std::to_string(total) + " tasks, more than 10,000,000");
  SweepPlan plan;
  plan.kind = SweepKind::kPower;
  plan.powerDesign = power::powerDesignJson(design);
  plan.base = design.params;
  plan.runs = replications;
  plan.seed = seed;
  GridAxis axis;
  axis.key = kParticipantsKey;
  for (std::size_t k = 0; k < participants.size(); ++k) {
    const int n = participants[k];
    if (n < 2) throw SweepError("a study needs at least 2 participants, not " + std::to_string(n));
    for (std::size_t j = 0; j < k; ++j)
      if (participants[j] == n) throw SweepError("study size " + std::to_string(n) + " twice");
    axis.values.push_back(std::to_string(n));
    for (int i = 0; i < replications; ++i) {
      SweepTask t;
      t.number = static_cast<int>(plan.tasks.size()) + 1;
      t.point = static_cast<int>(k) + 1;
      t.run = i;
      t.seed = power::replicationSeed(seed, n, i);
      t.values[kParticipantsKey] = axis.values.back();
      plan.tasks.push_back(std::move(t));
    }
  }
  plan.grid.push_back(std::move(axis));
  return plan;
}

power::PowerDesign powerDesignOf(const SweepPlan& plan) {
  if (plan.kind != SweepKind::kPower) throw SweepError("the sweep is not a power analysis");
  try {
    return power::powerDesignFromJson(plan.powerDesign, "plan.json \"power_design\"");
  } catch (const std::exception& e) {  // a key missing, a population or parameter refused
    throw SweepError(e.what());
  }
}

std::vector<int> powerParticipantsOf(const SweepPlan& plan) {
  if (plan.grid.size() != 1 || plan.grid.front().key != kParticipantsKey)
    throw SweepError("a power plan's one grid key is \"participants\"");
  std::vector<int> out;
  for (const std::string& v : plan.grid.front().values) {
    const auto n = parseInt(v);
    if (!n || *n < 2 || *n > 100000)
      throw SweepError("study size " + quotedForMessage(v) + " is not a whole number >= 2");
    out.push_back(static_cast<int>(*n));
  }
  return out;
}

SweepTaskResult runPowerTask(const power::PowerDesign& design, const SweepTask& task) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  SweepTaskResult r = SweepTaskResult::of(task);
  try {
    const auto it = task.values.find(kParticipantsKey);
    const auto n = it == task.values.end() ? std::nullopt : parseInt(it->second);
    if (!n || *n < 2)
      throw SweepError("task " + std::to_string(task.number) + " has no study size");
    r.test =
        power::testStudy(design, power::simulateStudy(design, static_cast<int>(*n), task.seed));
  } catch (const std::exception& e) {
    r.status = "failed";
    r.message = e.what();
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

power::PowerAnalysis powerAnalysisOf(const SweepResults& results) {
  const std::vector<int> sizes = powerParticipantsOf(results.plan);
  power::PowerAnalysis out;
  std::vector<std::vector<power::ReplicationResult>> bySize(sizes.size());
  for (std::size_t i = 0; i < results.results.size(); ++i) {
    const SweepTaskResult& x = results.results[i];
    const SweepTask& t = results.plan.tasks[i];
    if (!x.test)
      throw SweepError("task " + std::to_string(x.task) + "'s result is not a replication's");
    const std::size_t k = static_cast<std::size_t>(t.point - 1);
    if (k >= sizes.size()) throw SweepError("task " + std::to_string(x.task) + ": no such size");
    power::ReplicationResult r;
    r.participants = sizes[k];
    r.index = t.run;
    r.seed = t.seed;
    r.test = *x.test;
    bySize[k].push_back(r);
  }
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    out.points.push_back(power::powerPoint(sizes[k], bySize[k]));
    out.replications.insert(out.replications.end(), bySize[k].begin(), bySize[k].end());
  }
  return out;
}

}  // namespace acrl

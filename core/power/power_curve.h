#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/power/power_design.h"
#include "core/power/replication.h"

namespace acrl::power {

/// One point of the power curve: the studies of `participants` participants.
struct PowerPoint {
  int participants = 0;
  int replications = 0;
  int rejections = 0;       ///< replications whose test rejected at alpha
  double power = 0.0;       ///< rejections / replications
  double wilsonLow = 0.0;   ///< its 95 % Wilson score interval (core/stats/wilson.h)
  double wilsonHigh = 1.0;  ///< (upper end)
};

/// Replications finished so far, and the total; called from the worker threads, one at a time.
using PowerProgress = std::function<void(int done, int total)>;

/// The whole analysis: every replication 0..replications-1 of every count of `participants`,
/// each runReplication() with `seed`, on `jobs` threads.
struct PowerAnalysis {
  std::vector<PowerPoint> points;               ///< one per count, in the order given
  std::vector<ReplicationResult> replications;  ///< by count, then by index
};

/// Runs the analysis. The result does not depend on `jobs` (each replication has its own
/// seed). Throws std::invalid_argument for a design checkDesign() refuses, no count, a count
/// below 2, replications < 1 or jobs < 1.
PowerAnalysis analysePower(const PowerDesign& design, const std::vector<int>& participants,
                           int replications, std::uint64_t seed, int jobs,
                           const PowerProgress& progress = {});

/// The point of `results` (replications of one count): rejections counted, power and interval.
PowerPoint powerPoint(int participants, const std::vector<ReplicationResult>& results);

/// power.csv: participants,replications,rejections,power,wilson_low,wilson_high, a row a point.
std::string powerCsv(const std::vector<PowerPoint>& points);
/// replications.csv: participants,replication,seed,n,statistic,p,rejected (0/1), a row each;
/// `seed` is the study seed acrl-cli demo-study takes to write that replication's study.
std::string replicationsCsv(const std::vector<ReplicationResult>& results);

/// The smallest count whose power reaches `target`, or 0 when none does.
int participantsForPower(const std::vector<PowerPoint>& points, double target);

}  // namespace acrl::power

#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/power/power_design.h"

namespace acrl::power {

/// The study seed of replication `index` of the studies with `participants` participants, from
/// the analysis seed; below 2^52, so that `acrl-cli demo-study --seed` takes it and writes the
/// same study.
std::uint64_t replicationSeed(std::uint64_t seed, int participants, int index);

/// The seed of a study's run at `position` (0..2) of participant `enrolIndex`: the one the
/// study database gives it (core/store/study_database.cc), so that a replication is the study
/// `acrl-cli demo-study` writes with the same study seed.
std::uint64_t studyRunSeed(std::uint64_t studySeed, std::int64_t enrolIndex, int position);

/// One simulated study's measure: values[c][i] is participant i's value in condition
/// conditions[c], over the participants whose runs of every condition completed (a diverged
/// run is left out, as the report leaves it out).
struct StudySample {
  std::vector<std::string> conditions;
  std::vector<std::vector<double>> values;
  int enrolled = 0;  ///< participants simulated, complete or not
};

/// Simulates the study of replication seed `studySeed`: `participants` participants drawn
/// from design.population with that seed (simulatedParticipants()), each given the next
/// counterbalanced order (ConditionRandomizer), and each of simulatedConditions() run at its
/// position in that order with studyRunSeed(); under design.null, every nullConditions() run
/// is a run of referenceCondition() with its own seed.
StudySample simulateStudy(const PowerDesign& design, int participants, std::uint64_t studySeed);

/// The report's test on one study (core/analysis/study_statistics.cc, the same core/stats
/// functions): Friedman over C, C+F, F, whose p is the exact permutation p where friedmanTest()
/// gives it (n <= 20) and the chi-square one beyond; or the pair's Wilcoxon signed-rank test
/// through pairwiseWilcoxon(), whose p is Holm-adjusted over the report's three pairs for MAE
/// and EMG error and its own p for a feedback measure (the report's one test).
struct ReplicationTest {
  int n = 0;               ///< complete participants: the test's blocks
  bool tested = false;     ///< false with fewer than 2 complete participants, as in the report
  double statistic = 0.0;  ///< Friedman's Q, or Wilcoxon's T = min(W+, W−)
  double p = 1.0;          ///< the p-value compared with alpha
  bool rejected = false;   ///< tested and p <= alpha
};
ReplicationTest testStudy(const PowerDesign& design, const StudySample& sample);

/// One replication: the study of its seed, simulated and tested.
struct ReplicationResult {
  int participants = 0;
  int index = 0;
  std::uint64_t seed = 0;  ///< replicationSeed()
  ReplicationTest test;
};
ReplicationResult runReplication(const PowerDesign& design, int participants, int index,
                                 std::uint64_t seed);

}  // namespace acrl::power

#pragma once

#include <limits>
#include <vector>

namespace acrl {

/// Largest design for which friedmanTest() also computes the exact permutation p-value.
constexpr int kFriedmanExactMaxConditions = 3;
constexpr int kFriedmanExactMaxParticipants = 20;

/// Friedman's rank test of k related samples (conditions measured within participants).
struct FriedmanResult {
  int n = 0;                     ///< participants (blocks)
  int k = 0;                     ///< conditions (treatments)
  std::vector<double> rankSums;  ///< R_j per condition, in input order, average ranks for ties
  double statistic = 0.0;        ///< Q, corrected for ties within participants
  int df = 0;                    ///< k − 1
  /// Asymptotic p-value: the chi-square(k − 1) upper tail at Q. Always computed.
  double p = 1.0;
  /// Whether pExact was computed (k ≤ kFriedmanExactMaxConditions and
  /// n ≤ kFriedmanExactMaxParticipants).
  bool hasExactP = false;
  /// Exact p-value under the permutation null: each participant's ranks (ties included) equally
  /// likely in any of the k! orders; P(Σ R_j² ≥ observed). NaN when hasExactP is false.
  double pExact = std::numeric_limits<double>::quiet_NaN();
  double kendallW = 0.0;  ///< Kendall's coefficient of concordance Q / (n (k − 1)), in [0, 1]
};

/// Friedman test. `conditions[j][i]` is participant i's value under condition j; every
/// condition lists the participants in the same order (complete blocks). Ranks are taken within
/// each participant, ties get average ranks, and
///   Q = [12 / (n k (k + 1)) Σ R_j² − 3 n (k + 1)] / [1 − Σ (t³ − t) / (n (k³ − k))].
/// If every participant ties all conditions, Q is 0/0; the result then reports Q = 0, p = 1,
/// W = 0. Throws std::invalid_argument for k < 2, n < 2, unequal lengths or a NaN.
FriedmanResult friedmanTest(const std::vector<std::vector<double>>& conditions);

}  // namespace acrl

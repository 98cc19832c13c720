#include "core/stats/wilcoxon.h"

#include <algorithm>
#include <cmath>

#include "core/stats/ranks.h"
#include "core/stats/sample_checks.h"

namespace acrl {
namespace {

constexpr const char* kWhat = "wilcoxonSignedRank";

// two-sided exact p for T with ranks 1..n untied: under the null each rank carries a plus
// sign with probability 1/2, so W+ is the sum of a uniformly random subset of {1..n};
// count[s] is the number of subsets summing to s (the 0/1 knapsack recurrence)
double exactTwoSidedP(int n, double t) {
  const int maxSum = n * (n + 1) / 2;
  std::vector<double> count(static_cast<std::size_t>(maxSum) + 1, 0.0);
  count[0] = 1.0;
  for (int rank = 1; rank <= n; ++rank)
    for (int s = maxSum; s >= rank; --s) count[s] += count[s - rank];
  const auto tail = static_cast<int>(std::floor(t + 1e-9));
  double lower = 0.0;
  for (int s = 0; s <= tail; ++s) lower += count[s];
  return std::min(1.0, 2.0 * lower / std::ldexp(1.0, n));
}

}  // namespace

WilcoxonResult wilcoxonSignedRank(const std::vector<double>& x, const std::vector<double>& y) {
  requireSameLength(x, y, kWhat);
  requireSample(x, 2, kWhat);
  requireNoNan(y, kWhat);
  WilcoxonResult r;
  r.n = static_cast<int>(x.size());

  std::vector<double> differences;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] != y[i]) differences.push_back(x[i] - y[i]);
  r.nNonZero = static_cast<int>(differences.size());
  if (differences.empty()) return r;

  std::vector<double> magnitudes(differences.size());
  std::transform(differences.begin(), differences.end(), magnitudes.begin(),
                 [](double d) { return std::fabs(d); });
  const Ranking ranking = averageRanks(magnitudes);
  for (std::size_t i = 0; i < differences.size(); ++i)
    (differences[i] > 0.0 ? r.wPlus : r.wMinus) += ranking.ranks[i];
  r.statistic = std::min(r.wPlus, r.wMinus);

  const double n = r.nNonZero;
  const double mean = n * (n + 1.0) / 4.0;
  const double sigma = std::sqrt(n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - ranking.tieSum / 48.0);
  const double offset = r.wPlus - mean;
  const double corrected = std::copysign(std::max(0.0, std::fabs(offset) - 0.5), offset);
  r.z = corrected / sigma;
  r.r = r.z / std::sqrt(n);
  r.rankBiserial = (r.wPlus - r.wMinus) / (r.wPlus + r.wMinus);

  if (r.nNonZero <= kWilcoxonExactMaxPairs && ranking.tieSum == 0.0) {
    r.method = PValueMethod::kExact;
    r.p = exactTwoSidedP(r.nNonZero, r.statistic);
  } else {
    r.method = PValueMethod::kNormalApproximation;
    r.p = std::min(1.0, std::erfc(std::fabs(r.z) / std::sqrt(2.0)));
  }
  return r;
}

}  // namespace acrl

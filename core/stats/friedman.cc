#include "core/stats/friedman.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "core/stats/chi_square.h"
#include "core/stats/ranks.h"
#include "core/stats/sample_checks.h"

namespace acrl {
namespace {

constexpr const char* kWhat = "friedmanTest";

// twice the ranks, so average ranks of ties (multiples of 1/2) become exact integers
std::vector<int> doubledRanks(const std::vector<double>& ranks) {
  std::vector<int> out;
  out.reserve(ranks.size());
  for (const double r : ranks) out.push_back(static_cast<int>(std::lround(2.0 * r)));
  return out;
}

long long sumOfSquares(const std::vector<int>& v) {
  long long s = 0;
  for (const int x : v) s += static_cast<long long>(x) * x;
  return s;
}

// P(Σ (2 R_j)² ≥ observed) when each block's doubled ranks fall in any order with equal
// probability, independently across blocks: a dynamic programme over the vector of (doubled)
// rank sums, which needs far fewer states than the (k!)^n orderings. The tie correction is the
// same for every ordering, so Q grows with Σ R_j² and this is P(Q ≥ Q_observed).
double exactP(const std::vector<std::vector<int>>& blocks, long long observed) {
  const std::size_t k = blocks.front().size();
  std::map<std::vector<int>, double> sums{{std::vector<int>(k, 0), 1.0}};
  for (std::vector<int> block : blocks) {
    // the block's distinct orderings; with ties each is still equally likely
    std::sort(block.begin(), block.end());
    std::vector<std::vector<int>> orderings;
    do orderings.push_back(block);
    while (std::next_permutation(block.begin(), block.end()));
    const double share = 1.0 / static_cast<double>(orderings.size());
    std::map<std::vector<int>, double> next;
    for (const auto& [sum, probability] : sums) {
      for (const auto& ordering : orderings) {
        std::vector<int> s = sum;
        for (std::size_t j = 0; j < k; ++j) s[j] += ordering[j];
        next[s] += probability * share;
      }
    }
    sums = std::move(next);
  }
  double p = 0.0;
  for (const auto& [sum, probability] : sums)
    if (sumOfSquares(sum) >= observed) p += probability;
  return std::min(p, 1.0);
}

}  // namespace

FriedmanResult friedmanTest(const std::vector<std::vector<double>>& conditions) {
  if (conditions.size() < 2)
    throw std::invalid_argument(std::string(kWhat) + ": needs at least 2 conditions, got " +
                                std::to_string(conditions.size()));
  for (const auto& c : conditions) {
    requireSameLength(conditions.front(), c, kWhat);
    requireSample(c, 2, kWhat);
  }
  FriedmanResult r;
  r.k = static_cast<int>(conditions.size());
  r.n = static_cast<int>(conditions.front().size());
  r.df = r.k - 1;
  const double n = r.n;
  const double k = r.k;

  // rank within each participant
  r.rankSums.assign(conditions.size(), 0.0);
  std::vector<std::vector<int>> blocks;
  double tieSum = 0.0;
  std::vector<double> block(conditions.size());
  for (int i = 0; i < r.n; ++i) {
    for (std::size_t j = 0; j < conditions.size(); ++j) block[j] = conditions[j][i];
    const Ranking ranking = averageRanks(block);
    for (std::size_t j = 0; j < conditions.size(); ++j) r.rankSums[j] += ranking.ranks[j];
    tieSum += ranking.tieSum;
    blocks.push_back(doubledRanks(ranking.ranks));
  }

  const double denominator = 1.0 - tieSum / (n * (k * k * k - k));
  if (denominator <= 0.0) return r;  // every participant tied every condition: no ranking
  double squares = 0.0;
  for (const double rj : r.rankSums) squares += rj * rj;
  const double numerator = 12.0 / (n * k * (k + 1.0)) * squares - 3.0 * n * (k + 1.0);
  r.statistic = std::max(0.0, numerator / denominator);  // clamp rounding just below zero
  r.p = chiSquareUpperTail(r.statistic, r.df);
  r.kendallW = r.statistic / (n * (k - 1.0));

  if (r.k <= kFriedmanExactMaxConditions && r.n <= kFriedmanExactMaxParticipants) {
    r.hasExactP = true;
    r.pExact = exactP(blocks, sumOfSquares(doubledRanks(r.rankSums)));
  }
  return r;
}

}  // namespace acrl

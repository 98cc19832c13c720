#include "core/stats/spearman.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/stats/ranks.h"
#include "core/stats/sample_checks.h"
#include "core/stats/student_t.h"

namespace acrl {
namespace {

constexpr const char* kWhat = "spearmanCorrelation";

// the ranks less their mean
std::vector<double> centred(const std::vector<double>& values) {
  std::vector<double> ranks = averageRanks(values).ranks;
  const double mean = 0.5 * (static_cast<double>(ranks.size()) + 1.0);
  for (double& r : ranks) r -= mean;
  return ranks;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  return std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
}

// P(|ρ| ≥ |observed|) over every pairing of the y ranks with the x ranks: ρ is proportional to
// Σ rx·ry, so the permutations are compared on that sum
double exactP(const std::vector<double>& rx, std::vector<double> ry, double observedSum) {
  std::sort(ry.begin(), ry.end());
  const double bound = std::fabs(observedSum) - 1e-9 * (1.0 + std::fabs(observedSum));
  long long reach = 0, all = 0;
  do {
    ++all;
    if (std::fabs(dot(rx, ry)) >= bound) ++reach;
  } while (std::next_permutation(ry.begin(), ry.end()));
  // next_permutation visits tied ranks' orders once: each distinct order stands for the
  // (t1! t2! ...) pairings that give it, the same number for every order
  return static_cast<double>(reach) / static_cast<double>(all);
}

}  // namespace

SpearmanResult spearmanCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
  requireSameLength(x, y, kWhat);
  requireSample(x, 3, kWhat);
  requireNoNan(y, kWhat);
  const std::vector<double> rx = centred(x), ry = centred(y);
  const double sxx = dot(rx, rx), syy = dot(ry, ry);
  if (sxx == 0.0 || syy == 0.0)
    throw std::invalid_argument(std::string(kWhat) + ": a sample has all its values equal");
  SpearmanResult r;
  r.n = static_cast<int>(x.size());
  const double sxy = dot(rx, ry);
  r.rho = std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
  r.df = r.n - 2;
  const double rest = 1.0 - r.rho * r.rho;
  r.t = rest <= 0.0 ? std::copysign(std::numeric_limits<double>::infinity(), r.rho)
                    : r.rho * std::sqrt(r.df / rest);
  if (r.n <= kSpearmanExactMaxN) {
    r.method = SpearmanPMethod::kExact;
    r.p = exactP(rx, ry, sxy);
  } else {
    r.method = SpearmanPMethod::kTApproximation;
    r.p = studentTTwoSidedP(r.t, r.df);
  }
  return r;
}

}  // namespace acrl

#include "core/stats/chi_square.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace acrl {
namespace {

constexpr double kEpsilon = 1e-15;
constexpr int kMaxIterations = 100000;
// stands in for zero in the continued fraction's denominators so no step divides by zero
constexpr double kTiny = 1e-300;

// log of x^a e^-x / Γ(a), the prefactor shared by both expansions
double logPrefactor(double a, double x) { return a * std::log(x) - x - std::lgamma(a); }

// lower regularised gamma P(a, x) from its power series
//   P = x^a e^-x / Γ(a + 1) · Σ_n x^n / ((a + 1)(a + 2)…(a + n)),
// which converges fast while x < a + 1
double lowerBySeries(double a, double x) {
  double term = 1.0 / a;  // the series of x^a e^-x / Γ(a), i.e. 1/a, x/(a(a+1)), ...
  double sum = term;
  for (int n = 1; n < kMaxIterations; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::fabs(term) < std::fabs(sum) * kEpsilon) return sum * std::exp(logPrefactor(a, x));
  }
  throw std::runtime_error("regularizedUpperGamma: series did not converge");
}

// upper regularised gamma Q(a, x) from Legendre's continued fraction
//   Q = x^a e^-x / Γ(a) · 1 / (x + 1 - a - 1(1 - a) / (x + 3 - a - 2(2 - a) / (x + 5 - a - …))),
// evaluated front to back with the modified Lentz recurrences; converges fast for x ≥ a + 1
double upperByContinuedFraction(double a, double x) {
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny;
  double d = 1.0 / b;
  double value = d;
  for (int i = 1; i < kMaxIterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double step = d * c;
    value *= step;
    if (std::fabs(step - 1.0) < kEpsilon) return value * std::exp(logPrefactor(a, x));
  }
  throw std::runtime_error("regularizedUpperGamma: continued fraction did not converge");
}

}  // namespace

double regularizedUpperGamma(double a, double x) {
  if (std::isnan(a) || std::isnan(x)) throw std::invalid_argument("regularizedUpperGamma: NaN");
  if (a <= 0.0) throw std::invalid_argument("regularizedUpperGamma: a must be positive");
  if (x < 0.0) throw std::invalid_argument("regularizedUpperGamma: x must be non-negative");
  if (x == 0.0) return 1.0;
  if (std::isinf(x)) return 0.0;
  if (x < a + 1.0) return 1.0 - lowerBySeries(a, x);
  return upperByContinuedFraction(a, x);
}

double chiSquareUpperTail(double x, double df) {
  if (std::isnan(x) || std::isnan(df)) throw std::invalid_argument("chiSquareUpperTail: NaN");
  if (df <= 0.0) throw std::invalid_argument("chiSquareUpperTail: df must be positive");
  if (x <= 0.0) return 1.0;
  return regularizedUpperGamma(0.5 * df, 0.5 * x);
}

}  // namespace acrl

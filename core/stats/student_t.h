#pragma once

namespace acrl {

/// The regularized incomplete beta function I_x(a, b), for a, b > 0 and x in [0, 1], by the
/// continued fraction of Numerical Recipes (betacf, modified Lentz), evaluated on the side of
/// the mean that converges. Throws std::invalid_argument outside that domain or for a NaN.
double regularizedIncompleteBeta(double a, double b, double x);

/// Two-sided tail of Student's t with `df` > 0 degrees of freedom at `t`: P(|T| ≥ |t|) =
/// I_{df / (df + t²)}(df / 2, 1 / 2). 0 for an infinite t. Throws std::invalid_argument for
/// df ≤ 0 or a NaN.
double studentTTwoSidedP(double t, double df);

}  // namespace acrl

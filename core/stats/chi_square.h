#pragma once

namespace acrl {

/// Regularised upper incomplete gamma function Q(a, x) = Γ(a, x) / Γ(a), for a > 0 and x ≥ 0;
/// relative error about 1e-14 (power series below x = a + 1, continued fraction above). Throws
/// std::invalid_argument for a ≤ 0, x < 0 or NaN; std::runtime_error if the expansion used does
/// not converge within its iteration cap.
double regularizedUpperGamma(double a, double x);

/// Upper tail P(X ≥ x) of the chi-square distribution with `df` > 0 degrees of freedom:
/// Q(df / 2, x / 2). 1 for x ≤ 0. Throws std::invalid_argument for df ≤ 0 or NaN.
double chiSquareUpperTail(double x, double df);

}  // namespace acrl

#pragma once

namespace acrl {

/// z of a two-sided 95 % interval: the normal 0.975 quantile.
constexpr double kWilsonZ95 = 1.959963984540054;

/// A proportion's confidence interval, [low, high] within [0, 1].
struct WilsonInterval {
  double low = 0.0;
  double high = 1.0;
};

/// Wilson's score interval for `successes` out of `trials` (Wilson 1927): with p = k / n,
///   (p + z² / 2n ± z √(p (1 − p) / n + z² / 4n²)) / (1 + z² / n).
/// Unlike p ± z √(p (1 − p) / n) it stays inside [0, 1] and keeps its coverage near 0 and 1,
/// where a power curve spends its ends. Throws std::invalid_argument for trials < 1, successes
/// outside [0, trials] or z <= 0.
WilsonInterval wilsonInterval(long long successes, long long trials, double z = kWilsonZ95);

}  // namespace acrl

#include "core/stats/wilson.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace acrl {

WilsonInterval wilsonInterval(long long successes, long long trials, double z) {
  if (trials < 1 || successes < 0 || successes > trials || !(z > 0.0))
    throw std::invalid_argument("wilsonInterval: " + std::to_string(successes) + " of " +
                                std::to_string(trials) + " at z = " + std::to_string(z));
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double scale = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / scale;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / scale;
  // exact at the ends: k = 0 has low 0 and k = n high 1, which rounding could miss
  WilsonInterval out;
  out.low = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  out.high = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return out;
}

}  // namespace acrl

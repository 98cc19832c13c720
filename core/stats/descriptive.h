#pragma once

#include <vector>

namespace acrl {

/// Five-number summary of a sample.
struct Summary {
  int n = 0;
  double min = 0.0;
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
  double max = 0.0;
  double mean = 0.0;
};

/// The p-quantile (p in [0, 1]) by linear interpolation between order statistics: the value at
/// rank h = (n - 1)·p. This is Hyndman & Fan's type 7, the default of R's quantile() and of
/// numpy.quantile, so figures agree with what users compute there. Throws
/// std::invalid_argument for an empty sample.
double quantile(std::vector<double> values, double p);

/// min, quartiles (type 7), median, max and mean; all zero for an empty sample.
Summary summarize(std::vector<double> values);

}  // namespace acrl

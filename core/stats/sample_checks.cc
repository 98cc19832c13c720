#include "core/stats/sample_checks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace acrl {

void requireNoNan(const std::vector<double>& values, const std::string& what) {
  if (std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); }))
    throw std::invalid_argument(what + ": a value is NaN");
}

void requireSample(const std::vector<double>& values, std::size_t minSize,
                   const std::string& what) {
  if (values.size() < minSize)
    throw std::invalid_argument(what + ": needs at least " + std::to_string(minSize) +
                                " values, got " + std::to_string(values.size()));
  requireNoNan(values, what);
}

void requireSameLength(const std::vector<double>& a, const std::vector<double>& b,
                       const std::string& what) {
  if (a.size() != b.size())
    throw std::invalid_argument(what + ": paired samples differ in length (" +
                                std::to_string(a.size()) + " vs " + std::to_string(b.size()) + ")");
}

}  // namespace acrl

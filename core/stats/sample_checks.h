#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace acrl {

/// Throws std::invalid_argument("<what>: ...") if `values` holds a NaN.
void requireNoNan(const std::vector<double>& values, const std::string& what);

/// Throws std::invalid_argument if `values` has fewer than `minSize` elements or holds a NaN.
void requireSample(const std::vector<double>& values, std::size_t minSize, const std::string& what);

/// Throws std::invalid_argument unless `a` and `b` have the same length (paired samples).
void requireSameLength(const std::vector<double>& a, const std::vector<double>& b,
                       const std::string& what);

}  // namespace acrl

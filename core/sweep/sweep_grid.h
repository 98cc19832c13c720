#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/study/parameters.h"

namespace acrl {

/// A sweep that cannot be planned, run or collected as asked: what() says why (a usage error).
class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One swept key and its values, as text that the key's setter reads (docs/design.md,
/// "Parameter sweeps").
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};

/// Reads one --grid option: "KEY=V1,V2,...", "KEY=lin:A:B:N" (N values from A to B, evenly
/// spaced, both ends included) or "KEY=log:A:B:N" (N values from A to B evenly spaced in
/// log10; A, B > 0). N >= 1 (N = 1: A alone). Values are checked with checkGridValue(). Throws
/// SweepError naming the option.
GridAxis parseGridAxis(const std::string& spec, const Parameters& base);

/// The grid key that is not a run parameter: the population (a built-in name or a population
/// file, core/human/population.h) the participants of C, C+F and F runs are drawn from.
inline constexpr const char* kPopulationKey = "population";

/// Applies `key` = `value` to `params`: a run parameter (Parameters::set). This is the one place
/// a grid key is interpreted; kPopulationKey leaves the parameters as they are (the runner
/// draws the participants). Throws SweepError for an unknown key or a value that does not
/// parse.
void applyGridValue(Parameters& params, const std::string& key, const std::string& value);

/// applyGridValue() on a copy of `base`, then Parameters::validate(): throws SweepError naming
/// the key, the value and the range it breaks. A population is loaded (human::loadPopulation)
/// and its refusal given.
void checkGridValue(const Parameters& base, const std::string& key, const std::string& value);

}  // namespace acrl

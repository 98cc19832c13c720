#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/human/human_params.h"

namespace acrl::human {

/// A population file that cannot be used: what() names the file, the line and the key.
class PopulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How one parameter varies over a population's participants (README.md, Piloting a study in
/// simulation). In a file: a number (fixed), {"mean", "sd", "min", "max"} (normal, clipped to
/// [min, max]) or {"from", "span", "offset"} (spread evenly over the participants in enrolment
/// order: participant i of n takes from + span · ((i + offset) mod n) / (n - 1), and
/// from + span / 2 for n = 1).
struct Distribution {
  enum class Kind { kFixed, kNormal, kSpread };
  Kind kind = Kind::kFixed;
  double value = 0.0;  ///< kFixed
  double mean = 0.0;   ///< kNormal
  double sd = 0.0;     ///< kNormal
  double min = 0.0;    ///< kNormal: draws are clipped to [min, max]
  double max = 0.0;    ///< kNormal
  double from = 0.0;   ///< kSpread
  double span = 0.0;   ///< kSpread: the last participant's value is from + span
  int offset = 0;      ///< kSpread: shift by this many participants

  static Distribution fixed(double value);
  static Distribution normal(double mean, double sd, double min, double max);
  static Distribution spread(double from, double span, int offset = 0);
  bool operator==(const Distribution& other) const;
  bool operator!=(const Distribution& other) const { return !(*this == other); }
};

/// Distributions by parameter key (the keys of humanParameters() of one group).
using Distributions = std::map<std::string, Distribution>;

/// One style of giving feedback and its share of the population (the paper's Fig. 6 shows two:
/// over and under 400 presses per run).
struct FeedbackStyleShare {
  std::string name;
  double weight = 1.0;     ///< relative share (> 0); a participant's style is drawn by weight
  Distributions feedback;  ///< every FeedbackStyle key
  bool operator==(const FeedbackStyleShare& other) const;
};

/// Where simulated participants come from: per parameter a distribution, and a mixture of
/// feedback styles (docs/design.md section 3.8, The human model).
struct Population {
  std::string name;
  std::string description;
  Distributions control;                           ///< every ControlStyle key
  Distributions dualTask;                          ///< every DualTaskCost key
  std::vector<FeedbackStyleShare> feedbackStyles;  ///< at least one
  bool operator==(const Population& other) const;
  bool operator!=(const Population& other) const { return !(*this == other); }
};

/// A population of one: every draw gives `participant`.
Population populationOf(const HumanParams& participant, const std::string& name);

/// The population file's text; parsePopulation(populationJson(p), ...) == p.
std::string populationJson(const Population& population);

/// Reads a population file. Unknown keys, values out of range, a missing name, no feedback
/// style and duplicate keys or style names are refused with a PopulationError naming
/// `sourceName`, the line and the key. Parameters a file leaves out keep HumanParams' value.
Population parsePopulation(std::string_view text, const std::string& sourceName);

/// A built-in population by name (builtinPopulationNames()), else the population file at that
/// path. Throws PopulationError when it is neither, or when the file is refused.
Population loadPopulation(const std::string& nameOrFile);

/// "even" (the demo study's first participants, spread evenly) and "paper2017" (tuned to
/// Mathewson & Pilarski 2017), in that order.
std::vector<std::string> builtinPopulationNames();

/// `count` participants of `population`, in enrolment order; the same for the same seed.
std::vector<HumanParams> drawParticipants(const Population& population, int count,
                                          std::uint64_t seed);

}  // namespace acrl::human

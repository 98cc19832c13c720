#pragma once

// What a power analysis writes, whether `acrl-cli power` ran it in one process or `acrl-cli
// sweep collect` gathers it from a sweep folder (docs/design.md section 4, Power analysis).

#include <cstdint>
#include <string>
#include <vector>

#include "core/io/output_folder.h"
#include "core/power/power_curve.h"
#include "core/power/power_design.h"

namespace acrl::cli {

/// The analysis a power run asked for, beside its design.
struct PowerRequest {
  power::PowerDesign design;
  std::vector<int> participants;  ///< the study sizes, ascending
  int replications = 200;
  std::uint64_t seed = 2017;
};

/// Writes power.csv, replications.csv, settings.txt (what ran, to read beside them) and the
/// power curve (power_curve.png, .pdf) into `out`, not committed. Needs a QApplication (the
/// figure, offscreen). Layout problems of the figure are reported on stderr as `command`'s.
void writePowerResults(const PowerRequest& request, const power::PowerAnalysis& analysis,
                       const OutputFolder& out, const std::string& command);

/// Prints each point's power and interval and the size at which power reaches 0.8, on stdout.
void printPowerSummary(const power::PowerAnalysis& analysis);

}  // namespace acrl::cli

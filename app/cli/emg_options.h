#pragma once

// The EMG pipeline's command-line options, shared by `acrl-cli emg` (no prefix) and
// `acrl-cli batch --emg` (prefix "emg-"). Defined in emg_command.cc.

#include <optional>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "core/emg/emg_pipeline.h"
#include "core/emg/emg_recording_reader.h"

namespace acrl::cli {

/// The lines (Subcommand::options) of --PREFIXwindow-ms, --PREFIXhigh-pass-hz, --PREFIXstatistic,
/// --PREFIXreduction,
/// --PREFIXdead-zone, --PREFIXonset-skip-s, --PREFIXrest-percentile and --PREFIXflex-percentile.
std::vector<std::string> emgPipelineOptions(const std::string& prefix);
/// The pipeline settings those options give (defaults where absent). Throws UsageError naming
/// the option.
EmgPipelineConfig emgPipelineConfig(const Arguments& args, const std::string& prefix);
/// The value of a --...format option: "auto" (nullopt: detected from the file), "raw" or
/// "myo-readings". Throws UsageError.
std::optional<EmgFileFormat> emgFormatOption(const Arguments& args, const std::string& name);
/// A number option within [lo, hi]; `fallback` if absent. Throws UsageError naming it.
double numberOption(const Arguments& args, const std::string& name, double fallback, double lo,
                    double hi);

}  // namespace acrl::cli

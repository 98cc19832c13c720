#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/emg_options.h"
#include "app/cli/subcommand.h"
#include "core/emg/emg_calibrator.h"
#include "core/emg/recorded_emg_control.h"
#include "core/io/csv.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"

namespace acrl::cli {

std::vector<std::string> emgPipelineOptions(const std::string& prefix) {
  const EmgPipelineConfig d;
  const auto dflt = [](double v) { return ", default " + formatDouble(v); };
  const std::string o = "--" + prefix;
  return {
      o + "window-ms MS: moving-window length" + dflt(d.windowMs) + " ms",
      o + "high-pass-hz HZ: high-pass cut-off (0 = off)" + dflt(d.highPassHz) + " Hz",
      o + "statistic mav|rms: window statistic, default mav",
      o + "reduction contrast|principal|mean: channel weights from calibration, default contrast",
      o + "dead-zone U: normalised values up to U read as 0" + dflt(d.deadZone),
      o + "onset-skip-s S: calibration drops S s after each cue change" + dflt(d.onsetSkipS),
      o + "rest-percentile P: without labels: rest level percentile" + dflt(d.restPercentile),
      o + "flex-percentile P: without labels: flexion level percentile" + dflt(d.flexPercentile),
  };
}

double numberOption(const Arguments& args, const std::string& name, double fallback, double lo,
                    double hi) {
  return args.number(name, fallback, lo, hi);
}

EmgPipelineConfig emgPipelineConfig(const Arguments& args, const std::string& prefix) {
  EmgPipelineConfig c;
  c.windowMs = numberOption(args, prefix + "window-ms", c.windowMs, 1.0, 10000.0);
  c.highPassHz = numberOption(args, prefix + "high-pass-hz", c.highPassHz, 0.0, 99.0);
  c.deadZone = numberOption(args, prefix + "dead-zone", c.deadZone, 0.0, 0.95);
  c.onsetSkipS = numberOption(args, prefix + "onset-skip-s", c.onsetSkipS, 0.0, 60.0);
  c.restPercentile = numberOption(args, prefix + "rest-percentile", c.restPercentile, 0.0, 100.0);
  c.flexPercentile = numberOption(args, prefix + "flex-percentile", c.flexPercentile, 0.0, 100.0);
  if (args.has(prefix + "statistic")) {
    const std::string s = args.value(prefix + "statistic");
    if (s != "mav" && s != "rms")
      throw UsageError("--" + prefix + "statistic must be mav or rms, not " + quotedForMessage(s));
    c.statistic = s == "mav" ? EmgWindowStatistic::kMav : EmgWindowStatistic::kRms;
  }
  if (args.has(prefix + "reduction")) {
    const auto r = parseEmgReduction(args.value(prefix + "reduction"));
    if (!r)
      throw UsageError("--" + prefix + "reduction must be contrast, principal or mean, not " +
                       quotedForMessage(args.value(prefix + "reduction")));
    c.reduction = *r;
  }
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return c;
}

std::optional<EmgFileFormat> emgFormatOption(const Arguments& args, const std::string& name) {
  const std::string value = args.value(name, "auto");
  if (value == "auto") return std::nullopt;
  const auto format = parseEmgFileFormat(value);
  if (!format)
    throw UsageError("--" + name + " must be myo-readings, raw or auto, not " +
                     quotedForMessage(value));
  return format;
}

namespace {

const Subcommand& emgSubcommand() {
  static const Subcommand command = [] {
    Subcommand c{
        "emg",
        "acrl-cli emg --input FILE [--format myo-readings|raw|auto] [--calibrate-seconds S]\n"
        "             [--out FILE [--force]] [pipeline options]",
        "Runs a recording through the EMG pipeline (high-pass, rectified moving window,\n"
        "calibrated channel weights, normalisation to [0, 1]) and writes one control value per\n"
        "30 ms step as CSV with columns time_s,signal (time_s: the end of the step). The first S\n"
        "seconds calibrate the pipeline: from the labels (0 rest, other flexion) of a "
        "myo-readings\n"
        "file, from the lower and upper percentiles of a raw-EMG log, which has none.",
        {
            "--input FILE: the recording",
            "--format FORMAT: myo-readings, raw, or auto (from the first line; default)",
            "--calibrate-seconds S: seconds at the start used to calibrate, default 10",
            "--out FILE: write the CSV here instead of stdout; must not exist unless --force",
            "--force: replace an existing --out file",
        },
        ""};
    for (std::string& o : emgPipelineOptions("")) c.options.push_back(std::move(o));
    return c;
  }();
  return command;
}

struct EmgOptions {
  std::string input;
  std::string out;
  bool toFile = false;  // --out given
  std::optional<EmgFileFormat> format;
  double calibrateS = 10.0;
  EmgPipelineConfig config;
};

EmgOptions parseEmgOptions(const Arguments& a) {
  EmgOptions o;
  o.input = a.value("input");
  o.out = a.value("out");
  o.toFile = a.has("out");
  if (o.input.empty()) throw UsageError("--input is required");
  o.format = emgFormatOption(a, "format");
  o.calibrateS = numberOption(a, "calibrate-seconds", 10.0, 0.1, 3600.0);
  o.config = emgPipelineConfig(a, "");
  std::error_code ec;
  if (o.toFile && std::filesystem::exists(o.out, ec) && !a.has("force"))
    throw UsageError(o.out + " already exists; choose another file or pass --force");
  return o;
}

// The recording's control signal, as CSV to --out or stdout.
int writeControlSignal(const EmgOptions& o, SubcommandRun&) {
  const EmgRecording rec = readEmgRecording(o.input, o.format);
  EmgPipelineConfig config = o.config;
  config.sampleRateHz = rec.sampleRateHz();
  const EmgCalibration cal = calibrateFromRecording(rec, config, o.calibrateS);
  const std::vector<double> signal = recordedControlSignal(rec, config, cal);
  const EmgStepClock clock(config.stepMs, rec.sampleRateHz());

  CsvWriter csv;
  csv.reserve(signal.size() * 24 + 16);
  csv.row({"time_s", "signal"});
  for (std::size_t s = 0; s < signal.size(); ++s)
    csv.field(clock.endTimeS(static_cast<std::int64_t>(s))).field(signal[s]).endRow();

  std::fprintf(stderr,
               "acrl-cli emg: %s: %zu samples (%s s, %lld lost); calibrated on the first %s s "
               "from %s: %s weights, rest %.4g, flex %.4g counts; %zu steps\n",
               rec.source.c_str(), rec.samples.size(),
               formatDouble(static_cast<double>(rec.spanSamples()) / rec.sampleRateHz()).c_str(),
               static_cast<long long>(rec.missingSamples()), formatDouble(o.calibrateS).c_str(),
               cal.derivedFrom.c_str(), cal.method.c_str(), cal.rest, cal.flex, signal.size());
  if (o.toFile) {
    writeTextFileAtomic(o.out, csv.text());
  } else if (std::fwrite(csv.text().data(), 1, csv.text().size(), stdout) != csv.text().size() ||
             std::fflush(stdout) != 0) {
    throw FileError("cannot write to standard output");
  }
  return kExitOk;
}

}  // namespace

std::vector<Subcommand> emgSubcommands() { return {emgSubcommand()}; }

int emgCommand(const std::vector<std::string>& args) {
  return runSubcommand(args, emgSubcommand(), parseEmgOptions, writeControlSignal);
}

}  // namespace acrl::cli

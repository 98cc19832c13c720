#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/emg_options.h"
#include "app/cli/parameter_options.h"
#include "app/cli/progress_bar.h"
#include "app/cli/subcommand.h"
#include "core/batch/batch_runner.h"
#include "core/emg/emg_calibrator.h"
#include "core/emg/recorded_emg_control.h"
#include "core/io/csv.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/signals/script_files.h"

namespace acrl::cli {
namespace {

namespace fs = std::filesystem;

// After 3-6 (myo): a batch whose results are written, with a run that diverged among them.
constexpr int kExitDiverged = 7;

const char* const kExitCodesHelp =
    "Exit codes:\n"
    "  0  done, every run complete\n"
    "  1  a file could not be written (DIR is then as it was)\n"
    "  2  usage error (also: DIR exists and --force was not given)\n"
    "  7  done, but a run diverged: its agent produced a non-finite value, and the run\n"
    "     stopped at that step (runs.csv: status diverged, diverged_step, diverged_value)\n";

const char* const kOutputHelp =
    "DIR is replaced whole or not at all: the results are written into\n"
    ".DIR.partial-PID beside it and swapped in once complete, with a manifest\n"
    "(.acrl-manifest) of the files written. With --force, the files of an\n"
    "existing DIR that acrl-cli did not write are kept.";

const Subcommand& batchSubcommand() {
  static const Subcommand command = [] {
    Subcommand c{
        "batch",
        "acrl-cli batch --conditions LIST --out DIR [options]",
        "Runs the listed conditions headless, --runs seeds each, and writes per-run\n"
        "CSVs, runs.csv, summary.csv, summary.json and parameters.txt into DIR.\n"
        "Run r of every condition uses seed (--seed + r).\n"
        "Batch runs and sweeps use the kinematic arm (an ideal servo) unless told\n"
        "otherwise; acrl-studio's live sessions and studies run the simbody arm\n"
        "(the simulated Nao): pass --arm simbody to match them.\n" +
            std::string(kOutputHelp),
        {
            "--conditions LIST: comma-separated: C, CF, F, simCF, simC",
            "--runs N: runs (seeds) per condition, default 30",
            "--seed N: first seed, default 1",
            "--jobs N: worker threads, default 1",
            "--out DIR: output folder; must not exist unless --force",
            "--force: replace an existing output folder (keeping files a batch did not write)",
            "--shard I/N: run only shard I of N (1-based) of the seeds",
            "--steps N: steps per run (same as --set steps=N), default 10400",
            "--arm KIND: kinematic (ideal servo, the batch default) or simbody (physics, the\n"
            "studio's default)",
            "--model FILE: robot model file for the simbody arm (default: built-in Nao)",
            "--set KEY=VALUE: override a parameter, e.g. smear=0.99 (repeatable)",
            "--params FILE: read parameters from a file: key=value lines or JSON, as acrl-studio "
            "--params",
            "--control-script FILE: CSV with a 'signal' column, one row per step: the "
            "participant's control\n"
            "signal for C and CF",
            "--presses FILE: CSV with columns step,button (reward|punish): the participant's "
            "presses\n"
            "for CF and F",
            "--emg file:PATH: a recorded participant (myo-readings or raw-EMG log) through the "
            "EMG\n"
            "pipeline: the control signal for C and CF",
            "--emg-format FORMAT: myo-readings, raw, or auto (default)",
            "--emg-calibrate-seconds S: the recording's first S s calibrate the pipeline; the run "
            "replays\n"
            "what follows. Default 10",
            "--emg-loop: repeat the recording when it is shorter than the run",
            "--no-steps: skip the per-step CSVs (metrics and summaries only)",
        },
        kExitCodesHelp};
    for (std::string& o : emgPipelineOptions("emg-")) c.options.push_back(std::move(o));
    return c;
  }();
  return command;
}

std::vector<const Condition*> parseConditions(const std::string& list) {
  std::vector<const Condition*> out;
  std::stringstream in(list);
  std::string code;
  while (std::getline(in, code, ',')) {
    if (code.empty()) throw UsageError("--conditions has an empty entry in \"" + list + "\"");
    const Condition* c = findCondition(code);
    if (!c) throw UsageError("unknown condition \"" + code + "\"; use " + conditionCodeList());
    for (const Condition* seen : out)
      if (seen == c) throw UsageError("condition " + code + " listed twice");
    out.push_back(c);
  }
  if (!list.empty() && list.back() == ',')
    throw UsageError("--conditions has an empty entry in \"" + list + "\"");
  if (out.empty()) throw UsageError("--conditions is empty; use " + conditionCodeList());
  return out;
}

// the run's scripted inputs: core/signals/script_files.h reads both (file, line, column)
std::vector<double> readControlScript(const std::string& path) {
  return readControlScriptCsv(path);
}

std::vector<ScriptedPress> readPresses(const std::string& path) { return readPressCsv(path); }

// --emg file:PATH: the recording, calibrated on its first seconds, replayed from there through
// the pipeline for params.steps steps; the calibration goes into summary.json
void readEmgControl(const Arguments& a, BatchOptions& o) {
  const std::string spec = a.value("emg");
  if (spec.rfind("file:", 0) != 0 || spec.size() == 5)
    throw UsageError("--emg expects file:PATH, not \"" + spec + "\"");
  if (a.has("control-script"))
    throw UsageError("--emg and --control-script both give the control signal");
  const std::string path = spec.substr(5);
  const std::optional<EmgFileFormat> format = emgFormatOption(a, "emg-format");
  const double calibrateS = numberOption(a, "emg-calibrate-seconds", 10.0, 0.1, 3600.0);
  const bool loop = a.has("emg-loop");
  EmgPipelineConfig config = emgPipelineConfig(a, "emg-");
  config.stepMs = o.params.stepMs;

  const EmgRecording rec = readEmgRecording(path, format);
  config.sampleRateHz = rec.sampleRateHz();
  const EmgCalibration cal = calibrateFromRecording(rec, config, calibrateS);
  const auto start = static_cast<std::int64_t>(std::llround(calibrateS * rec.sampleRateHz()));
  const double availableS = static_cast<double>(rec.spanSamples() - start) / rec.sampleRateHz();
  const double neededS = static_cast<double>(o.params.steps) * o.params.stepMs / 1000.0;
  if (start >= rec.spanSamples())
    throw UsageError(path + " holds nothing after the " + formatDouble(calibrateS) +
                     " s of calibration");
  const EmgStepClock clock(config.stepMs, rec.sampleRateHz());
  if (!loop && clock.stepsIn(rec.spanSamples() - start) < o.params.steps)
    throw UsageError(path + " holds " + formatDouble(availableS) + " s after the " +
                     formatDouble(calibrateS) + " s of calibration; a run of " +
                     std::to_string(o.params.steps) + " steps needs " + formatDouble(neededS) +
                     " s. Pass --emg-loop to repeat the recording, or fewer --steps");
  o.inputs.control = recordedControlSignal(rec, config, cal, start, o.params.steps, loop);
  o.inputs.controlName = recordedControlName(rec);

  JsonValue emg = JsonValue::object();
  emg["file"] = path;
  emg["format"] = rec.format;
  emg["calibrate_seconds"] = calibrateS;
  emg["loop"] = loop;
  emg["recording_seconds"] = static_cast<double>(rec.spanSamples()) / rec.sampleRateHz();
  emg["missing_samples"] = static_cast<double>(rec.missingSamples());
  emg["pipeline"] = config.toJson();
  emg["calibration"] = cal.toJson();
  o.summaryExtra = JsonValue::object();
  o.summaryExtra["emg"] = emg;
}

BatchOptions parseBatchOptions(const Arguments& a) {
  BatchOptions o;
  if (!a.has("conditions")) throw UsageError("--conditions is required");
  if (a.value("out").empty()) throw UsageError("--out is required and must name a folder");
  o.conditions = parseConditions(a.value("conditions"));
  o.runs = static_cast<int>(a.integer("runs", 30, 1, 100000));
  o.seed = static_cast<std::uint64_t>(a.integer("seed", 1, 0, (1LL << 53)));
  o.jobs = static_cast<int>(a.integer("jobs", 1, 1, 256));
  o.outDir = a.value("out");
  o.force = a.has("force");
  o.writeSteps = !a.has("no-steps");
  if (a.has("shard")) {
    const auto shard = Shard::parse(a.value("shard"));
    if (!shard)
      throw UsageError("--shard must be I/N with 1 <= I <= N, not \"" + a.value("shard") + "\"");
    o.shard = *shard;
  }
  o.params = parametersFromOptions(a);
  if (a.has("emg")) {
    readEmgControl(a, o);
  } else {
    for (const char* name : {"emg-format", "emg-calibrate-seconds", "emg-loop"})
      if (a.has(name)) throw UsageError(std::string("--") + name + " needs --emg");
  }
  if (a.has("control-script")) o.inputs.control = readControlScript(a.value("control-script"));
  if (a.has("presses")) o.inputs.presses = readPresses(a.value("presses"));
  return o;
}

// The summary table on stdout; the diverged runs and the output folder's notes on stderr.
// With a feedback budget that refused presses, a column of the median refused per run.
// Returns the exit status: kExitDiverged when a run diverged.
int printSummary(const char* command, const BatchResult& result) {
  const std::vector<ConditionSummary> summaries = summarizeRuns(result.rows);
  const bool anyDiverged = std::any_of(summaries.begin(), summaries.end(),
                                       [](const ConditionSummary& s) { return s.diverged > 0; });
  const bool anyRefused = std::any_of(result.rows.begin(), result.rows.end(),
                                      [](const RunRow& r) { return r.refusedCount > 0; });
  std::printf("%-10s %5s %12s %12s %12s %10s%s%s\n", "condition", "runs", "MAE median", "MAE q1",
              "MAE q3", "feedback", anyRefused ? "    refused" : "",
              anyDiverged ? "   diverged" : "");
  for (const ConditionSummary& s : summaries) {
    const Condition* c = findCondition(s.condition);
    const std::string label = c ? std::string(c->label) : s.condition;
    const std::string diverged = anyDiverged ? "   " + std::to_string(s.diverged) : "";
    char refused[32] = "";
    if (anyRefused)
      std::snprintf(refused, sizeof refused, " %10.0f", s.runs ? s.refusedCount.median : 0.0);
    if (s.runs == 0)
      std::printf("%-10s %5d %12s %12s %12s %10s%s%s\n", label.c_str(), 0, "-", "-", "-", "-",
                  anyRefused ? "          -" : "", diverged.c_str());
    else
      std::printf("%-10s %5d %12.4f %12.4f %12.4f %10.0f%s%s\n", label.c_str(), s.runs,
                  s.mae.median, s.mae.q1, s.mae.q3, s.feedbackCount.median, refused,
                  diverged.c_str());
  }
  std::printf("%.2f s\n", result.seconds);
  for (const std::string& note : result.notes)
    std::fprintf(stderr, "acrl-cli %s: %s\n", command, note.c_str());
  if (!anyDiverged) return kExitOk;
  const std::vector<std::string> lines = divergedRunLines(result.rows);
  std::fprintf(stderr,
               "acrl-cli %s: %zu run%s diverged and stopped early; the summary leaves them out "
               "(runs.csv: status diverged):\n",
               command, lines.size(), lines.size() == 1 ? "" : "s");
  for (const std::string& line : lines) std::fprintf(stderr, "  %s\n", line.c_str());
  return kExitDiverged;
}

// Runs the sweep with a progress bar; the summary's exit status.
int sweep(const BatchOptions& options, SubcommandRun& run) {
  const int total = static_cast<int>(
      planBatch(options.conditions, options.runs, options.seed, options.shard).size());
  std::string codes;
  for (const Condition* c : options.conditions)
    codes += (codes.empty() ? "" : ",") + std::string(c->code);
  std::fprintf(stderr,
               "acrl-cli batch: %d runs of %s (%lld steps each, %s arm), seeds %llu..%llu%s, %d "
               "thread%s -> %s\n",
               total, codes.c_str(), static_cast<long long>(options.params.steps),
               options.params.arm.c_str(), static_cast<unsigned long long>(options.seed),
               static_cast<unsigned long long>(options.seed + options.runs - 1),
               options.shard.whole() ? "" : (", shard " + options.shard.toString()).c_str(),
               options.jobs, options.jobs == 1 ? "" : "s", options.outDir.string().c_str());
  if (options.params.arm == "kinematic")
    std::fprintf(stderr,
                 "acrl-cli batch: the kinematic arm is the batch default; acrl-studio's sessions "
                 "run the simbody arm (--arm simbody to match them)\n");

  run.keepsOutput(options.outDir);
  ProgressBar& bar = run.startProgress("runs");
  const BatchResult result =
      runBatch(options, [&bar](int done, int all) { bar.update(done, all); });
  bar.finish();
  return printSummary("batch", result);
}

const Subcommand& mergeSubcommand() {
  static const Subcommand command{
      "merge",
      "acrl-cli merge --out DIR SHARD_DIR...",
      "Combines the output folders of the shards of one sweep (acrl-cli batch\n"
      "--shard I/N) into DIR, and recomputes its summary.",
      {
          "--out DIR: merged output folder; must not exist unless --force",
          "--force: replace an existing output folder (keeping files merge did not write)",
      },
      kExitCodesHelp,
      true};
  return command;
}

struct MergeOptions {
  std::vector<fs::path> shards;
  fs::path out;
  bool force = false;
};

MergeOptions parseMergeOptions(const Arguments& a) {
  MergeOptions o;
  if (a.value("out").empty()) throw UsageError("--out is required and must name a folder");
  if (a.positional().empty()) throw UsageError("name at least one shard folder");
  for (const std::string& s : a.positional()) o.shards.emplace_back(s);
  o.out = a.value("out");
  o.force = a.has("force");
  return o;
}

int merge(const MergeOptions& o, SubcommandRun& run) {
  run.keepsOutput(o.out);
  const BatchResult merged = mergeBatches(o.shards, o.out, o.force);
  std::fprintf(stderr, "acrl-cli merge: %zu runs from %zu shards -> %s\n", merged.rows.size(),
               o.shards.size(), o.out.string().c_str());
  return printSummary("merge", merged);
}

}  // namespace

std::vector<Subcommand> batchSubcommands() { return {batchSubcommand()}; }

int batchCommand(const std::vector<std::string>& args) {
  return runSubcommand(args, batchSubcommand(), parseBatchOptions, sweep);
}

std::vector<Subcommand> mergeSubcommands() { return {mergeSubcommand()}; }

int mergeCommand(const std::vector<std::string>& args) {
  return runSubcommand(args, mergeSubcommand(), parseMergeOptions, merge);
}

}  // namespace acrl::cli

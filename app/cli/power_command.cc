// acrl-cli power: how many participants a study needs to detect an effect, by simulating whole
// studies and running the report's own test on each (docs/design.md section 4, Power analysis).
#include <QApplication>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/parameter_options.h"
#include "app/cli/power_output.h"
#include "app/cli/progress_bar.h"
#include "app/cli/qt_application.h"
#include "app/cli/slurm_job.h"
#include "app/cli/subcommand.h"
#include "core/batch/batch_summary.h"
#include "core/human/population.h"
#include "core/io/output_folder.h"
#include "core/power/power_curve.h"
#include "core/power/power_design.h"
#include "core/sweep/power_sweep.h"

namespace acrl::cli {
namespace {

namespace fs = std::filesystem;

const Subcommand& powerSubcommand() {
  static const Subcommand command = [] {
    Subcommand c{
        "power",
        "acrl-cli power --out DIR [--population NAME|FILE] [--participants LIST] "
        "[--replications R] [--measure M] [--test T] [--pair A,B] [--alpha A] [--null] "
        "[--seed S] [--jobs N] [--steps N] [--set KEY=VALUE ...] [--force] "
        "[--sweep | --slurm --chunk K [--partition P] [--time T] [--mem M] [--cpus C] [--submit]]",
        "Estimates a study's power by simulation. Each replication is a whole study: that many\n"
        "participants drawn from the population, each through C, C+F and F in the\n"
        "counterbalanced orders (the study acrl-cli demo-study writes with the replication's\n"
        "seed), tested with the report's own test of the measure. The power at each number\n"
        "of participants is the fraction of replications that reject at alpha.\n"
        "Writes into DIR: power.csv (participants, replications, rejections, power and its\n"
        "95 % Wilson interval), replications.csv (each replication's seed, n, statistic, p),\n"
        "settings.txt and the power curve as power_curve.png and power_curve.pdf.\n"
        "With --sweep, DIR becomes a sweep folder instead, a task per replication: run it with\n"
        "acrl-cli sweep run DIR (resumable, shareable between processes and machines) and\n"
        "acrl-cli sweep collect DIR writes the same files into DIR/results. --slurm does that\n"
        "and writes DIR/sweep.sbatch, the job array of acrl-cli sweep slurm, submitted with\n"
        "--submit. Both ways give the same replications as a run here with the same seed.",
        {
            "--out DIR: output folder; must not exist unless --force",
            "--force: replace an existing output folder (keeping files power did not write), or\n"
            "with --sweep an existing plan and its results",
            "--population NAME|FILE: paper2017, even or a population file, default paper2017",
            "--participants LIST: comma-separated study sizes, default 6,9,13,20,30",
            "--replications R: studies simulated per size, default 200",
            "--measure M: mae, emg_error, feedback_count or rewards, default feedback_count",
            "--test T: friedman (C, C+F, F) or wilcoxon (one pair), default wilcoxon",
            "--pair A,B: the pair of C, CF, F that wilcoxon compares, default CF,F",
            "--alpha A: the test's level, default 0.05",
            "--null: the null check: every tested condition's run is a run of the reference\n"
            "condition (the pair's second, F for friedman) with its own seed",
            "--seed S: analysis seed, default 2017; replication seeds follow from it",
            "--jobs N: worker threads, default 1",
            "--steps N: steps per run (same as --set steps=N), default 10400",
            "--arm KIND: kinematic (ideal servo, the default) or simbody (physics)",
            "--model FILE: robot model file for the simbody arm (default: built-in Nao)",
            "--set KEY=VALUE: override a parameter of every run (repeatable)",
            "--params FILE: read parameters from a file: key=value lines or JSON",
            "--sweep: write DIR as a sweep folder (DIR/plan.json), a task per replication, and "
            "run\n"
            "nothing",
            "--slurm: --sweep, and DIR/sweep.sbatch as acrl-cli sweep slurm writes it, with:",
        },
        "Exit codes: 0 done, 1 a file that cannot be written, 2 usage error; with --slurm\n"
        "--submit also:\n" +
            slurmExitCodeHelp(),
    };
    // the job array's own options, as acrl-cli sweep slurm lists them
    for (const std::string& line : slurmOptionHelp()) c.options.push_back(line);
    return c;
  }();
  return command;
}

struct PowerOptions {
  PowerRequest request;
  int jobs = 1;
  fs::path out;
  bool force = false;
  bool sweep = false;                ///< --sweep or --slurm: a sweep folder, nothing run here
  std::optional<SlurmJob> slurmJob;  ///< --slurm
};

// "6,9,13": each a whole number in [2, 600]; sorted, each once
std::vector<int> participantList(const std::string& text) {
  std::vector<int> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    int n = 0;
    try {
      n = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || n < 2 || n > 600)
      throw UsageError("--participants: \"" + item + "\" is not a study size in [2, 600]");
    out.push_back(n);
  }
  if (out.empty()) throw UsageError("--participants: no study size given");
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

power::PowerDesign parseDesign(const Arguments& a) {
  power::PowerDesign d;
  try {
    d.measure = power::powerMeasureFromKey(a.value("measure", "feedback_count"));
    d.test = power::powerTestFromKey(a.value("test", "wilcoxon"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (a.has("pair") && d.test != power::PowerTest::kWilcoxon)
    throw UsageError("--pair is for --test wilcoxon");
  const std::string pair = a.value("pair", "CF,F");
  const auto comma = pair.find(',');
  if (comma == std::string::npos) throw UsageError("--pair expects A,B, not \"" + pair + "\"");
  d.pair = {{pair.substr(0, comma), pair.substr(comma + 1)}};
  d.alpha = a.number("alpha", 0.05, 1e-6, 0.5);
  d.null = a.has("null");
  d.params = parametersFromOptions(a);
  try {
    power::checkDesign(d);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  d.population = human::loadPopulation(a.value("population", "paper2017"));
  return d;
}

PowerOptions parsePowerOptions(const Arguments& a) {
  PowerOptions o;
  o.out = a.value("out");
  if (o.out.empty()) throw UsageError("--out is required and must name a folder");
  o.force = a.has("force");
  o.sweep = a.has("sweep") || a.has("slurm");
  for (const char* option : {"chunk", "partition", "time", "mem", "cpus", "submit"})
    if (a.has(option) && !a.has("slurm"))
      throw UsageError(std::string("--") + option + " is for --slurm");
  if (!o.sweep) OutputFolder::check(o.out, o.force);
  if (a.has("slurm")) o.slurmJob = slurmJobFromOptions(a, o.out);
  PowerRequest& r = o.request;
  r.participants = participantList(a.value("participants", "6,9,13,20,30"));
  r.replications = static_cast<int>(a.integer("replications", 200, 1, 1000000));
  r.seed = static_cast<std::uint64_t>(a.integer("seed", 2017, 0, 1LL << 52));
  o.jobs = static_cast<int>(a.integer("jobs", 1, 1, 256));
  r.design = parseDesign(a);
  return o;
}

// --sweep, --slurm: the replications as a sweep folder's tasks, run elsewhere
int writePowerSweep(const PowerOptions& o) {
  const PowerRequest& r = o.request;
  try {
    const SweepPlan plan = makePowerSweepPlan(r.design, r.participants, r.replications, r.seed);
    writeSweepPlan(plan, o.out, o.force);
    std::fprintf(stderr,
                 "acrl-cli power: %zu replications (%zu study sizes x %d) as sweep tasks -> %s\n",
                 plan.tasks.size(), r.participants.size(), r.replications,
                 (o.out / "plan.json").string().c_str());
  } catch (const SweepError& e) {
    throw BatchError(e.what());  // the user's to fix: exit 2
  }
  if (o.slurmJob) {
    const int code = writeSlurmJob(*o.slurmJob, "power");
    if (code != kExitOk) return code;
  } else {
    std::printf("%s\n", (o.out / "plan.json").string().c_str());
  }
  std::fprintf(stderr,
               "acrl-cli power: then acrl-cli sweep status %s counts what is done, and acrl-cli "
               "sweep collect %s writes the power curve into %s\n",
               o.out.string().c_str(), o.out.string().c_str(),
               (o.out / "results").string().c_str());
  return kExitOk;
}

int writePower(const PowerOptions& o, SubcommandRun& run) {
  if (o.sweep) return writePowerSweep(o);
  const auto app = makeQtApplication<QApplication>(true);  // the figure; no display needed
  run.keepsOutput(o.out);
  OutputFolder out(o.out, o.force, "acrl-cli power");
  ProgressBar& bar = run.startProgress("power");
  const auto start = std::chrono::steady_clock::now();
  const PowerRequest& r = o.request;
  const power::PowerAnalysis analysis =
      power::analysePower(r.design, r.participants, r.replications, r.seed, o.jobs,
                          [&](int done, int total) { bar.update(done, total); });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writePowerResults(r, analysis, out, "power");
  out.commit();
  bar.finish();
  printPowerSummary(analysis);
  std::printf("%zu replications in %.1f s on %d threads -> %s\n", analysis.replications.size(),
              seconds, o.jobs, o.out.string().c_str());
  return kExitOk;
}

}  // namespace

std::vector<Subcommand> powerSubcommands() { return {powerSubcommand()}; }

int powerCommand(const std::vector<std::string>& args) {
  return runSubcommand(args, powerSubcommand(), parsePowerOptions, writePower);
}

}  // namespace acrl::cli

// acrl-cli sweep plan|run|status|collect: parameter sweeps over a grid, resumable, one small
// result file per task (docs/design.md, "Parameter sweeps"; README, "Parameter sweeps").
#include <qcustomplot.h>
#include <QApplication>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/parameter_options.h"
#include "app/cli/power_output.h"
#include "app/cli/progress_bar.h"
#include "app/cli/qt_application.h"
#include "app/cli/subcommand.h"
#include "core/batch/batch_summary.h"
#include "core/io/output_folder.h"
#include "core/io/text_file.h"
#include "core/sweep/power_sweep.h"
#include "core/sweep/sweep_collect.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_status.h"
#include "ui/figures/figure_export.h"
#include "ui/figures/sweep_figures.h"

namespace acrl::cli {
namespace {

namespace fs = std::filesystem;

// After 7 (batch: a run diverged): tasks of the sweep are not done.
constexpr int kExitNotDone = 8;

// a sweep's refusals are the user's to fix: exit 2, as batch's
template <class F>
auto refusedAsUsage(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const SweepError& e) {
    throw BatchError(e.what());
  }
}

// ---- plan -------------------------------------------------------------------------------

const Subcommand& planSubcommand() {
  static const Subcommand command{
      "sweep plan",
      "acrl-cli sweep plan --grid KEY=VALUES [--grid ...] --conditions LIST --out DIR [options]",
      "Plans a parameter sweep: every grid point x condition x seed as a numbered task,\n"
      "written to DIR/plan.json (README, \"Parameter sweeps\"). Each grid value goes through\n"
      "the parameter's own reader, and each point's parameters are checked. Run the tasks\n"
      "with acrl-cli sweep run DIR. Sweeps use the kinematic arm unless --arm says otherwise.",
      {
          "--grid KEY=VALUES: a swept key and its values: V1,V2,..., lin:A:B:N (N values from "
          "A to B)\n"
          "or log:A:B:N (N values from A to B, evenly spaced in log10) (repeatable)",
          "--conditions LIST: comma-separated conditions: simC, simCF; with a population also\n"
          "C, CF and F, run by simulated participants drawn from it",
          "--population NAME|FILE: the simulated participants' population (paper2017, even or a\n"
          "population file), the same as --grid population=NAME|FILE; --grid population=A,B\n"
          "sweeps it. Run r of every point is the r-th participant drawn with --seed",
          "--runs N: runs (seeds) per grid point and condition, default 30",
          "--seed N: first seed, default 1; run r uses seed + r at every point",
          "--out DIR: the sweep's folder (created if needed)",
          "--force: replace an existing DIR/plan.json, and remove the old plan's results",
          "--keep-steps: write each task's per-step CSV too (DIR/steps); default: summaries "
          "only",
          "--steps N: steps per run (same as --set steps=N), default 10400",
          "--arm KIND: kinematic (ideal servo, the default) or simbody (physics)",
          "--model FILE: robot model file for the simbody arm (default: built-in Nao)",
          "--set KEY=VALUE: a parameter of every task, e.g. smear=0.99 (repeatable)",
          "--params FILE: read parameters from a file: key=value lines or JSON",
      },
      "Exit codes:\n"
      "  0  DIR/plan.json written\n"
      "  1  it could not be written\n"
      "  2  usage error (also: DIR/plan.json exists and --force was not given)\n"};
  return command;
}

struct PlanOptions {
  SweepPlan plan;
  fs::path out;
  bool force = false;
};

PlanOptions parsePlanOptions(const Arguments& a) {
  PlanOptions o;
  if (a.value("out").empty()) throw UsageError("--out is required and must name a folder");
  if (!a.has("conditions")) throw UsageError("--conditions is required");
  if (!a.has("grid") && !a.has("population"))
    throw UsageError("--grid is required (at least one swept key)");
  const Parameters base = parametersFromOptions(a);
  try {
    std::vector<GridAxis> grid;
    for (const std::string& spec : a.values("grid")) grid.push_back(parseGridAxis(spec, base));
    if (a.has("population"))
      grid.push_back(
          parseGridAxis(std::string(kPopulationKey) + "=" + a.value("population"), base));
    o.plan = makeSweepPlan(base, std::move(grid), parseSweepConditions(a.value("conditions")),
                           static_cast<int>(a.integer("runs", 30, 1, 1000000)),
                           static_cast<std::uint64_t>(a.integer("seed", 1, 0, (1LL << 52))),
                           a.has("keep-steps"));
  } catch (const SweepError& e) {
    throw UsageError(e.what());
  }
  o.out = a.value("out");
  o.force = a.has("force");
  return o;
}

int plan(const PlanOptions& o, SubcommandRun&) {
  refusedAsUsage([&] { writeSweepPlan(o.plan, o.out, o.force); });
  std::fprintf(stderr,
               "acrl-cli sweep plan: %zu tasks (%d points x %zu conditions x %d runs, %s arm) -> "
               "%s\n",
               o.plan.tasks.size(), o.plan.pointCount(), o.plan.conditions.size(), o.plan.runs,
               o.plan.base.arm.c_str(), (o.out / "plan.json").string().c_str());
  return kExitOk;
}

// ---- run --------------------------------------------------------------------------------

const Subcommand& runSubcommandSpec() {
  static const Subcommand command{
      "sweep run",
      "acrl-cli sweep run DIR [--jobs N] [--tasks I-J]",
      "Runs the unfinished tasks of DIR/plan.json (all, or tasks I to J), each result\n"
      "written to DIR/tasks/NNNNNN.json under a temporary name and renamed into place.\n"
      "Run again, it skips finished tasks: a killed sweep resumes where it stopped. Processes\n"
      "given the same tasks share them (each task is claimed by DIR/tasks/NNNNNN.claim), and a\n"
      "task that failed (NNNNNN.failed.json) is tried again.",
      {
          "--jobs N: worker threads, default 1",
          "--tasks I-J: run only tasks I to J (1-based, both included), or one task I",
      },
      "Exit codes:\n"
      "  0  every task of the range is done (or being run by another process)\n"
      "  1  a file could not be written\n"
      "  2  usage error (no plan in DIR, a range outside it)\n"
      "  8  done, but tasks failed: acrl-cli sweep status DIR lists them\n",
      true};
  return command;
}

SweepRunOptions parseRunOptions(const Arguments& a) {
  SweepRunOptions o;
  if (a.positional().size() != 1) throw UsageError("name one sweep folder (DIR)");
  o.dir = a.positional().front();
  o.jobs = static_cast<int>(a.integer("jobs", 1, 1, 256));
  if (a.has("tasks")) {
    o.range = TaskRange::parse(a.value("tasks"));
    if (!o.range)
      throw UsageError("--tasks must be I-J with 1 <= I <= J, or I, not " +
                       quotedForMessage(a.value("tasks")));
  }
  return o;
}

int run(const SweepRunOptions& o, SubcommandRun& runState) {
  ProgressBar& bar = runState.startProgress("tasks");
  const SweepRunSummary s = refusedAsUsage(
      [&] { return runSweep(o, [&bar](int done, int total) { bar.update(done, total); }); });
  bar.finish();
  std::printf("%d tasks: %d run, %d failed, %d done before, %d run by another process\n", s.tasks,
              s.ran, s.failed, s.alreadyDone, s.busy);
  std::printf("%.2f s, %d job%s\n", s.seconds, o.jobs, o.jobs == 1 ? "" : "s");
  if (s.failed == 0) return kExitOk;
  std::fprintf(stderr,
               "acrl-cli sweep run: %d task%s failed; acrl-cli sweep status %s lists them, and "
               "the next sweep run tries them again\n",
               s.failed, s.failed == 1 ? "" : "s", o.dir.string().c_str());
  return kExitNotDone;
}

// ---- status -----------------------------------------------------------------------------

const Subcommand& statusSubcommand() {
  static const Subcommand command{
      "sweep status",
      "acrl-cli sweep status DIR",
      "Counts the tasks of DIR/plan.json that are done, failed, running (claimed by a live\n"
      "process) and missing, and shows why the first failed ones failed.",
      {},
      "Exit codes:\n"
      "  0  every task is done\n"
      "  2  usage error (no plan in DIR)\n"
      "  8  tasks are failed, running or missing\n",
      true};
  return command;
}

fs::path parseDirOnly(const Arguments& a) {
  if (a.positional().size() != 1) throw UsageError("name one sweep folder (DIR)");
  return a.positional().front();
}

int status(const fs::path& dir, SubcommandRun&) {
  const SweepStatus s = refusedAsUsage([&] { return sweepStatus(dir); });
  std::printf("%d tasks: %d done, %d failed, %d running, %d missing\n", s.tasks, s.done, s.failed,
              s.running, s.missing);
  for (std::size_t i = 0; i < s.failedMessages.size(); ++i)
    std::printf("  task %d failed: %s\n", s.failedTasks[i], s.failedMessages[i].c_str());
  return s.allDone() ? kExitOk : kExitNotDone;
}

// ---- collect ----------------------------------------------------------------------------

const Subcommand& collectSubcommand() {
  static const Subcommand command{
      "sweep collect",
      "acrl-cli sweep collect DIR [--out OUT] [--force]",
      "Checks that every task of DIR/plan.json has its result, none missing and none run\n"
      "twice, and writes into OUT (default DIR/results): runs.csv (a row per run, a column\n"
      "per grid key), points.csv (a row per grid point and condition: median, quartiles, n)\n"
      "and figures as PNG and PDF: MAE against each swept key with its IQR band, per\n"
      "condition, and a heat map of the median MAE for each pair of swept keys. For a power\n"
      "analysis's sweep (acrl-cli power --sweep): power.csv, replications.csv, settings.txt\n"
      "and the power curve, as acrl-cli power writes them.\n"
      "OUT is replaced whole or not at all.",
      {
          "--out OUT: output folder, default DIR/results (which collect replaces)",
          "--force: replace an existing OUT",
      },
      "Exit codes:\n"
      "  0  written\n"
      "  1  a file could not be written (OUT is then as it was)\n"
      "  2  usage error (tasks missing or failed, OUT exists and --force was not given)\n",
      true};
  return command;
}

struct CollectOptions {
  fs::path dir, out;
  bool force = false;
};

CollectOptions parseCollectOptions(const Arguments& a) {
  CollectOptions o;
  o.dir = parseDirOnly(a);
  o.out = a.has("out") ? fs::path(a.value("out")) : o.dir / "results";
  if (o.out.empty()) throw UsageError("--out must name a folder");
  o.force = a.has("force") || !a.has("out");
  return o;
}

// the figures' file stems: the keys as they are (parameter keys are plain words)
std::vector<std::string> drawFigures(const SweepResults& results, const OutputFolder& out) {
  std::vector<std::string> files;
  QCustomPlot plot;
  plot.resize(ui::kFigureWidth, ui::kFigureHeight);
  const std::vector<SweepCurve> curves = sweepCurves(results);
  for (const GridAxis& axis : results.plan.grid) {
    std::vector<SweepCurve> ofKey;
    for (const SweepCurve& c : curves)
      if (c.key == axis.key) ofKey.push_back(c);
    if (ofKey.empty()) continue;
    ui::SweepFigures::maeAgainstKey(plot, ofKey);
    files.push_back("mae_vs_" + axis.key);
    ui::savePng(plot, out.dir() / (files.back() + ".png"));
    ui::savePdf(plot, out.dir() / (files.back() + ".pdf"));
  }
  for (const SweepHeatMap& h : sweepHeatMaps(results)) {
    ui::SweepFigures::heatMap(plot, h);
    files.push_back("heatmap_" + h.keyX + "_" + h.keyY + "_" + h.condition);
    ui::savePng(plot, out.dir() / (files.back() + ".png"));
    ui::savePdf(plot, out.dir() / (files.back() + ".pdf"));
  }
  return files;
}

// a power analysis's sweep (acrl-cli power --sweep): the files acrl-cli power writes
int collectPower(const CollectOptions& o, const SweepResults& results, OutputFolder& out) {
  PowerRequest request;
  const power::PowerAnalysis analysis = refusedAsUsage([&] {
    request.design = powerDesignOf(results.plan);
    request.participants = powerParticipantsOf(results.plan);
    return powerAnalysisOf(results);
  });
  request.replications = results.plan.runs;
  request.seed = results.plan.seed;
  writePowerResults(request, analysis, out, "sweep collect");
  out.commit();
  printPowerSummary(analysis);
  std::fprintf(stderr, "acrl-cli sweep collect: %zu replications -> %s\n",
               analysis.replications.size(), o.out.string().c_str());
  return kExitOk;
}

int collect(const CollectOptions& o, SubcommandRun& run) {
  const SweepResults results = refusedAsUsage([&] { return collectSweep(o.dir); });
  const auto app = makeQtApplication<QApplication>(true);  // QCustomPlot, offscreen
  run.keepsOutput(o.out);
  OutputFolder out(o.out, o.force, "acrl-cli sweep collect");
  if (results.plan.kind == SweepKind::kPower) return collectPower(o, results, out);
  out.writeFile("runs.csv", sweepRunsCsv(results));
  out.writeFile("points.csv", sweepPointsCsv(results, summarizeSweepPoints(results)));
  const std::vector<std::string> figures = drawFigures(results, out);
  out.commit();
  for (const std::string& note : out.leftovers())
    std::fprintf(stderr, "acrl-cli sweep collect: %s\n", note.c_str());
  std::fprintf(stderr, "acrl-cli sweep collect: %zu runs, %d points, %zu figures -> %s\n",
               results.results.size(), results.plan.pointCount(), figures.size(),
               o.out.string().c_str());
  return kExitOk;
}

// ---- the verbs ---------------------------------------------------------------------------

struct SweepVerb {
  const char* name;
  int (*run)(const std::vector<std::string>& args);
};

int planVerb(const std::vector<std::string>& a) {
  return runSubcommand(a, planSubcommand(), parsePlanOptions, plan);
}
int runVerb(const std::vector<std::string>& a) {
  return runSubcommand(a, runSubcommandSpec(), parseRunOptions, run);
}
int statusVerb(const std::vector<std::string>& a) {
  return runSubcommand(a, statusSubcommand(), parseDirOnly, status);
}
int collectVerb(const std::vector<std::string>& a) {
  return runSubcommand(a, collectSubcommand(), parseCollectOptions, collect);
}

// in the order of commands()'s verbs for "sweep"
const std::vector<SweepVerb>& sweepVerbs() {
  static const std::vector<SweepVerb> verbs = {{"plan", planVerb},
                                               {"run", runVerb},
                                               {"status", statusVerb},
                                               {"collect", collectVerb},
                                               {"slurm", sweepSlurmCommand}};
  return verbs;
}

std::string sweepHelp() {
  return "Usage: acrl-cli sweep plan|run|status|collect|slurm [options]\n"
         "Parameter sweeps: plan a grid of settings x conditions x seeds, run its tasks\n"
         "(resumable, shareable between processes), see where they stand, and collect them\n"
         "into tables and figures. acrl-cli sweep VERB --help describes each.\n";
}

}  // namespace

std::vector<Subcommand> sweepSubcommands() {
  std::vector<Subcommand> list = {planSubcommand(), runSubcommandSpec(), statusSubcommand(),
                                  collectSubcommand()};
  for (const Subcommand& slurm : sweepSlurmSubcommands()) list.push_back(slurm);
  return list;  // in the order of sweepVerbs()
}

int sweepCommand(const std::vector<std::string>& args) {
  const std::string verb = args.empty() ? std::string() : args[0];
  if (verb.empty() || verb == "--help" || verb == "-h" || verb == "help") {
    std::fprintf(verb.empty() ? stderr : stdout, "%s", sweepHelp().c_str());
    return verb.empty() ? kExitUsage : kExitOk;
  }
  for (const SweepVerb& v : sweepVerbs())
    if (verb == v.name) return v.run(std::vector<std::string>(args.begin() + 1, args.end()));
  std::string names;
  for (const SweepVerb& v : sweepVerbs())
    names += (names.empty() ? "" : ", ") + std::string(v.name);
  std::fprintf(stderr, "acrl-cli sweep: unknown subcommand \"%s\"; use %s\n", verb.c_str(),
               names.c_str());
  return kExitUsage;
}

}  // namespace acrl::cli

// acrl-cli power: how many participants a study needs to detect an effect, by simulating whole
// studies and running the report's own test on each (docs/design.md section 4, Power analysis).
#include <QApplication>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <qcustomplot.h>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/parameter_options.h"
#include "app/cli/progress_bar.h"
#include "app/cli/qt_application.h"
#include "app/cli/subcommand.h"
#include "core/human/population.h"
#include "core/io/output_folder.h"
#include "core/power/power_curve.h"
#include "core/power/power_design.h"
#include "ui/figures/figure_export.h"
#include "ui/figures/figure_layout.h"
#include "ui/figures/power_figure.h"

namespace acrl::cli {
namespace {

namespace fs = std::filesystem;

const Subcommand& powerSubcommand() {
  static const Subcommand command{
      "power",
      "acrl-cli power --out DIR [--population NAME|FILE] [--participants LIST] "
      "[--replications R] [--measure M] [--test T] [--pair A,B] [--alpha A] [--null] "
      "[--seed S] [--jobs N] [--steps N] [--set KEY=VALUE ...] [--force]",
      "Estimates a study's power by simulation. Each replication is a whole study: that many\n"
      "participants drawn from the population, each through C, C+F and F in the\n"
      "counterbalanced orders (the study acrl-cli demo-study writes with the replication's\n"
      "seed), tested with the report's own test of the measure. The power at each number\n"
      "of participants is the fraction of replications that reject at alpha.\n"
      "Writes into DIR: power.csv (participants, replications, rejections, power and its\n"
      "95 % Wilson interval), replications.csv (each replication's seed, n, statistic, p),\n"
      "settings.txt and the power curve as power_curve.png and power_curve.pdf.\n"
      "Exit codes: 0 done, 1 a file that cannot be written, 2 usage error.",
      {
          "--out DIR: output folder; must not exist unless --force",
          "--force: replace an existing output folder (keeping files power did not write)",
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
      },
      ""};
  return command;
}

struct PowerOptions {
  power::PowerDesign design;
  std::vector<int> participants;
  int replications = 200;
  std::uint64_t seed = 2017;
  int jobs = 1;
  fs::path out;
  bool force = false;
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
  OutputFolder::check(o.out, o.force);
  o.participants = participantList(a.value("participants", "6,9,13,20,30"));
  o.replications = static_cast<int>(a.integer("replications", 200, 1, 1000000));
  o.seed = static_cast<std::uint64_t>(a.integer("seed", 2017, 0, 1LL << 52));
  o.jobs = static_cast<int>(a.integer("jobs", 1, 1, 256));
  o.design = parseDesign(a);
  return o;
}

// settings.txt: what the analysis ran, to read beside power.csv and to run it again
std::string settingsText(const PowerOptions& o) {
  const power::PowerDesign& d = o.design;
  std::string list;
  for (int n : o.participants) list += (list.empty() ? "" : ",") + std::to_string(n);
  std::ostringstream s;
  s << "population=" << d.population.name << "\nparticipants=" << list
    << "\nreplications=" << o.replications << "\nmeasure=" << power::powerMeasureKey(d.measure)
    << "\ntest=" << power::powerTestKey(d.test) << "\n";
  if (d.test == power::PowerTest::kWilcoxon) s << "pair=" << d.pair[0] << "," << d.pair[1] << "\n";
  s << "alpha=" << d.alpha << "\nnull=" << (d.null ? "yes" : "no") << "\nseed=" << o.seed
    << "\n\n# run parameters\n"
    << d.params.toKeyValue();
  return s.str();
}

void writeFigure(const PowerOptions& o, const std::vector<power::PowerPoint>& points,
                 const OutputFolder& out) {
  QCustomPlot plot;
  plot.resize(ui::kFigureWidth, ui::kFigureHeight);
  ui::PowerFigure::draw(plot, o.design, points);
  for (const QString& problem : ui::figureLayoutProblems(plot))
    std::fprintf(stderr, "acrl-cli power: figure: %s\n", problem.toStdString().c_str());
  ui::savePng(plot, out.dir() / "power_curve.png");
  ui::savePdf(plot, out.dir() / "power_curve.pdf");
}

int writePower(const PowerOptions& o, SubcommandRun& run) {
  const auto app = makeQtApplication<QApplication>(true);  // the figure; no display needed
  run.keepsOutput(o.out);
  OutputFolder out(o.out, o.force, "acrl-cli power");
  ProgressBar& bar = run.startProgress("power");
  const auto start = std::chrono::steady_clock::now();
  const power::PowerAnalysis analysis =
      power::analysePower(o.design, o.participants, o.replications, o.seed, o.jobs,
                          [&](int done, int total) { bar.update(done, total); });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.writeFile("power.csv", power::powerCsv(analysis.points));
  out.writeFile("replications.csv", power::replicationsCsv(analysis.replications));
  out.writeFile("settings.txt", settingsText(o));
  writeFigure(o, analysis.points, out);
  out.commit();
  bar.finish();
  for (const power::PowerPoint& p : analysis.points)
    std::printf("n = %3d: power %.3f [%.3f, %.3f] (%d of %d)\n", p.participants, p.power,
                p.wilsonLow, p.wilsonHigh, p.rejections, p.replications);
  const int enough = power::participantsForPower(analysis.points, 0.8);
  std::printf("power 0.8 %s; %zu replications in %.1f s on %d threads -> %s\n",
              enough ? ("reached at n = " + std::to_string(enough)).c_str()
                     : "reached at none of these sizes",
              analysis.replications.size(), seconds, o.jobs, o.out.string().c_str());
  return kExitOk;
}

}  // namespace

int powerCommand(const std::vector<std::string>& args) {
  return runSubcommand(args, powerSubcommand(), parsePowerOptions, writePower);
}

}  // namespace acrl::cli

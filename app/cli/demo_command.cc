// acrl-cli demo-study: a study database filled with simulated participants and the simulated
// conditions, to try the review window and the report without people.
#include <cstdio>
#include <filesystem>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/parameter_options.h"
#include "app/cli/progress_bar.h"
#include "app/cli/subcommand.h"
#include "core/human/population.h"
#include "core/store/database_lock.h"
#include "core/store/run_results.h"
#include "core/store/study_database.h"
#include "core/study/parameters.h"
#include "core/study/randomizer.h"
#include "core/study/simulated_participant.h"

namespace acrl::cli {
namespace {

// the population of demo studies when --population is not given
constexpr const char* kDefaultPopulation = "paper2017";

const Subcommand& demoSubcommand() {
  static const Subcommand command{
      "demo-study",
      "acrl-cli demo-study --db FILE [--participants N] [--population NAME|FILE] "
      "[--seeds N] [--seed S] [--set KEY=VALUE ...] [--params FILE] [--force]",
      "Creates a study database holding a demo study: N simulated participants drawn from a\n"
      "population (their EMG with their own reaction delay, amplitude, noise, artefacts and\n"
      "fatigue, their feedback with their own rate, balance, accuracy and delay, and their\n"
      "own cost of doing both in C+F), each through C, C+F and F in a counterbalanced order,\n"
      "and sim(C+F) and sim(C) for N seeds each. Then: acrl-cli report --db FILE --out DIR.",
      {
          "--db FILE: the study database to create",
          "--participants N: simulated participants, default 3",
          "--population NAME|FILE: paper2017, even or a population file, default " +
              std::string(kDefaultPopulation),
          "--seeds N: runs of each simulated condition, default 30",
          "--seed S: study seed, default 2017",
          "--steps N: steps per run (at least 1000), default 10400",
          "--set KEY=VALUE: a parameter of every run, e.g. punishment=constant or\n"
          "trajectory=multi; recorded as the study's parameters (repeatable)",
          "--params FILE: the study's parameters from a file: key=value lines or JSON",
          "--force: replace FILE if it is a study database no program has open",
      },
      ""};
  return command;
}

// Throws UsageError unless `path` is missing, or `force` is given and it is a study database
// (StoreError for any other file: --force replaces only what this application wrote).
void replaceableOrNew(const std::string& path, bool force) {
  if (!std::filesystem::exists(path)) return;
  if (!force) throw UsageError(path + " already exists; pass --force to replace it");
  if (std::filesystem::is_regular_file(path) && std::filesystem::file_size(path) == 0) return;
  store::checkStudyDatabaseFile(path);
}

struct DemoOptions {
  std::string path;
  int participants = 3;
  int seeds = 30;
  std::uint64_t studySeed = 2017;
  bool force = false;
  Parameters params;
  human::Population population;
};

DemoOptions parseDemoOptions(const Arguments& a) {
  DemoOptions o;
  o.path = a.value("db");
  if (o.path.empty()) throw UsageError("--db is required");
  o.participants = static_cast<int>(a.integer("participants", 3, 1, 600));
  o.seeds = static_cast<int>(a.integer("seeds", 30, 0, 10000));
  o.studySeed = static_cast<std::uint64_t>(a.integer("seed", 2017, 0, 1LL << 52));
  o.params = parametersFromOptions(a);
  if (o.params.steps < 1000)
    throw UsageError("--steps: a demo study's runs need at least 1000 steps, not " +
                     std::to_string(o.params.steps));
  o.force = a.has("force");
  // a population that cannot be read is refused before anything is written
  o.population = human::loadPopulation(a.value("population", kDefaultPopulation));
  return o;
}

// The study's participants and simulated runs, into a new database at o.path.
int writeDemoStudy(const DemoOptions& o, SubcommandRun& command) {
  ProgressBar& bar = command.startProgress("demo-study");
  const std::string& path = o.path;
  const Parameters& params = o.params;
  replaceableOrNew(path, o.force);  // refused before anything is written
  // held from here to the end: a second demo-study, or a session on the file, is refused
  store::DatabaseLock::setProgramName("acrl-cli demo-study");
  const store::DatabaseLock lock(path);
  if (std::filesystem::exists(path)) {
    replaceableOrNew(path, o.force);  // it may have been made meanwhile
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  }

  store::StudyDatabase db(path);
  const std::string json = params.toJson().dump();
  const std::int64_t study = db.createStudy("Demo study", o.studySeed, json, "builtin");
  const std::vector<SimulatedParticipant> people =
      simulatedParticipants(o.population, o.participants, o.studySeed);
  const int total = 3 * o.participants + 2 * o.seeds;
  int done = 0;
  for (const SimulatedParticipant& person : people) {
    store::storeSimulatedParticipant(
        db, study, params, person, ACRL_VERSION, [] { return false; },
        [&] { bar.update(++done, total); });
  }
  for (const char* code : {"simCF", "simC"}) {
    for (int k = 0; k < o.seeds; ++k) {
      const std::uint64_t seed = o.studySeed + static_cast<std::uint64_t>(k);
      const RunResult result = simulateRun(params, *findCondition(code), seed);
      store::storeSimulatedRun(db, db.study(study), code, seed, result, ACRL_VERSION);
      bar.update(++done, total);
    }
  }
  bar.finish();
  std::printf(
      "acrl-cli demo-study: %d participants of population %s x 3 conditions and 2 x %d "
      "simulated runs -> %s\n"
      "next: acrl-cli report --db %s --out report\n",
      o.participants, o.population.name.c_str(), o.seeds, path.c_str(), path.c_str());
  return kExitOk;
}

}  // namespace

std::vector<Subcommand> demoStudySubcommands() { return {demoSubcommand()}; }

int demoStudyCommand(const std::vector<std::string>& args) {
  return runSubcommand(args, demoSubcommand(), parseDemoOptions, writeDemoStudy);
}

}  // namespace acrl::cli

// acrl-cli demo-study: a study database filled with simulated participants and the simulated
// conditions, to try the review window and the report without people.
#include <cstdio>
#include <filesystem>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "core/store/database_lock.h"
#include "core/store/run_results.h"
#include "core/store/study_database.h"
#include "core/study/parameters.h"
#include "core/study/randomizer.h"
#include "core/study/simulated_participant.h"

namespace acrl::cli {
namespace {

ArgumentParser demoParser() {
  ArgumentParser p(
      "acrl-cli demo-study --db FILE [--participants N] [--seeds N] [--seed S] [--force]",
      "Creates a study database holding a demo study: N simulated participants (their\n"
      "EMG with their own noise and delay, their feedback from a simulated trainer with\n"
      "their own rates), each through C, C+F and F in a counterbalanced order, and\n"
      "sim(C+F) and sim(C) for N seeds each. Then: acrl-cli report --db FILE --out DIR.");
  p.option({"db", "FILE", "the study database to create"})
      .option({"participants", "N", "simulated participants, default 3"})
      .option({"seeds", "N", "runs of each simulated condition, default 30"})
      .option({"seed", "S", "study seed, default 2017"})
      .option({"steps", "N", "steps per run, default 10400"})
      .option({"force", "", "replace FILE if it is a study database no program has open"});
  return p;
}

// Throws UsageError unless `path` is missing, or `force` is given and it is a study database
// (StoreError for any other file: --force replaces only what this application wrote).
void replaceableOrNew(const std::string& path, bool force) {
  if (!std::filesystem::exists(path)) return;
  if (!force) throw UsageError(path + " already exists; pass --force to replace it");
  if (std::filesystem::is_regular_file(path) && std::filesystem::file_size(path) == 0) return;
  store::checkStudyDatabaseFile(path);
}

}  // namespace

int demoStudyCommand(const std::vector<std::string>& args) {
  const ArgumentParser parser = demoParser();
  ProgressBar bar("demo-study");
  try {
    const Arguments a = parser.parse(args, false);
    if (a.has("help")) {
      std::printf("%s", parser.help().c_str());
      return kExitOk;
    }
    const std::string path = a.value("db");
    if (path.empty()) throw UsageError("--db is required");
    const int participants = static_cast<int>(a.integer("participants", 3, 1, 600));
    const int seeds = static_cast<int>(a.integer("seeds", 30, 0, 10000));
    const auto studySeed = static_cast<std::uint64_t>(a.integer("seed", 2017, 0, 1LL << 52));
    Parameters params;
    params.steps = a.integer("steps", params.steps, 1000, 100000000);
    replaceableOrNew(path, a.has("force"));  // refused before anything is written
    // held from here to the end: a second demo-study, or a session on the file, is refused
    store::DatabaseLock::setProgramName("acrl-cli demo-study");
    const store::DatabaseLock lock(path);
    if (std::filesystem::exists(path)) {
      replaceableOrNew(path, a.has("force"));  // it may have been made meanwhile
      for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    }

    store::StudyDatabase db(path);
    const std::string json = params.toJson().dump();
    const std::int64_t study = db.createStudy("Demo study", studySeed, json, "builtin");
    const std::vector<SimulatedParticipant> people = simulatedParticipants(participants);
    const int total = 3 * participants + 2 * seeds;
    int done = 0;
    for (const SimulatedParticipant& person : people) {
      const store::ParticipantRow p = db.enrolParticipant(study, "simulated participant");
      for (int position = 0; position < 3; ++position) {
        store::RunInfo info;
        info.softwareVersion = ACRL_VERSION;
        info.arm = params.arm;
        info.emgSource = "simulated participant";
        info.feedbackSource = "simulated trainer";
        info.stepsPlanned = params.steps;
        const std::int64_t id = db.startParticipantRun(p.id, position, info);
        const store::RunRow run = db.run(id);
        store::storeRunResult(db, id,
                              simulateParticipantRun(params, *findCondition(run.info.condition),
                                                     person, run.info.seed));
        bar.update(++done, total);
      }
      db.setParticipantStatus(p.id, "complete");
    }
    for (const char* code : {"simCF", "simC"}) {
      for (int k = 0; k < seeds; ++k) {
        const RunResult result =
            simulateRun(params, *findCondition(code), studySeed + static_cast<std::uint64_t>(k));
        store::storeSimulatedRun(db, db.study(study), code,
                                 studySeed + static_cast<std::uint64_t>(k), result, ACRL_VERSION);
        bar.update(++done, total);
      }
    }
    bar.finish();
    std::printf(
        "acrl-cli demo-study: %d participants x 3 conditions and 2 x %d simulated runs -> %s\n"
        "next: acrl-cli report --db %s --out report\n",
        participants, seeds, path.c_str(), path.c_str());
    return kExitOk;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "acrl-cli demo-study: %s\nTry 'acrl-cli demo-study --help'.\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    bar.finish();
    std::fprintf(stderr, "acrl-cli demo-study: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace acrl::cli

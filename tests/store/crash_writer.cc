// Helper process for the kill -9 test: runs a live sim(C) session into a study database and
// prints "started <run id>" once the first step is logged. The test kills it mid-run.
#include <cstdio>
#include <thread>

#include "core/session/session_runner.h"
#include "core/store/database_writer.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: crash_writer DATABASE\n");
    return 2;
  }
  acrl::Parameters params;
  acrl::store::StudyDatabase db(argv[1]);
  acrl::store::RunInfo info;
  info.condition = "simC";
  info.seed = 1;
  info.parametersJson = params.toJson().dump();
  info.softwareVersion = "test";
  info.arm = params.arm;
  info.emgSource = "simulated";
  info.feedbackSource = "none";
  info.stepsPlanned = params.steps;
  const std::int64_t runId = db.createRun(info);

  acrl::PressQueue presses;
  acrl::SessionLog log(params.steps);
  acrl::SessionRunner runner(params, *acrl::findCondition("simC"), 1, nullptr, presses, log);
  acrl::store::DatabaseWriter writer(argv[1], runId, log);
  runner.start();
  while (log.size() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::printf("started %lld\n", static_cast<long long>(runId));
  std::fflush(stdout);
  runner.waitUntilDone(std::chrono::minutes(10));
  writer.finish(acrl::store::RunStatus::kComplete);
  return 0;
}

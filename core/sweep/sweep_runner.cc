#include "core/sweep/sweep_runner.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <mutex>
#include <string_view>
#include <system_error>
#include <thread>

#include "core/io/number_format.h"
#include "core/io/text_buffer.h"
#include "core/io/text_file.h"
#include "core/study/run.h"
#include "core/sweep/claim_refresher.h"
#include "core/sweep/power_sweep.h"
#include "core/sweep/sweep_claim.h"

namespace acrl {
namespace fs = std::filesystem;

namespace {

std::string taskStem(int task) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d", task);
  return name;
}

// Written under NAME.partial-PID and renamed into place: a reader sees the whole file or none.
// Not synced one by one (a sync per task would cost more than a short run): runSweep() syncs
// the folder's file system once at its end, and a result that a power cut left empty counts as
// missing (taskDone()), so the task is simply run again.
void writeAtomically(const fs::path& path, std::string_view text) {
  const fs::path temp = path.string() + ".partial-" + std::to_string(::getpid());
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw FileError("cannot write " + path.string() + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = errno;
      ::close(fd);
      ::unlink(temp.c_str());
      throw FileError("cannot write " + path.string() + ": " + std::strerror(error));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 || ::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    throw FileError("cannot write " + path.string() + ": " + std::strerror(error));
  }
}

// syncs the file system that holds `dir` (Linux syncfs): every result written so far is then
// on the disk
void syncFolder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::syncfs(fd);
  ::close(fd);
}

}  // namespace

std::optional<TaskRange> TaskRange::parse(const std::string& text) {
  const auto dash = text.find('-');
  const auto first = parseInt(text.substr(0, dash));
  const auto last = dash == std::string::npos ? first : parseInt(text.substr(dash + 1));
  if (!first || !last || *first < 1 || *last < *first || *last > 100000000) return std::nullopt;
  return TaskRange{static_cast<int>(*first), static_cast<int>(*last)};
}

bool taskDone(const fs::path& dir, int task) {
  std::error_code ec;
  const auto size = fs::file_size(sweepTaskFile(dir, task), ec);
  return !ec && size > 0;
}

fs::path sweepTaskFile(const fs::path& dir, int task) {
  return dir / "tasks" / (taskStem(task) + ".json");
}
fs::path sweepFailedFile(const fs::path& dir, int task) {
  return dir / "tasks" / (taskStem(task) + ".failed.json");
}
fs::path sweepClaimFile(const fs::path& dir, int task) {
  return dir / "tasks" / (taskStem(task) + ".claim");
}
fs::path sweepStepsFile(const fs::path& dir, int task) {
  return dir / "steps" / (taskStem(task) + ".csv");
}

SweepTaskResult runSweepTask(
    const SweepPlan& plan, const SweepTask& task, const fs::path& stepsFile,
    const std::map<std::string, std::vector<SimulatedParticipant>>& participants) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  SweepTaskResult r = SweepTaskResult::of(task);
  try {
    const Condition* condition = findCondition(task.condition);
    if (!condition) throw SweepError("unknown condition " + quotedForMessage(task.condition));
    const Parameters params = plan.parametersOf(task);
    const auto population = task.values.find(kPopulationKey);
    const RunResult run = [&] {  // each validates (RunError)
      if (population == task.values.end()) return simulateRun(params, *condition, task.seed);
      const auto drawn = participants.find(population->second);
      if (drawn == participants.end() || task.run < 0 ||
          task.run >= static_cast<int>(drawn->second.size()))
        throw SweepError("task " + std::to_string(task.number) + ": no participant of " +
                         quotedForMessage(population->second) + " for run " +
                         std::to_string(task.run));
      return simulateParticipantRun(params, *condition,
                                    drawn->second[static_cast<std::size_t>(task.run)], task.seed);
    }();
    const RunMetrics& m = run.metrics;
    r.maeRad = m.mae;
    r.maeFirst1000 = m.maeFirst1000;
    r.emgError = m.emgError;
    r.feedbackCount = m.feedbackCount;
    r.rewards = m.rewardCount;
    r.punishments = m.punishCount;
    r.refused = m.refusedCount;
    r.convergenceStep = m.convergenceStep;
    if (run.divergence.happened()) {
      r.status = "diverged";
      r.divergedStep = run.divergence.step;
      r.message = run.divergence.text();
    }
    r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (!stepsFile.empty()) {
      TextBuffer text;
      appendStepRecordsCsv(text, run.records);
      writeAtomically(stepsFile, text.view());
    }
  } catch (const FileError&) {
    throw;  // the disk's fault, not the task's: the sweep stops
  } catch (const std::exception& e) {
    // a run that cannot start (RunError), a plan value that does not read (SweepError), or
    // any other throw of the run: this task's failure, retried by the next sweep run
    r.status = "failed";
    r.message = e.what();
  }
  if (r.status == "failed") r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

SweepRunSummary runSweep(const SweepRunOptions& options, const SweepProgress& progress) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const SweepPlan plan = readSweepPlan(options.dir);
  // a power plan's design, read once (its population file is in it)
  const std::optional<power::PowerDesign> design =
      plan.kind == SweepKind::kPower ? std::optional(powerDesignOf(plan)) : std::nullopt;
  const auto participants = sweepParticipants(plan);  // drawn once, for every task
  const int count = static_cast<int>(plan.tasks.size());
  const TaskRange range = options.range.value_or(TaskRange{1, count});
  if (range.last > count)
    throw SweepError("--tasks " + std::to_string(range.first) + "-" + std::to_string(range.last) +
                     ": the plan has " + std::to_string(count) + " tasks");
  std::error_code ec;
  fs::create_directories(options.dir / "tasks", ec);
  if (ec)
    throw FileError("cannot create " + (options.dir / "tasks").string() + ": " + ec.message());
  if (plan.keepSteps) {
    fs::create_directories(options.dir / "steps", ec);
    if (ec)
      throw FileError("cannot create " + (options.dir / "steps").string() + ": " + ec.message());
  }

  SweepRunSummary summary;
  summary.tasks = range.last - range.first + 1;
  std::atomic<int> next{range.first};
  std::atomic<int> alreadyDone{0}, ran{0}, failed{0}, busy{0};
  std::mutex progressMutex;
  int dealt = 0;
  std::exception_ptr failure;
  std::mutex failureMutex;
  std::atomic<bool> stop{false};
  ClaimRefresher refresher;  // the claims held stay fresh for the other nodes

  const auto dealWith = [&](const SweepTask& task) {
    const fs::path resultFile = sweepTaskFile(options.dir, task.number);
    if (taskDone(options.dir, task.number)) return ++alreadyDone, void();
    const std::optional<TaskClaim> claim =
        TaskClaim::acquire(sweepClaimFile(options.dir, task.number));
    if (!claim) return ++busy, void();
    refresher.hold(*claim);
    struct Release {
      ClaimRefresher& refresher;
      const TaskClaim& claim;
      ~Release() { refresher.release(claim); }
    } release{refresher, *claim};
    // finished by another process between the look and the claim
    if (taskDone(options.dir, task.number)) return ++alreadyDone, void();
    const SweepTaskResult result =
        design
            ? runPowerTask(*design, task)
            : runSweepTask(plan, task,
                           plan.keepSteps ? sweepStepsFile(options.dir, task.number) : fs::path(),
                           participants);
    const std::string text = sweepTaskResultJson(result).dump(0) + "\n";
    const fs::path failedFile = sweepFailedFile(options.dir, task.number);
    if (result.status == "failed") {
      writeAtomically(failedFile, text);
      ++failed;
    } else {
      writeAtomically(resultFile, text);
      std::error_code ignored;
      fs::remove(failedFile, ignored);
      ++ran;
    }
  };
  const auto worker = [&]() {
    while (!stop) {
      const int n = next.fetch_add(1);
      if (n > range.last) return;
      try {
        dealWith(plan.tasks[static_cast<std::size_t>(n - 1)]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure) failure = std::current_exception();
        stop = true;
        return;
      }
      std::lock_guard<std::mutex> lock(progressMutex);
      ++dealt;
      if (progress) progress(dealt, summary.tasks);
    }
  };
  const int jobs = std::clamp(options.jobs, 1, std::max(1, summary.tasks));
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  syncFolder(options.dir / "tasks");
  if (failure) std::rethrow_exception(failure);
  summary.alreadyDone = alreadyDone;
  summary.ran = ran;
  summary.failed = failed;
  summary.busy = busy;
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

}  // namespace acrl

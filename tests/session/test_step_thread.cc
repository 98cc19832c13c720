// The session's step thread asks for a real-time policy so that the arm view's renderer and the
// plots cannot delay a step: SCHED_FIFO at priority 10 where the process may (root or
// CAP_SYS_NICE), and a session that runs all the same where it may not.
#include <dirent.h>
#include <linux/capability.h>
#include <pthread.h>
#include <sched.h>
#include <sys/syscall.h>
#include <sys/types.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "core/session/press_queue.h"
#include "core/session/session_log.h"
#include "core/session/session_runner.h"

namespace acrl {
namespace {

using namespace std::chrono_literals;

// The ids of this process's threads that run SCHED_FIFO, with their priorities.
std::vector<std::pair<pid_t, int>> fifoThreads() {
  std::vector<std::pair<pid_t, int>> out;
  DIR* dir = opendir("/proc/self/task");
  if (!dir) return out;
  while (const dirent* e = readdir(dir)) {
    const pid_t tid = static_cast<pid_t>(std::atoi(e->d_name));
    if (tid <= 0 || sched_getscheduler(tid) != SCHED_FIFO) continue;
    sched_param p{};
    sched_getparam(tid, &p);
    out.emplace_back(tid, p.sched_priority);
  }
  closedir(dir);
  return out;
}

// Whether a thread of this process may take SCHED_FIFO: tried on a scratch thread.
bool mayUseRealTime() {
  bool allowed = false;
  std::thread probe([&allowed] {
    sched_param p{};
    p.sched_priority = 10;
    allowed = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  });
  probe.join();
  return allowed;
}

// A sim(C) session of `steps` steps, not started.
struct SimulatedSession {
  explicit SimulatedSession(std::int64_t steps)
      : log(steps), runner(paramsOf(steps), *findCondition("simC"), 1, nullptr, presses, log) {}
  static Parameters paramsOf(std::int64_t steps) {
    Parameters p;
    p.steps = steps;
    return p;
  }
  PressQueue presses;
  SessionLog log;
  SessionRunner runner;
};

TEST(StepThread, RunsRealTimeAtPriorityTenWhileTheSessionRuns) {
  if (!mayUseRealTime()) GTEST_SKIP() << "this process may not use SCHED_FIFO (no CAP_SYS_NICE)";
  ASSERT_TRUE(fifoThreads().empty());
  SimulatedSession session(100);
  SessionLog& log = session.log;
  SessionRunner& runner = session.runner;
  runner.start();
  const auto until = std::chrono::steady_clock::now() + 2s;
  while (log.size() < 3 && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(5ms);
  const auto fifo = fifoThreads();
  runner.stop();
  ASSERT_TRUE(runner.waitUntilDone(5s));
  ASSERT_EQ(fifo.size(), 1u) << "one real-time thread: the step thread";
  EXPECT_EQ(fifo[0].second, 10);
  EXPECT_NE(fifo[0].first, static_cast<pid_t>(getpid())) << "not the caller's thread";
}

// Drops CAP_SYS_NICE from the calling thread's effective set; threads it starts inherit that.
bool dropSysNiceOnThisThread() {
  __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
  __user_cap_data_struct data[_LINUX_CAPABILITY_U32S_3] = {};
  if (syscall(SYS_capget, &header, data) != 0) return false;
  data[CAP_TO_INDEX(CAP_SYS_NICE)].effective &= ~CAP_TO_MASK(CAP_SYS_NICE);
  return syscall(SYS_capset, &header, data) == 0;
}

TEST(StepThread, SessionKeepsItsPeriodWithoutTheRightToRaiseIt) {
  // a thread without CAP_SYS_NICE (and RLIMIT_RTPRIO 0) starts the session: the step thread
  // cannot take real time, and the session runs all the same
  bool dropped = false;
  std::vector<std::pair<pid_t, int>> fifoWhileRunning;
  std::int64_t steps = 0;
  SessionState state = SessionState::kReady;
  std::thread starter([&] {
    dropped = dropSysNiceOnThisThread();
    if (!dropped) return;
    SimulatedSession session(20);
    session.runner.start();
    std::this_thread::sleep_for(100ms);
    fifoWhileRunning = fifoThreads();
    session.runner.waitUntilDone(10s);
    steps = session.log.size();
    state = session.runner.status().state;
  });
  starter.join();
  if (!dropped) GTEST_SKIP() << "cannot drop CAP_SYS_NICE here";
  EXPECT_TRUE(fifoWhileRunning.empty());
  EXPECT_EQ(state, SessionState::kFinished);
  EXPECT_EQ(steps, 20);
}

}  // namespace
}  // namespace acrl

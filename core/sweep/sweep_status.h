#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace acrl {

/// Where a sweep's tasks stand, read from DIR/tasks (one directory listing).
struct SweepStatus {
  int tasks = 0;
  int done = 0;     ///< with a result (complete or diverged)
  int failed = 0;   ///< failed, no result yet: the next `sweep run` tries them again
  int running = 0;  ///< claimed by a live process (or one on another host)
  int missing = 0;  ///< neither: never run, or their process was killed
  std::vector<int> failedTasks;
  std::vector<int> missingTasks;
  std::vector<std::string> failedMessages;  ///< of the first few failed tasks
  bool allDone() const { return done == tasks; }
};

/// Reads DIR's plan and task files. Throws SweepError for an unreadable plan.
SweepStatus sweepStatus(const std::filesystem::path& dir);

}  // namespace acrl

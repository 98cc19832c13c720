#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace acrl {

/// Who holds a task's claim file: "PID HOST".
struct ClaimOwner {
  long pid = 0;
  std::string host;
  /// On this host with its process gone (or unreadable and older than a minute): stale.
  bool stale = false;
};

/// Reads the claim file at `path`; nullopt if there is none.
std::optional<ClaimOwner> readClaim(const std::filesystem::path& path);

/// A task's claim, held by this process while it runs the task: created with O_EXCL, so that of
/// processes racing for one task exactly one gets it; removed when the object goes.
class TaskClaim {
 public:
  /// Claims `path`, taking over a stale claim; nullopt if a live process holds it. Throws
  /// FileError if the claim cannot be created for another reason.
  static std::optional<TaskClaim> acquire(const std::filesystem::path& path);
  TaskClaim(TaskClaim&& other) noexcept;
  TaskClaim& operator=(TaskClaim&&) = delete;
  TaskClaim(const TaskClaim&) = delete;
  ~TaskClaim();

  /// "PID HOST" of this process.
  static std::string ownText();

 private:
  explicit TaskClaim(std::filesystem::path path) : m_path(std::move(path)) {}
  std::filesystem::path m_path;
};

}  // namespace acrl

#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

namespace acrl {

/// How long a claim of another host stays good without being refreshed. Its holder refreshes
/// it (TaskClaim::refresh()) every kClaimRefresh while it runs the task, so a claim older than
/// this is one whose process was killed there (a node lost, a job past its time limit), and the
/// next `sweep run` on any node takes the task over.
inline constexpr std::chrono::minutes kClaimLease{10};
inline constexpr std::chrono::seconds kClaimRefresh{60};

/// Who holds a task's claim file: "PID HOST [JOB]", JOB being the Slurm job and array task
/// that runs it ("123_4", or "123"), when it runs under Slurm.
struct ClaimOwner {
  long pid = 0;
  std::string host;
  std::string job;
  /// On this host with its process gone, on another host and not refreshed for kClaimLease,
  /// or unreadable and older than a minute: stale.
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

  /// Marks the claim as still held (its modification time set to now); false if it cannot.
  bool refresh() const;
  const std::filesystem::path& path() const { return m_path; }

  /// "PID HOST [JOB]" of this process.
  static std::string ownText();

 private:
  explicit TaskClaim(std::filesystem::path path) : m_path(std::move(path)) {}
  std::filesystem::path m_path;
};

}  // namespace acrl

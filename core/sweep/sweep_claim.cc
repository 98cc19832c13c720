#include "core/sweep/sweep_claim.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <system_error>

#include "core/io/text_file.h"

namespace acrl {
namespace fs = std::filesystem;

namespace {

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::optional<std::string> readIfThere(const fs::path& path) {
  try {
    return readTextFile(path);
  } catch (const FileError&) {
    return std::nullopt;
  }
}

bool processAlive(long pid) { return pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM); }

// The Slurm job and array task this process runs in ("JOB_TASK", "JOB"), or "" outside Slurm.
std::string slurmJob() {
  const char* array = std::getenv("SLURM_ARRAY_JOB_ID");
  const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
  if (array && task && *array && *task) return std::string(array) + "_" + task;
  const char* job = std::getenv("SLURM_JOB_ID");
  return job && *job ? job : "";
}

// how long ago `path` was last written or refreshed; nullopt if it cannot be read
std::optional<fs::file_time_type::duration> ageOf(const fs::path& path) {
  std::error_code ec;
  const auto written = fs::last_write_time(path, ec);
  if (ec) return std::nullopt;
  return fs::file_time_type::clock::now() - written;
}

}  // namespace

std::string TaskClaim::ownText() {
  const std::string job = slurmJob();
  return std::to_string(static_cast<long>(::getpid())) + " " + hostName() +
         (job.empty() ? "" : " " + job) + "\n";
}

bool TaskClaim::refresh() const {
  return !m_path.empty() && ::utimensat(AT_FDCWD, m_path.c_str(), nullptr, 0) == 0;
}

std::optional<ClaimOwner> readClaim(const fs::path& path) {
  const std::optional<std::string> text = readIfThere(path);
  if (!text) return std::nullopt;
  ClaimOwner owner;
  std::istringstream in(*text);
  if (!(in >> owner.pid >> owner.host)) {
    // created but not yet written, or its writer died in between: stale once it is old
    const auto age = ageOf(path);
    owner.pid = 0;
    owner.stale = age && *age > std::chrono::minutes(1);
    return owner;
  }
  in >> owner.job;  // absent outside Slurm
  if (owner.host == hostName()) {
    owner.stale = !processAlive(owner.pid);
  } else {  // another node's: good while its holder refreshes it
    const auto age = ageOf(path);
    owner.stale = age && *age > kClaimLease;
  }
  return owner;
}

std::optional<TaskClaim> TaskClaim::acquire(const fs::path& path) {
  const std::string own = ownText();
  for (int attempt = 0; attempt < 4; ++attempt) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) {
      const bool written = ::write(fd, own.data(), own.size()) == static_cast<ssize_t>(own.size());
      ::close(fd);
      if (!written) {
        ::unlink(path.c_str());
        throw FileError("cannot write " + path.string() + ": " + std::strerror(errno));
      }
      return TaskClaim(path);
    }
    if (errno != EEXIST)
      throw FileError("cannot create " + path.string() + ": " + std::strerror(errno));
    const std::optional<std::string> before = readIfThere(path);
    if (!before) continue;  // released meanwhile
    const std::optional<ClaimOwner> owner = readClaim(path);
    if (owner && !owner->stale) return std::nullopt;
    // stale: move it aside under a name of our own, and look at what was moved
    const fs::path aside = path.string() + ".stale-" + std::to_string(::getpid());
    if (::rename(path.c_str(), aside.c_str()) != 0) continue;  // another process took it over
    const std::optional<std::string> moved = readIfThere(aside);
    if (moved && *moved != *before) {
      // a live claim made after our look: put it back (link never replaces a claim)
      (void)::link(aside.c_str(), path.c_str());
      ::unlink(aside.c_str());
      return std::nullopt;
    }
    ::unlink(aside.c_str());
  }
  return std::nullopt;
}

TaskClaim::TaskClaim(TaskClaim&& other) noexcept : m_path(std::move(other.m_path)) {
  other.m_path.clear();
}

TaskClaim::~TaskClaim() {
  if (!m_path.empty()) ::unlink(m_path.c_str());
}

}  // namespace acrl

#include "core/store/database_lock.h"

#include <errno.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <QDateTime>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>

#include "core/store/sqlite_connection.h"
#include "core/store/store_error.h"

namespace acrl::store {
namespace {

struct Held {
  int fd = -1;
  int users = 0;
};

std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, Held>& registry() {
  static std::map<std::string, Held> held;
  return held;
}
std::string& programName() {
  static std::string name = program_invocation_short_name;
  return name;
}

std::string hostName() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) return "this computer";
  return host;
}

// What the holder wrote in its lock file, as one line: "acrl-studio (PID 123 on lab-pc, since
// 2026-12-18T13:02:15Z)".
std::string holderOf(int fd) {
  // a holder that has just taken the lock writes its line right after: wait for it a little
  for (int attempt = 0; attempt < 50; ++attempt) {
    char text[512] = {};
    const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
    std::string holder = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : std::string();
    if (!holder.empty() && holder.back() == '\n') {
      holder.pop_back();
      return holder;
    }
    ::usleep(10000);
  }
  return "another program (it has not said which)";
}

void sayWhoHolds(int fd) {
  const std::string since = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
  const std::string text = programName() + " (PID " + std::to_string(::getpid()) + " on " +
                           hostName() + ", since " + since + ")\n";
  if (::ftruncate(fd, 0) == 0 && ::pwrite(fd, text.data(), text.size(), 0) > 0) ::fsync(fd);
}

}  // namespace

std::string lockFilePath(const std::string& databasePath) { return databasePath + ".lock"; }

void DatabaseLock::setProgramName(const std::string& name) {
  const std::lock_guard<std::mutex> guard(registryMutex());
  programName() = name;
}

DatabaseLock::DatabaseLock(const std::string& databasePath) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // one lock for one file, whatever symbolic links its path goes through
  fs::path file = fs::weakly_canonical(fs::absolute(databasePath, ec), ec);
  if (ec) file = fs::absolute(databasePath, ec).lexically_normal();
  m_key = lockFilePath(file.string());
  const std::lock_guard<std::mutex> guard(registryMutex());
  Held& held = registry()[m_key];
  if (held.users > 0) {
    ++held.users;
    return;
  }
  registry().erase(m_key);
  detail::makePrivateFolder(QString::fromStdString(file.parent_path().string()));
  const int fd = ::open(m_key.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd < 0) {
    if (errno == EACCES || errno == EROFS || errno == EPERM)
      throw ReadOnlyStoreError(databasePath + " is read-only: open it for review, or copy it (" +
                               m_key + " cannot be made)");
    throw StoreError(databasePath + ": cannot make its lock file " + m_key + ": " +
                     std::strerror(errno));
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string holder = holderOf(fd);
    ::close(fd);
    if (error == EWOULDBLOCK)
      throw DatabaseInUseError(databasePath + " is open for writing in " + holder +
                               "; it can be opened for review (read-only), or used here once "
                               "that program has closed it");
    throw StoreError(databasePath + ": cannot lock " + m_key + ": " + std::strerror(error));
  }
  sayWhoHolds(fd);
  registry()[m_key] = Held{fd, 1};
}

DatabaseLock::~DatabaseLock() {
  const std::lock_guard<std::mutex> guard(registryMutex());
  auto it = registry().find(m_key);
  if (it == registry().end() || --it->second.users > 0) return;
  // the file stays: removing it while another process waits to lock it would let two hold it
  ::flock(it->second.fd, LOCK_UN);
  ::close(it->second.fd);
  registry().erase(it);
}

}  // namespace acrl::store

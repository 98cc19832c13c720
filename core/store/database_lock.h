#pragma once

#include <string>

namespace acrl::store {

/// The one-writer lock of a study database: `FILE.lock` beside it, held with flock() by the
/// writing process, and saying who holds it (program, PID, host, since when). The kernel drops
/// the lock when its process ends, killed or not, so a lock is never stale; the file stays.
///
/// The lock belongs to the process: a second DatabaseLock on the same database in the same
/// process (the session's writer thread, the simulated runs' threads) shares it, and it is
/// released when the last one goes.
class DatabaseLock {
 public:
  /// Takes or shares the lock of `databasePath`, making its folder if needed. Throws
  /// DatabaseInUseError naming the holder when another process has it, ReadOnlyStoreError when
  /// the lock file cannot be made (a read-only folder or medium).
  explicit DatabaseLock(const std::string& databasePath);
  ~DatabaseLock();
  DatabaseLock(const DatabaseLock&) = delete;
  DatabaseLock& operator=(const DatabaseLock&) = delete;

  /// The name this process gives in its locks ("acrl-studio", "acrl-cli demo-study"); by
  /// default the program's file name.
  static void setProgramName(const std::string& name);

 private:
  std::string m_key;  // the lock file's absolute path
};

/// `databasePath` + ".lock".
std::string lockFilePath(const std::string& databasePath);

}  // namespace acrl::store

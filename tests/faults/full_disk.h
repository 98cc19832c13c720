#pragma once

// Starting a program under test on a full disk: the environment that preloads the fault layer
// (tests/faults/full_disk.cc) with `dir` full after `roomBytes` more bytes.

#include <QProcessEnvironment>
#include <QString>

namespace acrl::test {

inline QProcessEnvironment fullDiskEnvironment(const QString& dir, long long roomBytes = 0) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("LD_PRELOAD", ACRL_FULL_DISK_LIB);
  env.insert("ACRL_FULL_DISK_DIR", dir);
  env.insert("ACRL_FULL_DISK_AFTER_BYTES", QString::number(roomBytes));
  return env;
}

}  // namespace acrl::test

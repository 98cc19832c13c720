#pragma once

// One MyoScanner scan run to its end on the current thread's event loop; shared by the device
// suites.

#include <QString>
#include <QTest>
#include <vector>

#include "core/device/myo_scanner.h"

namespace acrl::test {

/// What a scan ended with.
struct ScanResult {
  bool ended = false;                          ///< false if it neither finished nor failed in time
  myo::MyoError error = myo::MyoError::kNone;  ///< kNone when it finished
  std::vector<myo::MyoDeviceInfo> devices;
};

/// Scans for `durationMs` (for `address` only, if given), waiting at most `waitMs`.
inline ScanResult runScan(int durationMs, int waitMs, const QString& address = {}) {
  myo::MyoScanner scanner;
  ScanResult r;
  QObject::connect(&scanner, &myo::MyoScanner::finished, [&] { r.ended = true; });
  QObject::connect(&scanner, &myo::MyoScanner::failed, [&](myo::MyoError e, const QString&) {
    r.error = e;
    r.ended = true;
  });
  scanner.start(durationMs, address);
  r.ended = QTest::qWaitFor([&] { return r.ended; }, waitMs);
  r.devices = scanner.devices();
  return r;
}

}  // namespace acrl::test

#pragma once

// Small helpers shared by the EMG suites.

#include <functional>
#include <string>

#include "core/emg/emg_calibration.h"
#include "core/emg/emg_recording.h"

namespace acrl::test {

/// A calibration with the mean weights and the given levels (counts) and dead zone.
inline EmgCalibration levels(double rest, double flex, double deadZone) {
  EmgCalibration c;
  c.rest = rest;
  c.flex = flex;
  c.deadZone = deadZone;
  return c;
}

/// The message of the EmgFileError that `parse` throws, or "" if it throws none.
inline std::string emgFileErrorOf(const std::function<void()>& parse) {
  try {
    parse();
  } catch (const EmgFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace acrl::test

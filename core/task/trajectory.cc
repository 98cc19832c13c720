#include "core/task/trajectory.h"

#include <cmath>

namespace acrl {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Cosine blend from `from` to `to`, u in [0, 1].
double cosineRamp(double from, double to, double u) {
  return from + (to - from) * (1.0 - std::cos(kPi * u)) / 2.0;
}

}  // namespace

const char* trajectoryKindName(TrajectoryKind kind) {
  switch (kind) {
    case TrajectoryKind::kMulti:
      return "multi";
    case TrajectoryKind::kFluid:
      return "fluid";
    case TrajectoryKind::kSetPoints:
      break;
  }
  return "setpoints";
}

bool parseTrajectoryKind(const std::string& name, TrajectoryKind& kind) {
  for (TrajectoryKind k :
       {TrajectoryKind::kSetPoints, TrajectoryKind::kMulti, TrajectoryKind::kFluid})
    if (name == trajectoryKindName(k)) {
      kind = k;
      return true;
    }
  return false;
}

double targetAngle(const TrajectoryConfig& c, std::int64_t step) {
  const int half = c.windowSteps / 2;
  const int k = windowPosition(c, step);
  if (k >= half) {
    if (k - half < c.rampSteps)
      return cosineRamp(c.lowRad, c.highRad, double(k - half) / c.rampSteps);
    return c.highRad;
  }
  const bool firstWindow = step < c.windowSteps;
  if (!firstWindow && k < c.rampSteps)
    return cosineRamp(c.highRad, c.lowRad, double(k) / c.rampSteps);
  return c.lowRad;
}

double idealEmg(const TrajectoryConfig& c, std::int64_t step) {
  if (step < 0) return 0.0;
  return windowPosition(c, step) >= c.windowSteps / 2 ? 1.0 : 0.0;
}

}  // namespace acrl

#include "core/task/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace acrl {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Cosine blend from `from` to `to`, u in [0, 1].
double cosineRamp(double from, double to, double u) {
  return from + (to - from) * (1.0 - std::cos(kPi * u)) / 2.0;
}

// The paper's two set points (docs/design.md section 3.1): unchanged since the first release,
// so that every default run gives the same numbers.
double setPointsTarget(const TrajectoryConfig& c, std::int64_t step) {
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

const std::vector<double>& multiSetPoints(const TrajectoryConfig& c) {
  if (c.setPoints.empty()) throw std::invalid_argument("trajectory multi: no setPoints");
  return c.setPoints;
}

// `multi`: half window i heads for setPoints[i mod n]; negative steps are the first one's.
double multiTarget(const TrajectoryConfig& c, std::int64_t step) {
  const std::vector<double>& points = multiSetPoints(c);
  const std::int64_t half = c.windowSteps / 2;
  const std::int64_t t = std::max<std::int64_t>(step, 0);
  const std::int64_t i = t / half, k = t % half;
  const auto n = static_cast<std::int64_t>(points.size());
  const double to = points[static_cast<std::size_t>(i % n)];
  if (i > 0 && k < c.rampSteps)
    return cosineRamp(points[static_cast<std::size_t>((i - 1) % n)], to, double(k) / c.rampSteps);
  return to;
}

// `fluid`: the raised cosine's place between lowRad (0) and highRad (1) at `step`.
double fluidPhase(const TrajectoryConfig& c, std::int64_t step) {
  const int k = windowPosition(c, std::max<std::int64_t>(step, 0));
  return (1.0 - std::cos(2.0 * kPi * k / c.windowSteps)) / 2.0;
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
  switch (c.kind) {
    case TrajectoryKind::kMulti:
      return multiTarget(c, step);
    case TrajectoryKind::kFluid:
      return c.lowRad + (c.highRad - c.lowRad) * fluidPhase(c, step);
    case TrajectoryKind::kSetPoints:
      break;
  }
  return setPointsTarget(c, step);
}

double idealEmg(const TrajectoryConfig& c, std::int64_t step) {
  switch (c.kind) {
    case TrajectoryKind::kMulti: {
      const std::vector<double>& points = multiSetPoints(c);
      const auto [lowest, highest] = std::minmax_element(points.begin(), points.end());
      if (*highest == *lowest) return 0.0;
      const std::int64_t i = std::max<std::int64_t>(step, 0) / (c.windowSteps / 2);
      const double to = points[static_cast<std::size_t>(i % std::int64_t(points.size()))];
      return (to - *lowest) / (*highest - *lowest);
    }
    case TrajectoryKind::kFluid:
      return fluidPhase(c, step);
    case TrajectoryKind::kSetPoints:
      break;
  }
  if (step < 0) return 0.0;
  return windowPosition(c, step) >= c.windowSteps / 2 ? 1.0 : 0.0;
}

bool targetMoving(const TrajectoryConfig& c, std::int64_t step) {
  if (step < 0) return false;
  const int half = c.windowSteps / 2;
  switch (c.kind) {
    case TrajectoryKind::kMulti:
      return step >= half && step % half < c.rampSteps;
    case TrajectoryKind::kFluid:
      return true;
    case TrajectoryKind::kSetPoints:
      break;
  }
  const int k = windowPosition(c, step);
  if (k >= half) return k - half < c.rampSteps;
  return step >= c.windowSteps && k < c.rampSteps;
}

bool setPointChange(const TrajectoryConfig& c, std::int64_t step) {
  if (step <= 0) return false;
  const int half = c.windowSteps / 2;
  switch (c.kind) {
    case TrajectoryKind::kMulti:
    case TrajectoryKind::kSetPoints:
      return step % half == 0;  // for setpoints: k = h, or k = 0 after the first window
    case TrajectoryKind::kFluid:
      break;
  }
  return false;
}

std::int64_t trajectoryPeriod(const TrajectoryConfig& c) {
  if (c.kind == TrajectoryKind::kMulti)
    return static_cast<std::int64_t>(c.setPoints.size()) * (c.windowSteps / 2);
  return c.windowSteps;
}

}  // namespace acrl

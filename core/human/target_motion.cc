#include "core/human/target_motion.h"

namespace acrl::human {

bool targetMoving(const TrajectoryConfig& trajectory, std::int64_t step) {
  return step > 0 && targetAngle(trajectory, step) != targetAngle(trajectory, step - 1);
}

}  // namespace acrl::human

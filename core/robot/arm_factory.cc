#include "core/robot/arm_factory.h"

#include <algorithm>
#include <cmath>

#include "core/io/number_format.h"
#include "core/robot/kinematic_arm.h"
#include "core/robot/simbody_arm.h"

namespace acrl {

ArmModel robotModel(const ArmSpec& spec) {
  ArmModel model;
  try {
    model = spec.modelFile.empty() ? ArmModel::nao() : ArmModel::load(spec.modelFile);
  } catch (const ArmModelError& e) {
    throw ArmSpecError(std::string("robot model: ") + e.what());
  }
  const ArmSideModel& left = model.left;
  const double lower = left.flexionFromRoll(left.elbowLowerRad);
  const double upper = left.flexionFromRoll(left.elbowUpperRad);
  const double lo = std::min(lower, upper), hi = std::max(lower, upper);
  if (std::abs(lo - spec.flexionMinRad) > 1e-9 || std::abs(hi - spec.flexionMaxRad) > 1e-9)
    throw ArmSpecError("robot model: the left elbow's flexion range [" + formatDouble(lo) + ", " +
                       formatDouble(hi) + "] rad differs from jointMinRad/jointMaxRad [" +
                       formatDouble(spec.flexionMinRad) + ", " + formatDouble(spec.flexionMaxRad) +
                       "]; set them to match");
  return model;
}

std::unique_ptr<Arm> makeArm(const ArmSpec& spec) {
  if (spec.kind == "kinematic") return std::make_unique<KinematicArm>();
  if (spec.kind == "simbody") {
    SimbodyArmConfig config;
    config.stepSeconds = spec.stepSeconds;
    return std::make_unique<SimbodyArm>(robotModel(spec), config);
  }
  throw ArmSpecError("unknown arm \"" + spec.kind + "\"");
}

}  // namespace acrl

#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "core/robot/arm.h"
#include "core/robot/arm_model.h"

namespace acrl {

/// The arm a run drives, as its parameters name it (docs/design.md, "The code's shape").
struct ArmSpec {
  std::string kind = "kinematic";  ///< "kinematic" (an ideal servo) or "simbody" (physics)
  std::string modelFile;           ///< the simbody arm's robot model file; empty: built-in Nao
  double stepSeconds = 0.03;       ///< the control period the simbody arm steps by
  /// The task's joint range: the servo clamps to the model's limits, the task to its own, so
  /// the model's left elbow must span exactly this flexion range.
  double flexionMinRad = 0.0;
  double flexionMaxRad = 0.0;
};

/// An arm that cannot be built: an unknown kind, or a robot model that cannot be used.
class ArmSpecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The robot model of the spec's simbody arm, loaded and checked against its joint range.
/// Throws ArmSpecError "robot model: ...".
ArmModel robotModel(const ArmSpec& spec);

/// THE arm factory: the only code that builds a SimbodyArm, so only what builds an arm links
/// Simbody. Throws ArmSpecError for an unknown kind, or a model robotModel() refuses.
std::unique_ptr<Arm> makeArm(const ArmSpec& spec);

}  // namespace acrl

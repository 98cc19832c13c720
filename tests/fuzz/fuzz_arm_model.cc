// libFuzzer target for the robot model file reader (ArmModel::parse, models/*.json).
//
// Besides the sanitizers' checks: a model that was read holds only values its validation
// promises (ArmModel::load's contract): positive masses, lengths and limits, ordered limits.
#include <cmath>

#include "core/robot/arm_model.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using acrl::fuzz::require;

void checkSide(const acrl::ArmSideModel& side) {
  require(side.forearm.massKg > 0.0 && side.hand.massKg > 0.0);
  require(side.upperArmLengthM > 0.0 && side.lowerArmLengthM > 0.0);
  require(side.elbowLowerRad < side.elbowUpperRad);
  require(side.torqueLimitNm > 0.0 && side.speedLimitRadPerS > 0.0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  acrl::ArmModel model;
  if (acrl::fuzz::accepts(
          [&] { model = acrl::ArmModel::parse(acrl::fuzz::text(data, size), "fuzz.json"); })) {
    checkSide(model.left);
    checkSide(model.right);
  }
  return 0;
}

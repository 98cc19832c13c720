#include "core/emg/emg_calibration.h"

#include <gtest/gtest.h>

#include "tests/emg/emg_test_support.h"

namespace acrl {
namespace {

using test::levels;

TEST(EmgCalibration, DefaultReducesToTheChannelMean) {
  const EmgCalibration c;
  EXPECT_DOUBLE_EQ(c.reduce({1, 2, 3, 4, 5, 6, 7, 8}), 4.5);
}

TEST(EmgCalibration, ReduceIsTheWeightedSum) {
  EmgCalibration c;
  c.weights = {0, 0.75, 0, 0, 0.25, 0, 0, 0};
  EXPECT_DOUBLE_EQ(c.reduce({9, 4, 9, 9, 8, 9, 9, 9}), 0.75 * 4 + 0.25 * 8);
}

TEST(EmgCalibration, NormaliseMapsRestToZeroAndFlexToOne) {
  const EmgCalibration c = levels(2.0, 12.0, 0.0);
  EXPECT_DOUBLE_EQ(c.normalise(2.0), 0.0);
  EXPECT_DOUBLE_EQ(c.normalise(7.0), 0.5);
  EXPECT_DOUBLE_EQ(c.normalise(12.0), 1.0);
}

TEST(EmgCalibration, NormaliseClipsOutsideTheRange) {
  const EmgCalibration c = levels(2.0, 12.0, 0.0);
  EXPECT_DOUBLE_EQ(c.normalise(-5.0), 0.0);
  EXPECT_DOUBLE_EQ(c.normalise(40.0), 1.0);
}

TEST(EmgCalibration, DeadZoneReadsSmallValuesAsRestAndStaysContinuous) {
  const EmgCalibration c = levels(0.0, 10.0, 0.2);
  EXPECT_DOUBLE_EQ(c.normalise(1.0), 0.0);  // u = 0.1 inside the dead zone
  EXPECT_DOUBLE_EQ(c.normalise(2.0), 0.0);  // u = 0.2 at its edge
  EXPECT_DOUBLE_EQ(c.normalise(6.0), 0.5);  // (0.6 - 0.2) / 0.8
  EXPECT_DOUBLE_EQ(c.normalise(10.0), 1.0);
}

TEST(EmgCalibration, JsonRoundTrip) {
  EmgCalibration c = levels(1.25, 17.5, 0.05);
  c.weights = {0.5, 0.1, 0.1, 0.1, 0.1, 0.1, 0, 0};
  c.method = "contrast";
  c.derivedFrom = "labels";
  c.restSamples = 860;
  c.flexSamples = 860;
  c.separation = 6.25;
  const EmgCalibration back = EmgCalibration::fromJson(parseJson(c.toJson().dump()));
  EXPECT_EQ(back.weights, c.weights);
  EXPECT_EQ(back.rest, 1.25);
  EXPECT_EQ(back.flex, 17.5);
  EXPECT_EQ(back.deadZone, 0.05);
  EXPECT_EQ(back.method, "contrast");
  EXPECT_EQ(back.derivedFrom, "labels");
  EXPECT_EQ(back.restSamples, 860);
  EXPECT_EQ(back.flexSamples, 860);
  EXPECT_EQ(back.separation, 6.25);
}

TEST(EmgCalibration, FromJsonReadsACalibrationStoredWithoutSeparation) {
  // runs recorded before the separation was measured
  JsonValue::Object o = levels(1.0, 9.0, 0.0).toJson().asObject();
  o.erase("separation");
  EXPECT_EQ(EmgCalibration::fromJson(JsonValue(o)).separation, 0.0);
}

TEST(EmgCalibration, FromJsonRejectsFlexNotAboveRest) {
  JsonValue json = levels(5.0, 5.0, 0.0).toJson();
  EXPECT_THROW(EmgCalibration::fromJson(json), EmgCalibrationError);
}

TEST(EmgCalibration, FromJsonRejectsMissingField) {
  JsonValue json = EmgCalibration{}.toJson();
  JsonValue::Object o = json.asObject();
  o.erase("rest");
  EXPECT_THROW(EmgCalibration::fromJson(JsonValue(o)), EmgCalibrationError);
}

TEST(EmgReductionNames, RoundTrip) {
  for (const EmgReduction r :
       {EmgReduction::kContrast, EmgReduction::kPrincipal, EmgReduction::kMean})
    EXPECT_EQ(parseEmgReduction(emgReductionName(r)), r);
  EXPECT_FALSE(parseEmgReduction("pca"));
}

}  // namespace
}  // namespace acrl

// The grid of a sweep (--grid), and the plan's numbered tasks.
#include <gtest/gtest.h>

#include <cmath>

#include "core/human/population.h"
#include "core/io/json.h"
#include "core/io/number_format.h"
#include "core/sweep/sweep_grid.h"
#include "core/sweep/sweep_plan.h"

namespace acrl {
namespace {

std::vector<double> numbers(const GridAxis& axis) {
  std::vector<double> out;
  for (const std::string& v : axis.values) out.push_back(parseDouble(v).value());
  return out;
}

std::string messageOf(const std::string& spec) {
  try {
    parseGridAxis(spec, Parameters());
  } catch (const SweepError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SweepGrid, AListIsTakenAsItIs) {
  const GridAxis axis = parseGridAxis("smear=0.01,0.1,0.5", Parameters());
  EXPECT_EQ(axis.key, "smear");
  EXPECT_EQ(axis.values, (std::vector<std::string>{"0.01", "0.1", "0.5"}));
}

TEST(SweepGrid, LinearSpacingIncludesBothEnds) {
  // 0.02 + (0.1 - 0.02) * i / 4 for i = 0..4
  const std::vector<double> v = numbers(parseGridAxis("thresholdRad=lin:0.02:0.1:5", Parameters()));
  ASSERT_EQ(v.size(), 5u);
  const double expected[] = {0.02, 0.04, 0.06, 0.08, 0.1};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(v[i], expected[i], 1e-15) << i;
  EXPECT_EQ(v.front(), 0.02);
  EXPECT_EQ(v.back(), 0.1);
}

TEST(SweepGrid, LogSpacingIsEvenInLog10) {
  const std::vector<double> v = numbers(parseGridAxis("smear=log:0.001:1:4", Parameters()));
  ASSERT_EQ(v.size(), 4u);
  const double expected[] = {0.001, 0.01, 0.1, 1.0};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(v[i], expected[i], expected[i] * 1e-12) << i;
  // one value: A alone
  EXPECT_EQ(parseGridAxis("smear=lin:0.3:0.9:1", Parameters()).values,
            std::vector<std::string>{"0.3"});
}

TEST(SweepGrid, BadKeysValuesAndSpacingsAreRefusedByName) {
  EXPECT_NE(messageOf("noSuchKey=1,2").find("noSuchKey"), std::string::npos);
  EXPECT_NE(messageOf("smear=abc").find("smear"), std::string::npos);
  const std::string range = messageOf("smear=0.5,2");
  EXPECT_NE(range.find("invalid parameter smear"), std::string::npos) << range;
  EXPECT_NE(messageOf("smear=lin:0:1:0").find("N >= 1"), std::string::npos);
  EXPECT_NE(messageOf("smear=log:0:1:3").find("A, B > 0"), std::string::npos);
  EXPECT_NE(messageOf("smear=0.1,,0.2").find("empty value"), std::string::npos);
  EXPECT_NE(messageOf("smear=0.1,0.1").find("twice"), std::string::npos);
  EXPECT_NE(messageOf("smear").find("KEY=V1,V2"), std::string::npos);
}

SweepPlan smallPlan() {
  return makeSweepPlan(Parameters(),
                       {parseGridAxis("smear=0.1,0.5", Parameters()),
                        parseGridAxis("thresholdRad=0.03,0.05,0.08", Parameters())},
                       {"simC", "simCF"}, 2, 7, false);
}

TEST(SweepPlan, TasksAreNumberedPointThenConditionThenRun) {
  const SweepPlan plan = smallPlan();
  EXPECT_EQ(plan.pointCount(), 6);
  ASSERT_EQ(plan.tasks.size(), 24u);  // 2 x 3 points x 2 conditions x 2 runs
  for (const SweepTask& t : plan.tasks) {
    const int c = t.condition == "simC" ? 0 : 1;
    EXPECT_EQ(t.number, ((t.point - 1) * 2 + c) * 2 + t.run + 1);
    EXPECT_EQ(t.seed, 7u + static_cast<unsigned>(t.run));
  }
  // the first key varies slowest: point 2 is smear 0.1, thresholdRad 0.05; point 4 smear 0.5
  EXPECT_EQ(plan.tasks[4].point, 2);
  EXPECT_EQ(plan.tasks[4].values.at("smear"), "0.1");
  EXPECT_EQ(plan.tasks[4].values.at("thresholdRad"), "0.05");
  EXPECT_EQ(plan.tasks[12].point, 4);
  EXPECT_EQ(plan.tasks[12].values.at("smear"), "0.5");
  EXPECT_EQ(plan.tasks[12].values.at("thresholdRad"), "0.03");
  EXPECT_EQ(plan.tasks[23].condition, "simCF");
  EXPECT_EQ(plan.parametersOf(plan.tasks[23]).feedback.smear, 0.5);
  EXPECT_EQ(plan.parametersOf(plan.tasks[23]).task.reward.thresholdRad, 0.08);
}

TEST(SweepPlan, ItsJsonReadsBackTheSame) {
  const SweepPlan plan = smallPlan();
  const SweepPlan back = sweepPlanFromJson(parseJson(sweepPlanJson(plan).dump(1)), "plan.json");
  EXPECT_EQ(back.base, plan.base);
  EXPECT_EQ(back.conditions, plan.conditions);
  EXPECT_EQ(back.runs, 2);
  EXPECT_EQ(back.seed, 7u);
  ASSERT_EQ(back.tasks.size(), plan.tasks.size());
  for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
    EXPECT_EQ(back.tasks[i].values, plan.tasks[i].values);
    EXPECT_EQ(back.tasks[i].seed, plan.tasks[i].seed);
    EXPECT_EQ(back.tasks[i].condition, plan.tasks[i].condition);
  }
}

TEST(SweepPlan, ParticipantConditionsRepeatedKeysAndNoRunsAreRefused) {
  const GridAxis smear = parseGridAxis("smear=0.1,0.5", Parameters());
  EXPECT_THROW(makeSweepPlan(Parameters(), {smear}, {"CF"}, 1, 1, false), SweepError);
  EXPECT_THROW(makeSweepPlan(Parameters(), {smear, smear}, {"simC"}, 1, 1, false), SweepError);
  EXPECT_THROW(makeSweepPlan(Parameters(), {smear}, {"simC"}, 0, 1, false), SweepError);
  EXPECT_THROW(parseSweepConditions("simC,nope"), SweepError);
  EXPECT_THROW(parseSweepConditions("simC,simC"), SweepError);
  EXPECT_EQ(parseSweepConditions("simCF,simC"), (std::vector<std::string>{"simCF", "simC"}));
}

TEST(SweepPlan, APopulationIsAGridKeyThatLetsParticipantsTakePart) {
  const Parameters base;
  const GridAxis population = parseGridAxis("population=paper2017,even", base);
  EXPECT_EQ(population.values, (std::vector<std::string>{"paper2017", "even"}));
  EXPECT_THROW(parseGridAxis("population=nosuch", base), SweepError);
  Parameters p = base;
  applyGridValue(p, "population", "even");  // not a run parameter: the parameters stay
  EXPECT_EQ(p.toJson().dump(0), base.toJson().dump(0));

  const SweepPlan plan = makeSweepPlan(base, {population}, {"C", "F"}, 2, 3, false);
  EXPECT_EQ(plan.tasks.size(), 8u);
  ASSERT_EQ(plan.populations.size(), 2u);
  EXPECT_EQ(plan.populations.at("even"), human::loadPopulation("even"));
  // plan.json carries the populations themselves, so that every node draws the same people
  const SweepPlan back = sweepPlanFromJson(parseJson(sweepPlanJson(plan).dump(1)), "plan.json");
  EXPECT_EQ(back.populations.at("paper2017"), human::loadPopulation("paper2017"));
  EXPECT_EQ(back.parametersOf(back.tasks[5]).toJson().dump(0), base.toJson().dump(0));
  JsonValue lacking = sweepPlanJson(plan);
  lacking["populations"] = JsonValue::object();
  EXPECT_THROW(sweepPlanFromJson(lacking, "plan.json"), SweepError);
  // run r of every condition is the same participant: the r-th drawn with the plan's seed
  const auto drawn = sweepParticipants(plan);
  ASSERT_EQ(drawn.at("paper2017").size(), 2u);
  EXPECT_EQ(
      drawn.at("paper2017")[1].human.control.delayMeanSteps,
      human::drawParticipants(human::loadPopulation("paper2017"), 2, 3)[1].control.delayMeanSteps);
}

}  // namespace
}  // namespace acrl

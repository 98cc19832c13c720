// Counterbalancing of the human conditions, and the participants' pseudonymous codes.
#include "core/study/randomizer.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/study/participant_code.h"

namespace acrl {
namespace {

std::vector<int> enrol(std::uint64_t seed, int participants) {
  ConditionRandomizer r(seed);
  std::vector<int> orders;
  for (int i = 0; i < participants; ++i) orders.push_back(r.assign(i));
  return orders;
}

TEST(ConditionOrders, AreTheSixPermutationsOfTheHumanConditions) {
  std::set<std::string> seen;
  for (const ConditionOrder& o : conditionOrders()) {
    const std::set<std::string> conditions(o.begin(), o.end());
    EXPECT_EQ(conditions, (std::set<std::string>{"C", "CF", "F"}));
    seen.insert(std::string(o[0]) + "," + o[1] + "," + o[2]);
  }
  EXPECT_EQ(seen.size(), 6u);
  EXPECT_EQ(conditionOrderText(3), "CF, F, C");
}

TEST(ConditionOrders, ArePrintedForPeopleWithTheConditionsLabels) {
  EXPECT_EQ(conditionOrderLabels(0), "C, C+F, F");
  EXPECT_EQ(conditionOrderLabels(3), "C+F, F, C");
  EXPECT_EQ(conditionOrderLabels(5), "F, C+F, C");
}

TEST(ConditionRandomizer, SixThousandParticipantsUseEachOrderAThousandTimes) {
  const std::vector<int> orders = enrol(2017, 6000);
  std::map<int, int> perOrder;
  std::map<std::pair<std::string, int>, int> perPosition;  // (condition, position) -> count
  for (int order : orders) {
    ++perOrder[order];
    for (int pos = 0; pos < 3; ++pos) ++perPosition[{conditionOrders()[order][pos], pos}];
  }
  ASSERT_EQ(perOrder.size(), 6u);
  for (const auto& [order, n] : perOrder) EXPECT_EQ(n, 1000) << order;
  ASSERT_EQ(perPosition.size(), 9u);
  for (const auto& [key, n] : perPosition) EXPECT_EQ(n, 2000) << key.first << " at " << key.second;
}

TEST(ConditionRandomizer, EveryBlockOfSixUsesEveryOrderOnce) {
  const std::vector<int> orders = enrol(7, 60);
  for (int block = 0; block < 10; ++block) {
    const std::set<int> used(orders.begin() + 6 * block, orders.begin() + 6 * block + 6);
    EXPECT_EQ(used.size(), 6u) << block;
  }
}

TEST(ConditionRandomizer, TheSameSeedGivesTheSameSequenceAndAnotherADifferentOne) {
  EXPECT_EQ(enrol(42, 600), enrol(42, 600));
  EXPECT_NE(enrol(42, 600), enrol(43, 600));
}

TEST(ConditionRandomizer, AnAbortedParticipantsSlotIsGivenBack) {
  ConditionRandomizer r(5);
  std::vector<int> first;
  for (int i = 0; i < 5; ++i) first.push_back(r.assign(i));
  r.release(first[2]);  // participant 2 aborted: two orders are now unused
  const int next = r.assign(5);
  const int after = r.assign(6);
  const std::set<int> all = {first[0], first[1], first[3], first[4], next, after};
  EXPECT_EQ(all.size(), 6u);
  EXPECT_THROW(ConditionRandomizer(1).release(0), std::invalid_argument);
}

TEST(ConditionRandomizer, UsageRebuiltFromTheDatabaseContinuesTheBalance) {
  ConditionRandomizer r(9);
  r.setUsage({3, 3, 2, 3, 3, 3});
  EXPECT_EQ(r.assign(17), 2);
}

TEST(ParticipantCode, HasTheDocumentedFormAndIsReproducible) {
  const std::string code = participantCode(2017, 0);
  EXPECT_TRUE(isParticipantCode(code)) << code;
  EXPECT_EQ(code.size(), 6u);
  EXPECT_EQ(code, participantCode(2017, 0));
  EXPECT_NE(code, participantCode(2017, 0, 1));
  EXPECT_FALSE(isParticipantCode("P-ABCD"));  // vowels and look-alikes are never used
  EXPECT_FALSE(isParticipantCode("P-7KX"));
  EXPECT_FALSE(isParticipantCode("Q-7KXR"));
}

TEST(ParticipantCode, NeverUsesVowelsOrLookAlikes) {
  for (int i = 0; i < 2000; ++i) {
    const std::string code = participantCode(11, i);
    ASSERT_TRUE(isParticipantCode(code)) << code;
    EXPECT_EQ(code.find_first_of("AEIOUL01258BSZ", 2), std::string::npos) << code;
  }
}

}  // namespace
}  // namespace acrl

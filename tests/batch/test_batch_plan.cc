// Shard::parse and planBatch: seeds and the partition of a sweep into shards.
#include "core/batch/batch_plan.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/study/conditions.h"

namespace acrl {
namespace {

std::vector<const Condition*> simConditions() {
  return {findCondition("simC"), findCondition("simCF")};
}

TEST(Shard, ParseAcceptsIndexOverCount) {
  const auto shard = Shard::parse("1/4");
  ASSERT_TRUE(shard);
  EXPECT_EQ(shard->index, 1);
  EXPECT_EQ(shard->count, 4);
}

TEST(Shard, ParseAcceptsLastShard) {
  const auto shard = Shard::parse("4/4");
  ASSERT_TRUE(shard);
  EXPECT_EQ(shard->index, 4);
  EXPECT_EQ(shard->count, 4);
}

TEST(Shard, ParseRejectsIndexZero) { EXPECT_FALSE(Shard::parse("0/4")); }

TEST(Shard, ParseRejectsIndexAboveCount) { EXPECT_FALSE(Shard::parse("5/4")); }

TEST(Shard, ParseRejectsNonNumbers) {
  EXPECT_FALSE(Shard::parse("a/b"));
  EXPECT_FALSE(Shard::parse("1/b"));
  EXPECT_FALSE(Shard::parse("1/4x"));
}

TEST(Shard, ParseRejectsMissingSlash) { EXPECT_FALSE(Shard::parse("3")); }

TEST(Shard, ParseRejectsEmptyParts) {
  EXPECT_FALSE(Shard::parse(""));
  EXPECT_FALSE(Shard::parse("/4"));
  EXPECT_FALSE(Shard::parse("1/"));
}

TEST(Shard, ParseRejectsZeroAndNegativeCounts) {
  EXPECT_FALSE(Shard::parse("1/0"));
  EXPECT_FALSE(Shard::parse("-1/4"));
  EXPECT_FALSE(Shard::parse("1/-4"));
}

TEST(Shard, ToStringParsesBack) {
  const Shard shard{3, 7};
  EXPECT_EQ(shard.toString(), "3/7");
  const auto back = Shard::parse(shard.toString());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->index, 3);
  EXPECT_EQ(back->count, 7);
}

TEST(Shard, DefaultIsTheWholeSweep) {
  EXPECT_TRUE(Shard{}.whole());
  EXPECT_FALSE((Shard{1, 2}.whole()));
}

TEST(PlanBatch, WholePlanHasEveryConditionAndRun) {
  const auto tasks = planBatch(simConditions(), 4, 100, Shard{});
  ASSERT_EQ(tasks.size(), 8u);
  std::set<std::pair<std::string, int>> seen;
  for (const BatchTask& t : tasks) seen.insert({std::string(t.condition->code), t.run});
  std::set<std::pair<std::string, int>> expected;
  for (const char* code : {"simC", "simCF"})
    for (int r = 0; r < 4; ++r) expected.insert({code, r});
  EXPECT_EQ(seen, expected);
}

TEST(PlanBatch, SeedIsBasePlusRun) {
  for (const BatchTask& t : planBatch(simConditions(), 5, 100, Shard{}))
    EXPECT_EQ(t.seed, 100u + static_cast<std::uint64_t>(t.run));
}

TEST(PlanBatch, EveryConditionGetsTheSameSeeds) {
  std::set<std::uint64_t> simC, simCF;
  for (const BatchTask& t : planBatch(simConditions(), 3, 7, Shard{}))
    (t.condition->code == "simC" ? simC : simCF).insert(t.seed);
  EXPECT_EQ(simC, (std::set<std::uint64_t>{7, 8, 9}));
  EXPECT_EQ(simCF, simC);
}

TEST(PlanBatch, ShardsPartitionThePlanExactlyOnce) {
  const int runs = 7;
  const auto whole = planBatch(simConditions(), runs, 1, Shard{});
  std::multiset<std::pair<std::string, std::uint64_t>> wholeSet;
  for (const BatchTask& t : whole) wholeSet.insert({std::string(t.condition->code), t.seed});

  for (int count = 1; count <= 9; ++count) {
    std::multiset<std::pair<std::string, std::uint64_t>> united;
    for (int index = 1; index <= count; ++index)
      for (const BatchTask& t : planBatch(simConditions(), runs, 1, Shard{index, count}))
        united.insert({std::string(t.condition->code), t.seed});
    // a multiset equal to the whole plan's: nothing missing and nothing twice
    EXPECT_EQ(united, wholeSet) << "count " << count;
  }
}

TEST(PlanBatch, ShardHoldsRunsCongruentToItsIndex) {
  // run r belongs to shard (r mod count) + 1
  for (const BatchTask& t : planBatch(simConditions(), 10, 1, Shard{2, 3}))
    EXPECT_EQ(t.run % 3, 1) << t.run;
  EXPECT_EQ(planBatch(simConditions(), 10, 1, Shard{2, 3}).size(), 2u * 3u);  // runs 1, 4, 7
}

TEST(PlanBatch, ShardBeyondTheRunCountIsEmpty) {
  EXPECT_TRUE(planBatch(simConditions(), 2, 1, Shard{3, 3}).empty());
}

TEST(PlanBatch, KeepsTheGivenConditionOrder) {
  const std::vector<const Condition*> order = {findCondition("simCF"), findCondition("simC")};
  const auto tasks = planBatch(order, 2, 1, Shard{});
  ASSERT_EQ(tasks.size(), 4u);
  EXPECT_EQ(tasks[0].condition->code, "simCF");
  EXPECT_EQ(tasks[3].condition->code, "simC");
}

}  // namespace
}  // namespace acrl

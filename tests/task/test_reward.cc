#include "core/task/reward.h"

#include <gtest/gtest.h>

namespace acrl {
namespace {

TEST(Reward, InsideTheBandIsOneWhateverThePunishment) {
  RewardConfig proportional;
  RewardConfig constant;
  constant.punishment = Punishment::kConstant;
  for (const RewardConfig& c : {proportional, constant}) {
    EXPECT_EQ(mdpReward(c, 0.0), 1.0);
    EXPECT_EQ(mdpReward(c, -0.049), 1.0);
  }
}

TEST(Reward, ProportionalPunishmentIsMinusTheError) {
  const RewardConfig c;                  // the paper's
  EXPECT_EQ(mdpReward(c, 0.05), -0.05);  // the band is open: |error| < threshold
  EXPECT_EQ(mdpReward(c, -0.3), -0.3);
}

// The earlier work's harder task: the same punishment however far off the arm is.
TEST(Reward, ConstantPunishmentIsTheSameAtEveryErrorOutsideTheBand) {
  RewardConfig c;
  c.punishment = Punishment::kConstant;
  c.constantPunishment = 0.5;
  EXPECT_EQ(mdpReward(c, 0.05), -0.5);
  EXPECT_EQ(mdpReward(c, 0.3), -0.5);
  EXPECT_EQ(mdpReward(c, -1.2), -0.5);
}

TEST(Reward, PunishmentNamesReadBack) {
  Punishment p = Punishment::kConstant;
  ASSERT_TRUE(parsePunishment("proportional", p));
  EXPECT_EQ(p, Punishment::kProportional);
  ASSERT_TRUE(parsePunishment(punishmentName(Punishment::kConstant), p));
  EXPECT_EQ(p, Punishment::kConstant);
  EXPECT_FALSE(parsePunishment("Constant", p));
  EXPECT_FALSE(parsePunishment("", p));
}

}  // namespace
}  // namespace acrl

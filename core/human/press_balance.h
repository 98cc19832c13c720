#pragma once

namespace acrl::human {

/// Which button a press is (docs/design.md section 3.8, The human model): the participant's
/// favoured one (REWARD for rewardBias > 0, PUNISH for < 0) when `biased` (drawn with chance
/// |rewardBias|), else the deserved one when `correct` (drawn with chance accuracy) and the
/// opposite otherwise. True for REWARD.
bool pressIsReward(bool deserved, bool correct, bool biased, double rewardBias);

}  // namespace acrl::human

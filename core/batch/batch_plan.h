#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/study/conditions.h"

namespace acrl {

/// A slice of a sweep: shard `index` of `count` (1-based), for a cluster job array.
struct Shard {
  int index = 1;
  int count = 1;

  /// Reads "i/n" with 1 <= i <= n; nullopt otherwise.
  static std::optional<Shard> parse(const std::string& text);
  std::string toString() const;
  bool whole() const { return count == 1; }
};

/// One run of a batch: condition, run number within the condition, and its seed.
struct BatchTask {
  const Condition* condition = nullptr;
  int run = 0;             ///< 0-based run number within the condition
  std::uint64_t seed = 0;  ///< baseSeed + run: every condition sees the same seeds (paired)
};

/// The runs of a sweep that fall in `shard`: run r belongs to shard (r mod count) + 1, for every
/// condition alike, so the shards of one sweep together hold each run exactly once.
std::vector<BatchTask> planBatch(const std::vector<const Condition*>& conditions, int runs,
                                 std::uint64_t baseSeed, const Shard& shard);

}  // namespace acrl

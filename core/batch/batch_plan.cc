#include "core/batch/batch_plan.h"

#include "core/io/number_format.h"

namespace acrl {

std::optional<Shard> Shard::parse(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const auto i = parseInt(std::string_view(text).substr(0, slash));
  const auto n = parseInt(std::string_view(text).substr(slash + 1));
  if (!i || !n || *n < 1 || *n > 1000000 || *i < 1 || *i > *n) return std::nullopt;
  return Shard{static_cast<int>(*i), static_cast<int>(*n)};
}

std::string Shard::toString() const { return std::to_string(index) + "/" + std::to_string(count); }

std::vector<BatchTask> planBatch(const std::vector<const Condition*>& conditions, int runs,
                                 std::uint64_t baseSeed, const Shard& shard) {
  std::vector<BatchTask> tasks;
  for (const Condition* c : conditions)
    for (int r = 0; r < runs; ++r)
      if (r % shard.count == shard.index - 1)
        tasks.push_back({c, r, baseSeed + static_cast<std::uint64_t>(r)});
  return tasks;
}

}  // namespace acrl

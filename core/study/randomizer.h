#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace acrl {

/// One order of the three human conditions, as condition codes ("C", "CF", "F").
using ConditionOrder = std::array<const char*, 3>;

/// The six orders of C, C+F and F, in a fixed sequence; an order is stored by its index.
const std::array<ConditionOrder, 6>& conditionOrders();

/// "C, CF, F" for an order index: the condition codes, as the CSV export writes them.
std::string conditionOrderText(int order);
/// "C, C+F, F" for an order index: the conditions' labels, for people to read.
std::string conditionOrderLabels(int order);

/// Counterbalances the human conditions across a study's participants over all six orders.
/// Each new participant gets one of the orders used the fewest times so far; a tie is broken
/// by a generator seeded from the study seed and the participant's index, so the whole
/// sequence follows from the study seed. An aborted participant's slot is given back with
/// release(). The counts can be rebuilt from the study database with setUsage().
///
/// Not thread-safe.
class ConditionRandomizer {
 public:
  explicit ConditionRandomizer(std::uint64_t studySeed) : m_seed(studySeed) {}

  /// The order (0..5) for the participant with enrolment index `participantIndex` (0, 1, ...);
  /// counts it as used.
  int assign(std::int64_t participantIndex);
  /// Gives an aborted participant's order back. Throws std::invalid_argument for an order
  /// that is not in use.
  void release(int order);

  const std::array<std::int64_t, 6>& usage() const { return m_usage; }
  void setUsage(const std::array<std::int64_t, 6>& usage) { m_usage = usage; }

 private:
  std::uint64_t m_seed;
  std::array<std::int64_t, 6> m_usage{};
};

}  // namespace acrl

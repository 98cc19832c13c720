#include "core/store/run_status.h"

#include <array>
#include <utility>

namespace acrl::store {
namespace {

constexpr std::array<std::pair<RunStatus, const char*>, 6> kStatusNames = {{
    {RunStatus::kPlanned, "planned"},
    {RunStatus::kRunning, "running"},
    {RunStatus::kComplete, "complete"},
    {RunStatus::kAborted, "aborted"},
    {RunStatus::kInterrupted, "interrupted"},
    {RunStatus::kDiverged, "diverged"},
}};

constexpr std::array<std::pair<RunKind, const char*>, 3> kKindNames = {{
    {RunKind::kSession, "session"},
    {RunKind::kPractice, "practice"},
    {RunKind::kSimulated, "simulated"},
}};

template <typename E, std::size_t N>
const char* nameOf(const std::array<std::pair<E, const char*>, N>& names, E value) {
  for (const auto& [e, name] : names)
    if (e == value) return name;
  return "?";
}

template <typename E, std::size_t N>
std::optional<E> valueOf(const std::array<std::pair<E, const char*>, N>& names,
                         const std::string& name) {
  for (const auto& [e, n] : names)
    if (name == n) return e;
  return std::nullopt;
}

}  // namespace

const char* runStatusName(RunStatus status) { return nameOf(kStatusNames, status); }
const char* runKindName(RunKind kind) { return nameOf(kKindNames, kind); }
std::optional<RunStatus> runStatusFromName(const std::string& name) {
  return valueOf(kStatusNames, name);
}
std::optional<RunKind> runKindFromName(const std::string& name) {
  return valueOf(kKindNames, name);
}

}  // namespace acrl::store

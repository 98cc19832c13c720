#include "core/analysis/reaction_delay.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace acrl::analysis {
namespace {

// A stretch of consecutive steps of one ideal EMG value: records [begin, end).
struct Plateau {
  std::size_t begin = 0;
  std::size_t end = 0;
  double level = 0.0;
  std::size_t length() const { return end - begin; }
  std::size_t middle() const { return begin + length() / 2; }
};

std::vector<Plateau> plateaus(const std::vector<StepRecord>& records) {
  std::vector<Plateau> found;
  std::size_t begin = 0;
  for (std::size_t i = 1; i <= records.size(); ++i) {
    const bool ends = i == records.size() || records[i].idealEmg != records[begin].idealEmg ||
                      records[i].step != records[i - 1].step + 1;
    if (!ends) continue;
    if (i - begin >= static_cast<std::size_t>(kMinPlateauSteps))
      found.push_back({begin, i, records[begin].idealEmg});
    begin = i;
  }
  return found;
}

double medianSignal(const std::vector<StepRecord>& records, std::size_t begin, std::size_t end) {
  std::vector<double> v;
  v.reserve(end - begin);
  for (std::size_t i = begin; i < end; ++i) v.push_back(records[i].emg);
  const std::size_t half = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(half), v.end());
  const double upper = v[half];
  if (v.size() % 2 == 1) return upper;
  return (*std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(half)) + upper) /
         2.0;
}

// The response to the change from plateau a to plateau b, if it is usable.
std::optional<ChangeResponse> respond(const std::vector<StepRecord>& records, const Plateau& a,
                                      const Plateau& b) {
  // the ramp between the plateaus, if any, must be consecutive steps too
  if (records[b.begin].step - records[a.end - 1].step !=
      static_cast<std::int64_t>(b.begin - (a.end - 1)))
    return std::nullopt;
  const double up = b.level > a.level ? 1.0 : -1.0;
  const double idealMid = (a.level + b.level) / 2.0;
  std::size_t c = a.end;
  while ((records[c].idealEmg - idealMid) * up <= 0.0) ++c;  // stops at b.begin at the latest

  ChangeResponse r;
  r.step = records[c].step;
  r.changeIndex = c;
  r.fromIdeal = a.level;
  r.toIdeal = b.level;
  r.fromSignal = medianSignal(records, a.middle(), a.end);
  r.toSignal = medianSignal(records, b.middle(), b.end);
  r.settledBegin = b.middle();
  r.settledEnd = b.end;
  if ((r.toSignal - r.fromSignal) / (b.level - a.level) < kMinResponse) return std::nullopt;

  // the step fit: disagreements of candidate d = past[0, d) + not past[d, w)
  const double signalMid = (r.fromSignal + r.toSignal) / 2.0;
  const std::size_t w = b.middle() - c;
  std::vector<int> pastBefore(w + 1, 0);  // how many of the window's first i steps are past
  for (std::size_t i = 0; i < w; ++i)
    pastBefore[i + 1] = pastBefore[i] + ((records[c + i].emg - signalMid) * up > 0.0 ? 1 : 0);
  std::size_t best = 0;
  int fewest = static_cast<int>(w) + 1;
  for (std::size_t d = 0; d <= w; ++d) {
    const int notPastAfter = static_cast<int>(w - d) - (pastBefore[w] - pastBefore[d]);
    const int disagree = pastBefore[d] + notPastAfter;
    if (disagree < fewest) {
      fewest = disagree;
      best = d;
    }
  }
  if (best == w) return std::nullopt;
  r.delaySteps = static_cast<int>(best);
  return r;
}

}  // namespace

std::vector<ChangeResponse> setPointResponses(const std::vector<StepRecord>& records) {
  const std::vector<Plateau> found = plateaus(records);
  std::vector<ChangeResponse> responses;
  for (std::size_t i = 1; i < found.size(); ++i) {
    if (std::abs(found[i].level - found[i - 1].level) < kMinChange) continue;
    if (const auto r = respond(records, found[i - 1], found[i])) responses.push_back(*r);
  }
  return responses;
}

std::optional<double> estimateReactionDelaySteps(const std::vector<StepRecord>& records) {
  const std::vector<ChangeResponse> responses = setPointResponses(records);
  if (responses.empty()) return std::nullopt;
  std::vector<double> delays;
  for (const ChangeResponse& r : responses) delays.push_back(r.delaySteps);
  std::sort(delays.begin(), delays.end());
  const std::size_t n = delays.size();
  return n % 2 == 1 ? delays[n / 2] : (delays[n / 2 - 1] + delays[n / 2]) / 2.0;
}

}  // namespace acrl::analysis

#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/study/step_record.h"

namespace acrl::analysis {

/// How the control signal answered one set-point change (docs/design.md section 4, Reaction
/// delay).
struct ChangeResponse {
  std::int64_t step = 0;    ///< the change: the first step whose ideal EMG is past half-way
  double fromIdeal = 0.0;   ///< the ideal EMG's level before the change
  double toIdeal = 0.0;     ///< and after it
  double fromSignal = 0.0;  ///< the control signal's level before (median over plateau's end)
  double toSignal = 0.0;    ///< and after (median over the second half of the next plateau)
  int delaySteps = 0;       ///< steps from the change until the signal answered it
  /// Indices into the records given: the change's step, and where toSignal was measured,
  /// records [settledBegin, settledEnd), the second half of the plateau after the change.
  std::size_t changeIndex = 0;
  std::size_t settledBegin = 0;
  std::size_t settledEnd = 0;
};

/// The responses to every usable set-point change of one run, in step order.
///
/// The estimator (docs/design.md section 4, Reaction delay). `records` are one run's steps in
/// order. The ideal EMG is cut into plateaus, stretches of consecutive steps of one value at
/// least kMinPlateauSteps long; two neighbouring plateaus whose levels a, b differ by at least
/// kMinChange make a set-point change (whatever lies between them, the ideal's ramp if it has
/// one, belongs to the change). Its step c is the first after plateau A where the ideal is past
/// (a + b) / 2: for the paper's two set points, the step where the ideal EMG jumps. For each:
///  1. The signal's own levels: la, the median of the control signal over the second half of
///     plateau A, and lb, over the second half of plateau B. The change is unusable unless the
///     signal moved the ideal's way by at least kMinResponse of the ideal's step,
///     (lb - la) / (b - a) >= kMinResponse; so an amplitude short of 1, or an offset, moves the
///     threshold with the signal instead of hiding the response.
///  2. The delay is the step fit with fewest misclassified steps: over the window from c to the
///     middle of plateau B, each candidate d >= 0 says "level la before c + d, lb from then on";
///     a step disagrees when the signal is on the other side of (la + lb) / 2. d is the
///     smallest of the candidates with fewest disagreements. A spike or a drop-out costs the
///     true d one disagreement per step it lasts and moves the fit only when it begins nearer
///     the answer than its own length (a drop-out at the onset is a later answer); noise moves
///     it by the steps it flips near the onset. A change whose best d is the end of the window
///     (no answer in it) is unusable.
/// The longest delay measured is half a plateau (200 steps with the default 800-step window);
/// an answer before the change (anticipation) counts as delay 0. A fluid trajectory has no
/// plateaus and so no changes.
std::vector<ChangeResponse> setPointResponses(const std::vector<StepRecord>& records);

/// The run's reaction delay, in steps: the median of setPointResponses()' delays (the mean of
/// the middle two for an even count), which a change with a drop-out at its onset cannot move.
/// nullopt when the run has no usable change.
std::optional<double> estimateReactionDelaySteps(const std::vector<StepRecord>& records);

/// The estimator's constants (see setPointResponses()).
inline constexpr int kMinPlateauSteps = 10;
inline constexpr double kMinChange = 0.25;
inline constexpr double kMinResponse = 0.25;

}  // namespace acrl::analysis

#pragma once

#include <cstdint>
#include <string>

namespace acrl {

/// The presses that count on one step: their summed value, how many there were, and how many
/// of those were REWARD and PUNISH (count = rewards + punishments). A feedback budget
/// (Parameters::feedbackBudget) refuses presses beyond it: those are counted in `refused` and
/// in nothing else.
struct Presses {
  double value = 0.0;
  int count = 0;
  int rewards = 0;
  int punishments = 0;
  int refused = 0;

  /// Adds one press of `pressValue`, a REWARD if `reward`.
  void add(bool reward, double pressValue) {
    value += pressValue;
    ++count;
    ++(reward ? rewards : punishments);
  }
};

/// What a trainer can see of the step just taken.
struct TrainerView {
  double absErrorRad = 0.0;          ///< |learner - target| after the step
  double previousAbsErrorRad = 0.0;  ///< the same before the step
};

/// Where human-style feedback comes from: nobody, a scripted or live human, or the simulated
/// trainer. A run asks once per step, in increasing step order. Not thread-safe.
class FeedbackSource {
 public:
  virtual ~FeedbackSource() = default;
  virtual Presses presses(std::int64_t step, const TrainerView& view) = 0;
  virtual std::string name() const = 0;
};

/// No feedback at all (conditions C and sim(C)).
class NoFeedback final : public FeedbackSource {
 public:
  Presses presses(std::int64_t, const TrainerView&) override { return {}; }
  std::string name() const override { return "none"; }
};

}  // namespace acrl

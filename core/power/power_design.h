#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/human/population.h"
#include "core/study/metrics.h"
#include "core/study/parameters.h"

namespace acrl::power {

/// The per-run measure a power analysis tests: the report's measures of the same name
/// (core/analysis/figure_data.h measureKey), read from a run's RunMetrics.
enum class PowerMeasure { kMae, kEmgError, kFeedbackCount, kRewards };
/// The report's test of that measure (core/analysis/study_statistics.h): Friedman over C, C+F
/// and F, or the Wilcoxon signed-rank test of one pair.
enum class PowerTest { kFriedman, kWilcoxon };

/// "mae", "emg_error", "feedback_count", "rewards"; throws std::invalid_argument for another.
PowerMeasure powerMeasureFromKey(const std::string& key);
std::string powerMeasureKey(PowerMeasure measure);
/// "friedman" or "wilcoxon"; throws std::invalid_argument for another.
PowerTest powerTestFromKey(const std::string& key);
std::string powerTestKey(PowerTest test);
/// Whether the report tests the measure on C+F against F alone (it counts feedback, which C has
/// none of by design): feedback_count and rewards.
bool isFeedbackMeasure(PowerMeasure measure);
/// The measure's value in one run's metrics.
double measureValue(const RunMetrics& metrics, PowerMeasure measure);

/// What one power analysis simulates and tests (docs/design.md section 4, Power analysis):
/// studies of participants drawn from `population`, each through C, C+F and F in the
/// counterbalanced orders with `params`, tested as the report tests `measure`.
struct PowerDesign {
  human::Population population;
  Parameters params;
  PowerMeasure measure = PowerMeasure::kFeedbackCount;
  PowerTest test = PowerTest::kWilcoxon;
  /// The pair a Wilcoxon test compares, as condition codes (C, CF, F), in either order.
  std::array<std::string, 2> pair{{"CF", "F"}};
  double alpha = 0.05;  ///< a replication rejects when the report's p-value is <= alpha
  /// The null check: every tested condition's run is replaced by a run of the reference
  /// condition (referenceCondition()) with that run's own seed, so that the tested conditions
  /// do not differ and a replication's rejection has probability alpha at most.
  bool null = false;
};

/// Throws std::invalid_argument naming what the report would not test: Friedman on a feedback
/// measure, a feedback measure's pair other than C+F and F, a pair that is not two different
/// codes of C, CF and F, alpha outside (0, 1).
void checkDesign(const PowerDesign& design);

/// The conditions a replication runs, in the paper's order: those the report's test of the
/// measure reads. C, CF, F (Friedman; and Wilcoxon of MAE or EMG error, whose p-value the
/// report adjusts by Holm over the three pairs), or CF, F (a feedback measure).
std::vector<std::string> simulatedConditions(const PowerDesign& design);
/// The conditions that the null check makes the same: all three for Friedman, the pair for
/// Wilcoxon.
std::vector<std::string> nullConditions(const PowerDesign& design);
/// The condition whose runs stand in for every nullConditions() run under `null`: F for
/// Friedman, the pair's second code for Wilcoxon.
std::string referenceCondition(const PowerDesign& design);

}  // namespace acrl::power

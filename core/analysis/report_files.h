#pragma once

#include <string>
#include <vector>

#include "core/analysis/study_data.h"
#include "core/analysis/study_statistics.h"

namespace acrl::analysis {

/// conditions_summary.csv: one row per measure and condition, columns measure, condition,
/// label, n, median, q1, q3, iqr, min, max, mean (type-7 quartiles).
std::string conditionsSummaryCsv(const StudyStatistics& statistics);

/// statistics.csv, columns measure, test, conditions, n, statistic, df, p, p_exact, p_holm,
/// kendall_w, z, r, rank_biserial, p_method, note. MAE and EMG error: one Friedman row
/// (conditions "C|CF|F") and one row per pairwise Wilcoxon test. The feedback measures
/// (feedback_count, rewards, punishments): one Wilcoxon row "CF|F", its note saying why C is
/// left out. Then one Spearman row per correlated condition (measure feedback_count_vs_mae_rad,
/// statistic ρ, df n − 2, p_method "exact" or "t"). Fields that do not apply are empty; a test
/// that did not run has its row with only n and the note.
std::string statisticsCsv(const StudyStatistics& statistics);

/// per_run.csv: one row per analysed run: run_id, condition, label, participant, seed, steps,
/// mae_rad, mae_first1000_rad, emg_error, feedback_count, rewards, punishments, refused,
/// presses_moving_per_step, presses_rest_per_step, reaction_delay_steps, convergence_step,
/// source, arm. A cell that does not apply (a press rate of a run without feedback, the
/// reaction delay outside C and C+F or of a run with no usable set-point change) is empty.
std::string perRunCsv(const StudyData& data);

/// One written figure, for summary.md.
struct FigureFile {
  std::string title;               ///< e.g. "MAE over time"
  std::vector<std::string> files;  ///< file names relative to the report folder
};

/// The arms the analysed runs ran, one line: "Arm: simbody (the simulated Nao) in all 12 runs."
/// or, when they differ, each arm's runs with their conditions ("Arms: simbody in 10 runs (C,
/// C+F, F); kinematic in 2 runs (sim(C)).") in the order the runs first use them, the
/// conditions in the paper's order.
std::string armsLine(const StudyData& data);

/// summary.md: what was analysed (the arms included), n per condition, the excluded runs and
/// why, the median/IQR table, the test results with p-values and effect sizes (and why the
/// feedback tests leave C out), the feedback–MAE correlation, the presses while the target
/// moves and at rest, and the figure files (with none, no "Files" section: the review shows the
/// summary but writes nothing).
std::string summaryMarkdown(const StudyData& data, const StudyStatistics& statistics,
                            const std::vector<FigureFile>& figures);

}  // namespace acrl::analysis

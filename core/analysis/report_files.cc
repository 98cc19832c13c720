#include "core/analysis/report_files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "core/io/csv.h"
#include "core/io/number_format.h"

namespace acrl::analysis {
namespace {

// Fixed precision for people; the CSVs keep every digit.
std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "–";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string pText(double p) {
  if (!std::isfinite(p)) return "–";
  if (p < 0.001) return "< 0.001";
  return fixed(p, 3);
}

// "p = 0.012", or "p < 0.001"
std::string pIs(double p) {
  const std::string text = pText(p);
  return text.rfind("<", 0) == 0 ? "p " + text : "p = " + text;
}

int measureDigits(Measure m) { return isFeedbackMeasure(m) ? 1 : 4; }

// The heading of a measure's tables; the MAE's names its number of steps, as the text above it.
std::string measureTitle(Measure m, int maeTailSteps) {
  switch (m) {
    case Measure::kMae:
      return "MAE over the last " + std::to_string(maeTailSteps) + " steps (rad)";
    case Measure::kEmgError:
      return "EMG error |EMG − ideal|";
    case Measure::kRewards:
      return "rewards (REWARD presses per run)";
    case Measure::kPunishments:
      return "punishments (PUNISH presses per run)";
    case Measure::kFeedbackCount:
      break;
  }
  return "feedback count (presses per run)";
}

// Why the feedback tests leave C out; statistics.csv's note and summary.md's text.
const char* const kWithoutC =
    "C left out: it has no feedback by design, so a test including it "
    "is significant by construction";

const char* const kCorrelationKey = "feedback_count_vs_mae_rad";

std::string spearmanMethodName(SpearmanPMethod m) {
  return m == SpearmanPMethod::kExact ? "exact" : "t";
}

void optionalField(CsvWriter& csv, const std::optional<double>& value) {
  if (value)
    csv.field(*value);
  else
    csv.field("");
}

std::string pairName(const PairwiseComparison& c) {
  return conditionLabel(c.first) + " vs " + conditionLabel(c.second);
}

std::string methodName(PValueMethod m) { return m == PValueMethod::kExact ? "exact" : "normal"; }

}  // namespace

std::string conditionsSummaryCsv(const StudyStatistics& statistics) {
  CsvWriter csv;
  csv.row(
      {"measure", "condition", "label", "n", "median", "q1", "q3", "iqr", "min", "max", "mean"});
  for (const MeasureStatistics& s : statistics.measures)
    for (const ConditionMeasure& c : s.table) {
      csv.field(measureKey(s.measure)).field(c.condition).field(conditionLabel(c.condition));
      csv.field(c.summary.n).field(c.summary.median).field(c.summary.q1).field(c.summary.q3);
      csv.field(c.iqr()).field(c.summary.min).field(c.summary.max).field(c.summary.mean).endRow();
    }
  return csv.take();
}

std::string statisticsCsv(const StudyStatistics& statistics) {
  CsvWriter csv;
  csv.row({"measure", "test", "conditions", "n", "statistic", "df", "p", "p_exact", "p_holm",
           "kendall_w", "z", "r", "rank_biserial", "p_method", "note"});
  const auto empty = [&csv](int fields) {
    for (int i = 0; i < fields; ++i) csv.field("");
  };
  for (const MeasureStatistics& s : statistics.measures) {
    const std::string key = measureKey(s.measure);
    const bool feedback = isFeedbackMeasure(s.measure);
    std::string conditions;
    for (const std::string& c : s.testedConditions)
      conditions += (conditions.empty() ? "" : "|") + c;
    if (!s.tested) {
      csv.field(key).field(feedback ? "wilcoxon" : "friedman").field(conditions);
      csv.field(static_cast<int>(s.completeParticipants.size()));
      empty(10);
      csv.field(s.note).endRow();
      continue;
    }
    if (s.hasFriedman) {
      const FriedmanResult& f = s.friedman;
      csv.field(key).field("friedman").field(conditions).field(f.n).field(f.statistic).field(f.df);
      csv.field(f.p);
      if (f.hasExactP)
        csv.field(f.pExact);
      else
        csv.field("");
      csv.field("").field(f.kendallW).field("").field("").field("");
      csv.field(f.hasExactP ? "exact" : "chi-square").field("").endRow();
    }
    for (const PairwiseComparison& c : s.pairwise) {
      const WilcoxonResult& w = c.wilcoxon;
      csv.field(key).field("wilcoxon").field(c.first + "|" + c.second).field(w.n);
      csv.field(w.statistic).field("").field(w.p).field("");
      if (feedback)
        csv.field("");  // one test: nothing to adjust over
      else
        csv.field(c.pHolm);
      csv.field("").field(w.z).field(w.r).field(w.rankBiserial).field(methodName(w.method));
      csv.field(feedback ? kWithoutC : "").endRow();
    }
  }
  for (const FeedbackMaeCorrelation& c : statistics.correlation.conditions) {
    csv.field(kCorrelationKey).field("spearman").field(c.condition);
    csv.field(static_cast<int>(c.points.size()));
    if (!c.tested) {
      empty(10);
      csv.field(c.note).endRow();
      continue;
    }
    const SpearmanResult& r = c.spearman;
    csv.field(r.rho).field(r.df).field(r.p);
    if (r.method == SpearmanPMethod::kExact)
      csv.field(r.p);
    else
      csv.field("");
    empty(5);
    csv.field(spearmanMethodName(r.method));
    csv.field(isHumanCondition(c.condition) ? "statistic is rho, across participants"
                                            : "statistic is rho, across runs")
        .endRow();
  }
  return csv.take();
}

std::string perRunCsv(const StudyData& data) {
  CsvWriter csv;
  csv.row({"run_id", "condition", "label", "participant", "seed", "steps", "mae_rad",
           "mae_first1000_rad", "emg_error", "feedback_count", "rewards", "punishments", "refused",
           "presses_moving_per_step", "presses_rest_per_step", "reaction_delay_steps",
           "convergence_step", "source", "arm"});
  for (const AnalysedRun& r : data.runs) {
    const RunMetrics& m = r.metrics;
    csv.field(static_cast<long long>(r.runId))
        .field(r.condition)
        .field(conditionLabel(r.condition));
    csv.field(r.participant).field(std::to_string(r.seed)).field(static_cast<long long>(r.steps));
    csv.field(m.mae).field(m.maeFirst1000).field(m.emgError).field(m.feedbackCount);
    csv.field(r.rewards).field(r.punishments).field(r.refused);
    optionalField(csv, r.pressesMovingPerStep);
    optionalField(csv, r.pressesRestPerStep);
    optionalField(csv, r.reactionDelaySteps);
    csv.field(static_cast<long long>(m.convergenceStep)).field(r.source).field(r.arm).endRow();
  }
  return csv.take();
}

std::string armsLine(const StudyData& data) {
  // arms in the order first met, each with its run count and its conditions
  std::vector<std::pair<std::string, int>> arms;
  std::map<std::string, std::vector<std::string>> conditions;
  for (const AnalysedRun& r : data.runs) {
    const std::string arm = r.arm.empty() ? "unrecorded" : r.arm;
    auto it = std::find_if(arms.begin(), arms.end(), [&](const auto& a) { return a.first == arm; });
    if (it == arms.end()) it = arms.insert(arms.end(), {arm, 0});
    ++it->second;
    std::vector<std::string>& c = conditions[arm];
    if (std::find(c.begin(), c.end(), r.condition) == c.end()) c.push_back(r.condition);
  }
  if (arms.empty()) return "Arm: no runs analysed.";
  const auto runs = [](int n) { return std::to_string(n) + (n == 1 ? " run" : " runs"); };
  if (arms.size() == 1)
    return "Arm: " + arms[0].first + (arms[0].first == "simbody" ? " (the simulated Nao)" : "") +
           " in all " + runs(arms[0].second) + ".";
  std::string line = "Arms:";
  for (std::size_t i = 0; i < arms.size(); ++i) {
    std::string names;
    for (const std::string& code : conditionsPresent(data)) {
      const std::vector<std::string>& c = conditions[arms[i].first];
      if (std::find(c.begin(), c.end(), code) != c.end())
        names += (names.empty() ? "" : ", ") + conditionLabel(code);
    }
    line += std::string(i ? ";" : "") + " " + arms[i].first + " in " + runs(arms[i].second) + " (" +
            names + ")";
  }
  return line + ".";
}

namespace {

// summary.md's section: the tests of each measure
std::string testsSection(const StudyData& data, const std::vector<MeasureStatistics>& measures) {
  std::string md;
  md += "## Within-participant tests\n\n";
  md +=
      "MAE and EMG error: Friedman's test across C, C+F and F (tie-corrected; the exact "
      "permutation p where the design is small enough), effect size Kendall's W; then Wilcoxon "
      "signed-rank tests of each pair with Holm's adjustment over the three. Feedback (its "
      "count, rewards and punishments): one Wilcoxon signed-rank test of C+F against F. C is "
      "left out of the feedback tests: it has no feedback by design (every C run counts 0), so "
      "a test including it is significant by construction and says nothing about the "
      "participants. Wilcoxon's effect sizes are r = z/√N (N the non-zero differences, z "
      "continuity-corrected) and the matched-pairs rank-biserial correlation "
      "(W+ − W−)/(W+ + W−).\n\n";
  for (const MeasureStatistics& s : measures) {
    md += "### " + measureTitle(s.measure, data.params.maeTailSteps) + "\n\n";
    if (!s.tested) {
      md += s.note + ".\n\n";
      continue;
    }
    if (s.hasFriedman) {
      const FriedmanResult& f = s.friedman;
      md += "Friedman: n = " + std::to_string(f.n) + ", χ²(" + std::to_string(f.df) +
            ") = " + fixed(f.statistic, 3) + ", " + pIs(f.p) +
            (f.hasExactP ? " (exact " + pIs(f.pExact) + ")" : std::string()) +
            ", Kendall's W = " + fixed(f.kendallW, 3) + "\n\n";
    }
    const bool one = !s.hasFriedman;
    md += one ? "| pair | n | T | z | p | r | rank-biserial |\n"
                "|---|---:|---:|---:|---:|---:|---:|\n"
              : "| pair | n | T | z | p | p (Holm) | r | rank-biserial |\n"
                "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const PairwiseComparison& c : s.pairwise) {
      const WilcoxonResult& w = c.wilcoxon;
      md += "| " + pairName(c) + " | " + std::to_string(w.n) + " | " + fixed(w.statistic, 1) +
            " | " + fixed(w.z, 3) + " | " + pText(w.p) + " (" + methodName(w.method) + ") | " +
            (one ? std::string() : pText(c.pHolm) + " | ") + fixed(w.r, 3) + " | " +
            fixed(w.rankBiserial, 3) + " |\n";
    }
    md += "\n";
  }

  return md;
}

// summary.md's section: Spearman's rho of feedback and MAE
std::string correlationSection(const StudyData& data, const FeedbackAndPerformance& fp) {
  std::string md;
  md += "## Feedback and performance\n\n";
  if (fp.conditions.empty()) {
    md += "No run with feedback to correlate.\n\n";
  } else {
    md +=
        "The paper's remark that the participants who gave the most feedback performed best, "
        "as a statistic: Spearman's ρ of the feedback count (presses per run) and the MAE "
        "over the last " +
        std::to_string(data.params.maeTailSteps) +
        " steps, within each condition (ties at average ranks; p two-sided, exact over every "
        "pairing of the ranks up to " +
        std::to_string(kSpearmanExactMaxN) +
        " points, from Student's t with n − 2 degrees of freedom above that). A negative ρ: "
        "more feedback, smaller error.\n\n";
    md += "| condition | n | ρ | p |\n|---|---:|---:|---:|\n";
    for (const FeedbackMaeCorrelation& c : fp.conditions) {
      md += "| " + conditionLabel(c.condition) + " | " + std::to_string(c.points.size()) + " | ";
      md += c.tested ? fixed(c.spearman.rho, 3) + " | " + pText(c.spearman.p) + " (" +
                           spearmanMethodName(c.spearman.method) + ") |\n"
                     : "– | " + c.note + " |\n";
    }
    md += "\n";
  }

  return md;
}

// summary.md's section: the reaction delays of C and C+F
std::string delaySection(const StudyData& data) {
  std::string md;
  md += "## Reaction delay\n\n";
  std::string delayRows;
  for (const std::string code : {"C", "CF"}) {
    std::vector<double> delays;
    for (const AnalysedRun& r : data.runs)
      if (r.condition == code && r.reactionDelaySteps) delays.push_back(*r.reactionDelaySteps);
    if (delays.empty()) continue;
    const Summary s = summarize(delays);
    delayRows += "| " + conditionLabel(code) + " | " + std::to_string(s.n) + " | " +
                 fixed(s.median, 1) + " | " + fixed(s.q1, 1) + " | " + fixed(s.q3, 1) + " |\n";
  }
  if (delayRows.empty()) {
    md += "No C or C+F run with a set-point change the control signal answered.\n\n";
  } else {
    md +=
        "Steps from each set-point change until the participant's control signal answered it "
        "(a step fit of the EMG around each change, against the ideal EMG; the median over "
        "the run's changes; docs/design.md section 4, Reaction delay), in the runs where the "
        "participant controls (per_run.csv's `reaction_delay_steps`), over each condition's "
        "runs:\n\n";
    md += "| condition | runs | median (steps) | Q1 | Q3 |\n|---|---:|---:|---:|---:|\n" +
          delayRows + "\n";
  }

  return md;
}

// summary.md's section: the presses while the target moves and rests
std::string movingSection(const StudyData& data) {
  std::string md;
  md += "## Feedback while the target moves\n\n";
  md +=
      "Presses per step while the target moves (its angle changed since the previous step) "
      "and while it rests, the median over each feedback condition's runs (per_run.csv has "
      "every run's; the paper's Fig. 3 has feedback drop while the target moves).\n\n";
  md += "| condition | runs | moving | at rest |\n|---|---:|---:|---:|\n";
  for (const std::string& code : conditionsPresent(data)) {
    if (!hasFeedback(code)) continue;
    std::vector<double> moving, rest;
    for (const AnalysedRun& r : data.runs) {
      if (r.condition != code) continue;
      if (r.pressesMovingPerStep) moving.push_back(*r.pressesMovingPerStep);
      if (r.pressesRestPerStep) rest.push_back(*r.pressesRestPerStep);
    }
    const auto median = [](const std::vector<double>& v) {
      return v.empty() ? std::string("–") : fixed(summarize(v).median, 4);
    };
    md += "| " + conditionLabel(code) + " | " +
          std::to_string(std::max(moving.size(), rest.size())) + " | " + median(moving) + " | " +
          median(rest) + " |\n";
  }
  md += "\n";

  return md;
}

}  // namespace

std::string summaryMarkdown(const StudyData& data, const StudyStatistics& statistics,
                            const std::vector<FigureFile>& figures) {
  const std::vector<MeasureStatistics>& measures = statistics.measures;
  std::string md = "# Study report: " + data.name + "\n\n";
  md += "Source: `" + data.source + "`\n\n";

  md += "## What was analysed\n\n";
  md += std::to_string(data.runs.size()) +
        " runs analysed (complete participant sessions and "
        "complete simulated runs). MAE is the mean |error| over the last " +
        std::to_string(data.params.maeTailSteps) +
        " steps of a run; the EMG error is the mean "
        "|EMG − ideal EMG| over the run; the feedback count is the presses of the run, counted "
        "apart as rewards and punishments (presses refused once a feedback budget was spent "
        "are in per_run.csv's `refused`, not in the count). Quartiles are type 7 (R's "
        "default).\n\n";
  md += armsLine(data) + "\n\n";
  md += "| condition | runs | participants |\n|---|---:|---:|\n";
  for (const std::string& code : conditionsPresent(data)) {
    int runs = 0, people = 0;
    for (const AnalysedRun& r : data.runs)
      if (r.condition == code) {
        ++runs;
        people += r.participant.empty() ? 0 : 1;
      }
    md += "| " + conditionLabel(code) + " | " + std::to_string(runs) + " | " +
          (isHumanCondition(code) ? std::to_string(people) : std::string("–")) + " |\n";
  }
  md += "\n" + std::to_string(data.participants.size()) + " participants with an analysed run; " +
        std::to_string(measures.empty() ? 0 : measures.front().completeParticipants.size()) +
        " with C, C+F and F all complete (the within-participant tests use these).\n\n";

  md += "## Excluded runs\n\n";
  if (data.excluded.empty()) {
    md += "None.\n\n";
  } else {
    std::map<std::string, int> byStatus;
    for (const ExcludedRun& e : data.excluded) ++byStatus[e.status];
    md += std::to_string(data.excluded.size()) + " runs excluded from the figures and tests (";
    bool first = true;
    for (const auto& [status, count] : byStatus) {
      md += (first ? "" : ", ") + std::to_string(count) + " " + status;
      first = false;
    }
    md += ")";
    if (const auto it = byStatus.find("diverged"); it != byStatus.end())
      md += ". **" + std::to_string(it->second) + (it->second == 1 ? " run" : " runs") +
            " diverged**: the agent produced a non-finite value (NaN or infinity) and the run "
            "stopped at that step; its results are not results of the task";
    md += ":\n\n| run | condition | participant | status | reason |\n|---|---|---|---|---|\n";
    for (const ExcludedRun& e : data.excluded)
      md += "| " + (e.runId ? std::to_string(e.runId) : std::string("–")) + " | " +
            conditionLabel(e.condition) + " | " + (e.participant.empty() ? "–" : e.participant) +
            " | " + e.status + " | " + e.reason + " |\n";
    md += "\n";
  }

  md += "## Median and IQR per condition\n\n";
  for (const MeasureStatistics& s : measures) {
    const int digits = measureDigits(s.measure);
    md += "### " + measureTitle(s.measure, data.params.maeTailSteps) + "\n\n";
    md += "| condition | n | median | Q1 | Q3 | IQR |\n|---|---:|---:|---:|---:|---:|\n";
    for (const ConditionMeasure& c : s.table)
      md += "| " + conditionLabel(c.condition) + " | " + std::to_string(c.summary.n) + " | " +
            fixed(c.summary.median, digits) + " | " + fixed(c.summary.q1, digits) + " | " +
            fixed(c.summary.q3, digits) + " | " + fixed(c.iqr(), digits) + " |\n";
    md += "\n";
  }

  md += testsSection(data, measures);
  md += correlationSection(data, statistics.correlation);
  md += delaySection(data);
  md += movingSection(data);

  if (figures.empty()) return md;  // nothing written (the review window): no links to follow
  md += "## Files\n\n";
  for (const FigureFile& f : figures) {
    md += "- " + f.title + ":";
    for (const std::string& file : f.files) md += " [" + file + "](" + file + ")";
    md += "\n";
  }
  md +=
      "- Tables: [conditions_summary.csv](conditions_summary.csv), "
      "[statistics.csv](statistics.csv), [per_run.csv](per_run.csv)\n";
  return md;
}

}  // namespace acrl::analysis

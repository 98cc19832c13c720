#include "core/analysis/report_files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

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

int measureDigits(Measure m) { return m == Measure::kFeedbackCount ? 1 : 4; }

// The heading of a measure's tables; the MAE's names its number of steps, as the text above it.
std::string measureTitle(Measure m, int maeTailSteps) {
  switch (m) {
    case Measure::kMae:
      return "MAE over the last " + std::to_string(maeTailSteps) + " steps (rad)";
    case Measure::kEmgError:
      return "EMG error |EMG − ideal|";
    case Measure::kFeedbackCount:
      break;
  }
  return "feedback count (presses per run)";
}

std::string pairName(const PairwiseComparison& c) {
  return conditionLabel(c.first) + " vs " + conditionLabel(c.second);
}

std::string methodName(PValueMethod m) { return m == PValueMethod::kExact ? "exact" : "normal"; }

}  // namespace

std::string conditionsSummaryCsv(const std::vector<MeasureStatistics>& statistics) {
  CsvWriter csv;
  csv.row(
      {"measure", "condition", "label", "n", "median", "q1", "q3", "iqr", "min", "max", "mean"});
  for (const MeasureStatistics& s : statistics)
    for (const ConditionMeasure& c : s.table) {
      csv.field(measureKey(s.measure)).field(c.condition).field(conditionLabel(c.condition));
      csv.field(c.summary.n).field(c.summary.median).field(c.summary.q1).field(c.summary.q3);
      csv.field(c.iqr()).field(c.summary.min).field(c.summary.max).field(c.summary.mean).endRow();
    }
  return csv.take();
}

std::string statisticsCsv(const std::vector<MeasureStatistics>& statistics) {
  CsvWriter csv;
  csv.row({"measure", "test", "conditions", "n", "statistic", "df", "p", "p_exact", "p_holm",
           "kendall_w", "z", "r", "rank_biserial", "p_method", "note"});
  for (const MeasureStatistics& s : statistics) {
    const std::string key = measureKey(s.measure);
    if (!s.tested) {
      csv.field(key).field("friedman").field("C|CF|F");
      csv.field(static_cast<int>(s.completeParticipants.size()));
      for (int i = 0; i < 10; ++i) csv.field("");
      csv.field(s.note).endRow();
      continue;
    }
    const FriedmanResult& f = s.friedman;
    csv.field(key).field("friedman").field("C|CF|F").field(f.n).field(f.statistic).field(f.df);
    csv.field(f.p);
    if (f.hasExactP)
      csv.field(f.pExact);
    else
      csv.field("");
    csv.field("").field(f.kendallW).field("").field("").field("");
    csv.field(f.hasExactP ? "exact" : "chi-square").field("").endRow();
    for (const PairwiseComparison& c : s.pairwise) {
      const WilcoxonResult& w = c.wilcoxon;
      csv.field(key).field("wilcoxon").field(c.first + "|" + c.second).field(w.n);
      csv.field(w.statistic).field("").field(w.p).field("").field(c.pHolm).field("");
      csv.field(w.z).field(w.r).field(w.rankBiserial).field(methodName(w.method)).field("");
      csv.endRow();
    }
  }
  return csv.take();
}

std::string perRunCsv(const StudyData& data) {
  CsvWriter csv;
  csv.row({"run_id", "condition", "label", "participant", "seed", "steps", "mae_rad",
           "mae_first1000_rad", "emg_error", "feedback_count", "convergence_step", "source",
           "arm"});
  for (const AnalysedRun& r : data.runs) {
    const RunMetrics& m = r.metrics;
    csv.field(static_cast<long long>(r.runId))
        .field(r.condition)
        .field(conditionLabel(r.condition));
    csv.field(r.participant).field(std::to_string(r.seed)).field(static_cast<long long>(r.steps));
    csv.field(m.mae).field(m.maeFirst1000).field(m.emgError).field(m.feedbackCount);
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

std::string summaryMarkdown(const StudyData& data, const std::vector<MeasureStatistics>& statistics,
                            const std::vector<FigureFile>& figures) {
  std::string md = "# Study report: " + data.name + "\n\n";
  md += "Source: `" + data.source + "`\n\n";

  md += "## What was analysed\n\n";
  md += std::to_string(data.runs.size()) +
        " runs analysed (complete participant sessions and "
        "complete simulated runs). MAE is the mean |error| over the last " +
        std::to_string(data.params.maeTailSteps) +
        " steps of a run; the EMG error is the mean "
        "|EMG − ideal EMG| over the run; the feedback count is the presses of the run. Quartiles "
        "are type 7 (R's default).\n\n";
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
        std::to_string(statistics.empty() ? 0 : statistics.front().completeParticipants.size()) +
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
  for (const MeasureStatistics& s : statistics) {
    const int digits = measureDigits(s.measure);
    md += "### " + measureTitle(s.measure, data.params.maeTailSteps) + "\n\n";
    md += "| condition | n | median | Q1 | Q3 | IQR |\n|---|---:|---:|---:|---:|---:|\n";
    for (const ConditionMeasure& c : s.table)
      md += "| " + conditionLabel(c.condition) + " | " + std::to_string(c.summary.n) + " | " +
            fixed(c.summary.median, digits) + " | " + fixed(c.summary.q1, digits) + " | " +
            fixed(c.summary.q3, digits) + " | " + fixed(c.iqr(), digits) + " |\n";
    md += "\n";
  }

  md += "## Within-participant tests (C, C+F, F)\n\n";
  md +=
      "Friedman's test across the three conditions (tie-corrected; the exact permutation p "
      "where the design is small enough), effect size Kendall's W; then Wilcoxon signed-rank "
      "tests of each pair with Holm's adjustment over the three, effect sizes r = z/√N and "
      "the matched-pairs rank-biserial correlation.\n\n";
  for (const MeasureStatistics& s : statistics) {
    md += "### " + measureTitle(s.measure, data.params.maeTailSteps) + "\n\n";
    if (!s.tested) {
      md += s.note + ".\n\n";
      continue;
    }
    const FriedmanResult& f = s.friedman;
    md += "Friedman: n = " + std::to_string(f.n) + ", χ²(" + std::to_string(f.df) +
          ") = " + fixed(f.statistic, 3) + ", p = " + pText(f.p) +
          (f.hasExactP ? " (exact p = " + pText(f.pExact) + ")" : std::string()) +
          ", Kendall's W = " + fixed(f.kendallW, 3) + "\n\n";
    md +=
        "| pair | n | T | z | p | p (Holm) | r | rank-biserial |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const PairwiseComparison& c : s.pairwise) {
      const WilcoxonResult& w = c.wilcoxon;
      md += "| " + pairName(c) + " | " + std::to_string(w.n) + " | " + fixed(w.statistic, 1) +
            " | " + fixed(w.z, 3) + " | " + pText(w.p) + " (" + methodName(w.method) + ") | " +
            pText(c.pHolm) + " | " + fixed(w.r, 3) + " | " + fixed(w.rankBiserial, 3) + " |\n";
    }
    md += "\n";
  }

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

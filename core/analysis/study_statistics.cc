#include "core/analysis/study_statistics.h"

#include <stdexcept>

#include "core/stats/named_sample.h"

namespace acrl::analysis {
namespace {

// The value of `participant`'s run of `condition`, or nullptr.
const AnalysedRun* runOf(const StudyData& data, const std::string& participant,
                         const std::string& condition) {
  for (const AnalysedRun& r : data.runs)
    if (r.participant == participant && r.condition == condition) return &r;
  return nullptr;
}

std::vector<std::string> completeParticipants(const StudyData& data,
                                              const std::vector<std::string>& conditions) {
  std::vector<std::string> out;
  for (const std::string& p : data.participants) {
    bool all = true;
    for (const std::string& c : conditions) all = all && runOf(data, p, c) != nullptr;
    if (all) out.push_back(p);
  }
  return out;
}

std::string conditionList(const std::vector<std::string>& codes) {
  std::string out;
  for (std::size_t i = 0; i < codes.size(); ++i)
    out += (i == 0 ? "" : i + 1 == codes.size() ? " and " : ", ") + conditionLabel(codes[i]);
  return out;
}

void runTests(const StudyData& data, MeasureStatistics& s) {
  const int n = static_cast<int>(s.completeParticipants.size());
  const bool friedman = s.testedConditions.size() > 2;
  if (n < kMinTestParticipants) {
    s.note = std::string("not tested: ") +
             (friedman ? "Friedman and Wilcoxon need" : "Wilcoxon needs") + " at least " +
             std::to_string(kMinTestParticipants) + " participants with " +
             conditionList(s.testedConditions) + " complete; the study has " + std::to_string(n);
    return;
  }
  std::vector<NamedSample> samples;
  for (const std::string& c : s.testedConditions) {
    NamedSample sample{c, {}};
    for (const std::string& p : s.completeParticipants)
      sample.values.push_back(measureValue(*runOf(data, p, c), s.measure));
    samples.push_back(std::move(sample));
  }
  try {
    if (friedman) {
      std::vector<std::vector<double>> blocks;
      for (const NamedSample& sample : samples) blocks.push_back(sample.values);
      s.friedman = friedmanTest(blocks);
      s.hasFriedman = true;
    }
    s.pairwise = pairwiseWilcoxon(samples);
    s.tested = true;
  } catch (const std::invalid_argument& e) {
    s.note = std::string("not tested: ") + e.what();
  }
}

}  // namespace

StudyStatistics studyStatistics(const StudyData& data) {
  StudyStatistics out;
  const std::vector<std::string> feedbackConditions = {"CF", "F"};
  for (Measure measure : allMeasures()) {
    MeasureStatistics s;
    s.measure = measure;
    s.testedConditions = isFeedbackMeasure(measure) ? feedbackConditions : humanConditions();
    s.completeParticipants = completeParticipants(data, s.testedConditions);
    for (const std::string& code : conditionsPresent(data)) {
      std::vector<double> values;
      for (const AnalysedRun& r : data.runs)
        if (r.condition == code) values.push_back(measureValue(r, measure));
      s.table.push_back({code, summarize(values)});
    }
    runTests(data, s);
    out.measures.push_back(std::move(s));
  }
  out.correlation = feedbackAndPerformance(data);
  return out;
}

}  // namespace acrl::analysis

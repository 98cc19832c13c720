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

std::vector<std::string> completeParticipants(const StudyData& data) {
  std::vector<std::string> out;
  for (const std::string& p : data.participants) {
    bool all = true;
    for (const std::string& c : humanConditions()) all = all && runOf(data, p, c) != nullptr;
    if (all) out.push_back(p);
  }
  return out;
}

void runTests(const StudyData& data, MeasureStatistics& s) {
  const int n = static_cast<int>(s.completeParticipants.size());
  if (n < kMinTestParticipants) {
    s.note = "not tested: Friedman and Wilcoxon need at least " +
             std::to_string(kMinTestParticipants) +
             " participants with C, C+F and F complete; the study has " + std::to_string(n);
    return;
  }
  std::vector<NamedSample> samples;
  for (const std::string& c : humanConditions()) {
    NamedSample sample{c, {}};
    for (const std::string& p : s.completeParticipants)
      sample.values.push_back(measureValue(runOf(data, p, c)->metrics, s.measure));
    samples.push_back(std::move(sample));
  }
  try {
    std::vector<std::vector<double>> blocks;
    for (const NamedSample& sample : samples) blocks.push_back(sample.values);
    s.friedman = friedmanTest(blocks);
    s.pairwise = pairwiseWilcoxon(samples);
    s.tested = true;
  } catch (const std::invalid_argument& e) {
    s.note = std::string("not tested: ") + e.what();
  }
}

}  // namespace

std::vector<MeasureStatistics> studyStatistics(const StudyData& data) {
  const std::vector<std::string> complete = completeParticipants(data);
  std::vector<MeasureStatistics> out;
  for (Measure measure : allMeasures()) {
    MeasureStatistics s;
    s.measure = measure;
    s.completeParticipants = complete;
    for (const std::string& code : conditionsPresent(data)) {
      std::vector<double> values;
      for (const AnalysedRun& r : data.runs)
        if (r.condition == code) values.push_back(measureValue(r.metrics, measure));
      s.table.push_back({code, summarize(values)});
    }
    runTests(data, s);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace acrl::analysis

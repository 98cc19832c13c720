#include "core/power/replication.h"

#include <algorithm>
#include <stdexcept>

#include "core/random/rng.h"
#include "core/stats/friedman.h"
#include "core/stats/named_sample.h"
#include "core/stats/pairwise.h"
#include "core/study/conditions.h"
#include "core/study/randomizer.h"
#include "core/study/simulated_participant.h"

namespace acrl::power {
namespace {

// the report's blocks need this many complete participants (analysis::kMinTestParticipants)
constexpr int kMinTestParticipants = 2;

bool contains(const std::vector<std::string>& list, const std::string& code) {
  return std::find(list.begin(), list.end(), code) != list.end();
}

int positionOf(const ConditionOrder& order, const std::string& code) {
  for (int k = 0; k < 3; ++k)
    if (code == order[static_cast<std::size_t>(k)]) return k;
  throw std::logic_error("condition " + code + " is in no position of the order");
}

// The pair's p as the report gives it: pairwiseWilcoxon() over the report's family of
// conditions, the row of the pair (either way round).
void testPair(const PowerDesign& design, const StudySample& sample, ReplicationTest& out) {
  std::vector<NamedSample> samples;
  for (std::size_t c = 0; c < sample.conditions.size(); ++c)
    samples.push_back({sample.conditions[c], sample.values[c]});
  for (const PairwiseComparison& row : pairwiseWilcoxon(samples)) {
    const bool same = row.first == design.pair[0] && row.second == design.pair[1];
    const bool swapped = row.first == design.pair[1] && row.second == design.pair[0];
    if (!same && !swapped) continue;
    out.statistic = row.wilcoxon.statistic;
    out.p = isFeedbackMeasure(design.measure) ? row.wilcoxon.p : row.pHolm;
    return;
  }
  throw std::logic_error("the pair " + design.pair[0] + "," + design.pair[1] + " was not tested");
}

}  // namespace

std::uint64_t replicationSeed(std::uint64_t seed, int participants, int index) {
  return mixSeed(mixSeed(seed, static_cast<std::uint64_t>(participants)),
                 static_cast<std::uint64_t>(index)) >>
         12;
}

std::uint64_t studyRunSeed(std::uint64_t studySeed, std::int64_t enrolIndex, int position) {
  return mixSeed(studySeed, static_cast<std::uint64_t>(enrolIndex) * 8 +
                                static_cast<std::uint64_t>(position) + 1) >>
         11;
}

StudySample simulateStudy(const PowerDesign& design, int participants, std::uint64_t studySeed) {
  StudySample out;
  out.conditions = simulatedConditions(design);
  out.values.resize(out.conditions.size());
  out.enrolled = participants;
  const std::vector<std::string> same = nullConditions(design);
  const Condition& reference = *findCondition(referenceCondition(design));
  const std::vector<SimulatedParticipant> people =
      simulatedParticipants(design.population, participants, studySeed);
  ConditionRandomizer randomizer(studySeed);
  for (int i = 0; i < participants; ++i) {
    const ConditionOrder& order = conditionOrders()[static_cast<std::size_t>(randomizer.assign(i))];
    std::vector<double> row;
    bool complete = true;
    for (const std::string& code : out.conditions) {
      const std::uint64_t seed = studyRunSeed(studySeed, i, positionOf(order, code));
      const Condition& condition =
          design.null && contains(same, code) ? reference : *findCondition(code);
      const RunResult run = simulateParticipantRun(design.params, condition,
                                                   people[static_cast<std::size_t>(i)], seed);
      complete = complete && !run.divergence.happened();
      row.push_back(measureValue(run.metrics, design.measure));
    }
    if (!complete) continue;
    for (std::size_t c = 0; c < row.size(); ++c) out.values[c].push_back(row[c]);
  }
  return out;
}

ReplicationTest testStudy(const PowerDesign& design, const StudySample& sample) {
  ReplicationTest out;
  out.n = sample.values.empty() ? 0 : static_cast<int>(sample.values.front().size());
  if (out.n < kMinTestParticipants) return out;
  try {
    if (design.test == PowerTest::kFriedman) {
      const FriedmanResult f = friedmanTest(sample.values);
      out.statistic = f.statistic;
      out.p = f.hasExactP ? f.pExact : f.p;
    } else {
      testPair(design, sample, out);
    }
    out.tested = true;
  } catch (const std::invalid_argument&) {
    // the report's "not tested" (a NaN measure): not a rejection
    out = ReplicationTest{out.n, false, 0.0, 1.0, false};
    return out;
  }
  out.rejected = out.p <= design.alpha;
  return out;
}

ReplicationResult runReplication(const PowerDesign& design, int participants, int index,
                                 std::uint64_t seed) {
  ReplicationResult out;
  out.participants = participants;
  out.index = index;
  out.seed = replicationSeed(seed, participants, index);
  out.test = testStudy(design, simulateStudy(design, participants, out.seed));
  return out;
}

}  // namespace acrl::power

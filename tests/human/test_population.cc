// Populations of simulated participants: the file format's round trip, the reader's refusals,
// the draws (spread, normal, styles by weight) and their determinism per seed.
#include "core/human/population.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/human/builtin_populations.h"
#include "core/human/parameter_table.h"
#include "core/io/text_file.h"

namespace acrl::human {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parsePopulation(text, "pop.json");
  } catch (const PopulationError& e) {
    return e.what();
  }
  return "";
}

TEST(Population, JsonRoundTripKeepsEveryBuiltin) {
  for (const std::string& name : builtinPopulationNames()) {
    const Population p = loadPopulation(name);
    EXPECT_EQ(p.name, name);
    EXPECT_EQ(parsePopulation(populationJson(p), "x"), p) << name;
  }
  HumanParams h;
  h.control.delayMeanSteps = 17.25;
  h.feedback.rewardBias = -0.3;
  const Population one = populationOf(h, "twin");
  EXPECT_EQ(parsePopulation(populationJson(one), "x"), one);
}

TEST(Population, APopulationOfOneAlwaysGivesItsParticipant) {
  HumanParams h;
  h.control.delayMeanSteps = 23.5;
  h.control.dropoutSteps = 5;
  h.dualTask.feedbackFactor = 0.55;
  h.feedback.pressesPerStep = 0.021;
  const auto people = drawParticipants(populationOf(h, "twin"), 4, 99);
  ASSERT_EQ(people.size(), 4u);
  for (const HumanParams& p : people) {
    EXPECT_EQ(p.control.delayMeanSteps, 23.5);
    EXPECT_EQ(p.control.dropoutSteps, 5);
    EXPECT_EQ(p.dualTask.feedbackFactor, 0.55);
    EXPECT_EQ(p.feedback.pressesPerStep, 0.021);
    EXPECT_EQ(p.control.amplitude, HumanParams().control.amplitude);
  }
}

TEST(Population, EvenSpreadsAsTheFirstDemoParticipants) {
  const auto people = drawParticipants(loadPopulation("even"), 3, 12345);
  ASSERT_EQ(people.size(), 3u);
  // u = 0, 0.5, 1 and v = 0.5, 1, 0 (u shifted by one participant)
  EXPECT_DOUBLE_EQ(people[0].control.noiseSd, 0.05);
  EXPECT_DOUBLE_EQ(people[1].control.noiseSd, 0.10);
  EXPECT_DOUBLE_EQ(people[2].control.noiseSd, 0.15);
  EXPECT_EQ(people[0].control.delayMeanSteps, 4.0);
  EXPECT_EQ(people[1].control.delayMeanSteps, 8.0);
  EXPECT_EQ(people[2].control.delayMeanSteps, 0.0);
  EXPECT_DOUBLE_EQ(people[0].feedback.pressesPerStep, 0.10);
  EXPECT_DOUBLE_EQ(people[1].feedback.pressesPerStep, 0.15);
  EXPECT_DOUBLE_EQ(people[2].feedback.pressesPerStep, 0.05);
  EXPECT_DOUBLE_EQ(people[2].feedback.accuracy, 0.9);
  EXPECT_EQ(people[0].control.amplitude, 1.0);
  EXPECT_EQ(people[0].dualTask.noiseFactor, 1.0);
  EXPECT_EQ(people[0].feedback.movingFactor, 1.0);
  // one participant takes the middle of each spread
  EXPECT_DOUBLE_EQ(drawParticipants(loadPopulation("even"), 1, 1)[0].control.noiseSd, 0.10);
}

TEST(Population, NormalDrawsStayInTheirBoundsAndCentreOnTheMean) {
  Population p = populationOf(HumanParams(), "n");
  p.control["delayMeanSteps"] = Distribution::normal(20.0, 3.0, 14.0, 26.0);
  const auto people = drawParticipants(p, 2000, 7);
  double sum = 0;
  for (const HumanParams& h : people) {
    ASSERT_GE(h.control.delayMeanSteps, 14.0);
    ASSERT_LE(h.control.delayMeanSteps, 26.0);
    sum += h.control.delayMeanSteps;
  }
  // symmetric clipping keeps the mean; its standard error is 3 / sqrt(2000) = 0.067
  EXPECT_NEAR(sum / 2000, 20.0, 0.3);
}

TEST(Population, StylesAreDrawnByWeight) {
  Population p = populationOf(HumanParams(), "mix");
  FeedbackStyleShare a = p.feedbackStyles[0], b = a;
  a.name = "sparing";
  a.weight = 1.0;
  a.feedback["pressesPerStep"] = Distribution::fixed(0.01);
  b.name = "generous";
  b.weight = 3.0;
  b.feedback["pressesPerStep"] = Distribution::fixed(0.1);
  p.feedbackStyles = {a, b};
  int generous = 0;
  for (const HumanParams& h : drawParticipants(p, 4000, 3))
    generous += h.feedback.pressesPerStep == 0.1;
  // expected share 3/4: 3000 of 4000, binomial sd 27
  EXPECT_NEAR(generous, 3000, 120);
}

TEST(Population, TheSameSeedGivesTheSameParticipants) {
  const Population p = loadPopulation("paper2017");
  const auto a = drawParticipants(p, 13, 2017);
  const auto b = drawParticipants(p, 13, 2017);
  const auto c = drawParticipants(p, 13, 2018);
  int differ = 0;
  for (int i = 0; i < 13; ++i) {
    EXPECT_EQ(a[i].control.delayMeanSteps, b[i].control.delayMeanSteps);
    EXPECT_EQ(a[i].feedback.pressesPerStep, b[i].feedback.pressesPerStep);
    differ += a[i].control.delayMeanSteps != c[i].control.delayMeanSteps;
  }
  EXPECT_GT(differ, 10);
}

TEST(Population, ReadsAFileAndFillsWhatItLeavesOut) {
  const Population p = parsePopulation(R"({
    "name": "lab",
    "control": {"delayMeanSteps": {"mean": 18, "sd": 2, "min": 10, "max": 30}, "noiseSd": 0.07},
    "feedbackStyles": [
      {"name": "all", "feedback": {"pressesPerStep": {"from": 0.01, "span": 0.02}}}
    ]
  })",
                                       "lab.json");
  EXPECT_EQ(p.control.at("delayMeanSteps"), Distribution::normal(18, 2, 10, 30));
  EXPECT_EQ(p.control.at("noiseSd"), Distribution::fixed(0.07));
  EXPECT_EQ(p.control.at("amplitude"), Distribution::fixed(0.85));
  EXPECT_EQ(p.dualTask.at("feedbackFactor"), Distribution::fixed(0.7));
  EXPECT_EQ(p.feedbackStyles.at(0).weight, 1.0);
  EXPECT_EQ(p.feedbackStyles.at(0).feedback.at("pressesPerStep"), Distribution::spread(0.01, 0.02));
}

TEST(Population, MalformedFilesAreRefusedWithFileLineAndKey) {
  EXPECT_EQ(errorOf("{\"name\": \"x\",\n \"control\": {\"delay\": 3},\n \"feedbackStyles\": [{}]}"),
            "pop.json line 2, column 23: control.delay: unknown key");
  EXPECT_EQ(errorOf("{\"name\": \"x\",\n\"control\": {\"amplitude\": 1.5}}"),
            "pop.json line 2, column 26: control.amplitude: 1.5 is out of range [0, 1]");
  EXPECT_EQ(errorOf("{\"name\": \"x\", \"colour\": 1}"),
            "pop.json line 1, column 25: colour: unknown key");
  EXPECT_EQ(errorOf("{\"control\": {}}"), "pop.json line 1, column 1: name: is missing");
  EXPECT_EQ(errorOf("{\"name\": \"x\", \"feedbackStyles\": []}"),
            "pop.json line 1, column 33: feedbackStyles: must be a non-empty array");
  const std::string twice =
      errorOf("{\"name\": \"x\", \"feedbackStyles\": [{\"name\": \"a\"},\n{\"name\": \"a\"}]}");
  EXPECT_NE(twice.find("pop.json line 2"), std::string::npos) << twice;
  EXPECT_NE(twice.find("feedbackStyles[1].name"), std::string::npos) << twice;
  const std::string mean = errorOf(
      "{\"name\": \"x\", \"control\": {\"noiseSd\": {\"mean\": 0.5, \"sd\": 0.1, \"max\": 0.2}}}");
  EXPECT_NE(mean.find("control.noiseSd.mean: is outside [min, max]"), std::string::npos) << mean;
  const std::string mixed = errorOf(
      "{\"name\": \"x\", \"control\": {\"noiseSd\": {\"mean\": 0.05, \"sd\": 0.1, \"from\": 0}}}");
  EXPECT_NE(mixed.find("control.noiseSd.from: unknown key"), std::string::npos) << mixed;
  // a key named twice: the JSON reader names both lines
  const std::string dup = errorOf("{\"name\": \"x\",\n\"name\": \"y\"}");
  EXPECT_NE(dup.find("pop.json line 2"), std::string::npos) << dup;
  EXPECT_NE(errorOf("{\"name\": ").find("pop.json line 1"), std::string::npos);
}

TEST(Population, LoadsAFileByPathAndRefusesAnUnknownName) {
  const std::string path = testing::TempDir() + "/population_test.json";
  HumanParams h;
  h.feedback.accuracy = 0.66;
  std::ofstream(path) << populationJson(populationOf(h, "from a file"));
  EXPECT_EQ(loadPopulation(path), populationOf(h, "from a file"));
  std::remove(path.c_str());
  EXPECT_THROW(loadPopulation("paper2018"), PopulationError);
}

TEST(Population, EveryParameterIsDocumentedInTheReadme) {
  const std::string readme = readTextFile(std::string(ACRL_SOURCE_DIR) + "/README.md");
  const std::size_t section = readme.find("## Piloting a study in simulation");
  ASSERT_NE(section, std::string::npos);
  const std::string text = readme.substr(section, readme.find("\n## ", section + 1) - section);
  for (const HumanParameter& p : humanParameters()) {
    const std::string row =
        std::string("| `") + parameterGroupName(p.group) + "` | `" + p.key + "` |";
    EXPECT_NE(text.find(row), std::string::npos) << p.key;
  }
}

}  // namespace
}  // namespace acrl::human

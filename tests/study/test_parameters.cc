#include "core/study/parameters.h"

#include <gtest/gtest.h>

#include "core/study/learner_config.h"

namespace acrl {
namespace {

TEST(Parameters, DefaultsAreTheDesignValues) {
  const Parameters p;
  EXPECT_EQ(p.steps, 10400);
  EXPECT_EQ(p.stepMs, 30.0);
  EXPECT_EQ(p.maeTailSteps, 5000);
  EXPECT_EQ(p.get("windowSteps"), "800");
  EXPECT_EQ(p.get("lowRad"), "0.35");
  EXPECT_EQ(p.get("highRad"), "1.22");
  EXPECT_EQ(p.get("rampSteps"), "50");
  EXPECT_EQ(p.get("jointMinRad"), "0.0349");
  EXPECT_EQ(p.get("jointMaxRad"), "1.5446");
  EXPECT_EQ(p.get("resolutions"), "5,8,12,20");
  EXPECT_EQ(p.get("numTilings"), "25");
  EXPECT_EQ(p.get("alphaV"), "0.1");
  EXPECT_EQ(p.get("alphaMu"), "0.01");
  EXPECT_EQ(p.get("gamma"), "0.9");
  EXPECT_EQ(p.get("lambdaW"), "0.3");
  EXPECT_EQ(p.get("lambdaV"), "0.7");
  EXPECT_EQ(p.get("sigmaFloor"), "0.01");
  EXPECT_EQ(p.get("maxDisplacementRad"), "0.1");
  EXPECT_EQ(p.get("thresholdRad"), "0.05");
  EXPECT_EQ(p.get("smear"), "0.01");
  EXPECT_EQ(p.get("rewardValue"), "1");
  EXPECT_EQ(p.get("punishValue"), "-0.5");
  EXPECT_EQ(p.get("trainerPGive"), "0.1");
  EXPECT_EQ(p.get("trainerPCorrect"), "0.8");
  EXPECT_EQ(p.get("emgNoiseSd"), "0.05");
  EXPECT_EQ(p.get("emgDelaySteps"), "0");
  EXPECT_TRUE(p.validate().empty());
}

TEST(Parameters, SetChangesTheField) {
  Parameters p;
  p.set("smear", "0.99");
  p.set("resolutions", "4,6");
  p.set("bias", "false");
  p.set("steps", "900");
  EXPECT_EQ(p.feedback.smear, 0.99);
  EXPECT_EQ(p.tiles.resolutions, (std::vector<int>{4, 6}));
  EXPECT_FALSE(p.tiles.bias);
  EXPECT_EQ(p.steps, 900);
}

TEST(Parameters, KeyValueRoundTrips) {
  Parameters p;
  p.set("smear", "0.99");
  p.set("gamma", "0.123456789012345");
  p.set("resolutions", "3,7");
  p.set("arm", "kinematic");
  const Parameters q = Parameters::fromKeyValue(p.toKeyValue());
  EXPECT_EQ(q.feedback.smear, 0.99);
  EXPECT_EQ(q.agent.gamma, 0.123456789012345);
  EXPECT_EQ(q.tiles.resolutions, (std::vector<int>{3, 7}));
  EXPECT_TRUE(p == q);
}

TEST(Parameters, JsonRoundTrips) {
  Parameters p;
  p.set("lambdaV", "0.55");
  p.set("emgDelaySteps", "20");
  const JsonValue json = p.toJson();
  EXPECT_EQ(json.at("lambdaV").asNumber(), 0.55);
  EXPECT_EQ(json.at("arm").asString(), "kinematic");
  EXPECT_EQ(json.at("resolutions").asArray().size(), 4u);
  EXPECT_TRUE(Parameters::fromJson(parseJson(json.dump())) == p);
}

TEST(Parameters, JsonRoundTripKeepsLargeIntegers) {
  Parameters p;
  p.set("steps", "100000");
  EXPECT_EQ(Parameters::fromJson(parseJson(p.toJson().dump())).steps, 100000);
  p.set("steps", "9007199254740992");  // 2^53, the largest a JSON number keeps exactly
  EXPECT_EQ(Parameters::fromJson(parseJson(p.toJson().dump())).steps, 9007199254740992);
  EXPECT_THROW(p.set("steps", "9007199254740993"), ParameterError);
}

TEST(Parameters, NonFiniteValuesAreInvalid) {
  Parameters p;
  p.set("initialAngleRad", "nan");
  ASSERT_FALSE(p.validate().empty());
  EXPECT_EQ(p.validate().front().rfind("initialAngleRad:", 0), 0u);
}

TEST(Parameters, KeyValueSkipsCommentsAndKeepsDefaults) {
  const Parameters p = Parameters::fromKeyValue("# ablation\n\nsmear=0.5\r\n");
  EXPECT_EQ(p.feedback.smear, 0.5);
  EXPECT_EQ(p.agent.gamma, 0.9);
}

TEST(Parameters, UnknownKeyAndBadValuesThrow) {
  Parameters p;
  EXPECT_THROW(p.set("nosuch", "1"), ParameterError);
  EXPECT_THROW(p.set("gamma", "fast"), ParameterError);
  EXPECT_THROW(p.set("steps", "1.5"), ParameterError);
  EXPECT_THROW(p.set("bias", "maybe"), ParameterError);
  EXPECT_THROW(p.set("resolutions", "5,x"), ParameterError);
  EXPECT_THROW(Parameters::fromKeyValue("gamma 0.9\n"), ParameterError);
  try {
    Parameters::fromKeyValue("smear=0.1\nwho=3\n");
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos);
  }
}

// A name holding a carriage return would not come back unchanged from its own key=value record.
TEST(Parameters, NamesWithControlCharactersAreRefused) {
  Parameters p;
  EXPECT_THROW(p.set("arm", "kinematic\r"), ParameterError);
  EXPECT_THROW(p.set("arm", std::string("kine\0matic", 10)), ParameterError);
  EXPECT_THROW(Parameters::fromKeyValue("arm=kinematic\r\r\n"), ParameterError);
  EXPECT_EQ(Parameters::fromKeyValue("arm=kinematic\r\n").arm, "kinematic");
  EXPECT_EQ(Parameters::fromKeyValue("arm=my arm (v2).json\n").arm, "my arm (v2).json");
}

// The harder task variant is a parameter like any other: set, recorded and read back.
TEST(Parameters, PunishmentIsProportionalByDefaultAndReadsBackAsSet) {
  Parameters p;
  EXPECT_EQ(p.get("punishment"), "proportional");
  EXPECT_EQ(p.get("constantPunishment"), "1");
  p.set("punishment", "constant");
  p.set("constantPunishment", "0.5");
  EXPECT_EQ(p.task.reward.punishment, Punishment::kConstant);
  EXPECT_EQ(p.task.reward.constantPunishment, 0.5);
  EXPECT_EQ(Parameters::fromKeyValue(p.toKeyValue()), p);
  EXPECT_EQ(Parameters::fromJson(parseJson(p.toJson().dump())), p);
  EXPECT_EQ(p.toJson().at("punishment").asString(), "constant");
  EXPECT_THROW(p.set("punishment", "harsh"), ParameterError);
  p.set("constantPunishment", "0");
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_EQ(p.validate()[0].rfind("constantPunishment:", 0), 0u);
}

TEST(Parameters, TrajectoryKindAndSetPointsReadBackAsSet) {
  Parameters p;
  EXPECT_EQ(p.get("trajectory"), "setpoints");
  EXPECT_EQ(p.get("setPoints"), "0.35,0.8,1.22");
  p.set("trajectory", "multi");
  p.set("setPoints", "0.4,1.1,0.7,1.3");
  EXPECT_EQ(p.task.trajectory.kind, TrajectoryKind::kMulti);
  EXPECT_EQ(p.task.trajectory.setPoints, (std::vector<double>{0.4, 1.1, 0.7, 1.3}));
  EXPECT_EQ(Parameters::fromKeyValue(p.toKeyValue()), p);
  EXPECT_EQ(Parameters::fromJson(parseJson(p.toJson().dump())), p);
  EXPECT_EQ(p.toJson().at("trajectory").asString(), "multi");
  EXPECT_EQ(p.toJson().at("setPoints").asArray().size(), 4u);
  p.set("trajectory", "fluid");
  EXPECT_EQ(p.task.trajectory.kind, TrajectoryKind::kFluid);
  EXPECT_THROW(p.set("trajectory", "zigzag"), ParameterError);
  EXPECT_THROW(p.set("setPoints", "0.4,x"), ParameterError);
  EXPECT_TRUE(p.validate().empty());
  p.set("setPoints", "0.4,9");  // beyond the joint's range
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_EQ(p.validate()[0].rfind("setPoints:", 0), 0u);
  p.set("setPoints", "");
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_EQ(p.validate()[0].rfind("setPoints:", 0), 0u);
  p.set("trajectory", "multi");
  p.set("setPoints", "0.7");  // one set point: the target would never move
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_NE(p.validate()[0].find("at least 2"), std::string::npos);
}

TEST(Parameters, FeedbackBudgetIsUnlimitedByDefaultAndNeverNegative) {
  Parameters p;
  EXPECT_EQ(p.get("feedbackBudget"), "0");
  p.set("feedbackBudget", "250");
  EXPECT_EQ(p.feedback.budget, 250);
  EXPECT_EQ(Parameters::fromJson(parseJson(p.toJson().dump())), p);
  p.set("feedbackBudget", "-1");
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_EQ(p.validate()[0].rfind("feedbackBudget:", 0), 0u);
  p.set("feedbackBudget", "0");
  p.set("punishValue", "1");  // the same as rewardValue: a press would not say its button
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_EQ(p.validate()[0].rfind("punishValue:", 0), 0u);
}

TEST(Parameters, TheParticipantSeesTheTargetAndBandButNotTheAgentByDefault) {
  Parameters p;
  EXPECT_EQ(p.get("showTarget"), "true");
  EXPECT_EQ(p.get("showBand"), "true");
  EXPECT_EQ(p.get("showIntent"), "false");
  EXPECT_EQ(p.get("showPlots"), "false");
  p.set("showTarget", "false");
  p.set("showIntent", "1");
  EXPECT_FALSE(p.display.showTarget);
  EXPECT_TRUE(p.display.showIntent);
  EXPECT_EQ(Parameters::fromKeyValue(p.toKeyValue()), p);
  EXPECT_EQ(Parameters::fromJson(parseJson(p.toJson().dump())), p);
  EXPECT_THROW(p.set("showPlots", "maybe"), ParameterError);
}

TEST(Parameters, ValidateNamesEachProblem) {
  Parameters p;
  p.set("smear", "2");
  p.set("jointMinRad", "2");
  p.set("steps", "0");
  const std::vector<std::string> errors = p.validate();
  const auto mentions = [&](const std::string& key) {
    for (const std::string& e : errors)
      if (e.rfind(key + ":", 0) == 0) return true;
    return false;
  };
  EXPECT_TRUE(mentions("smear"));
  EXPECT_TRUE(mentions("jointMinRad"));
  EXPECT_TRUE(mentions("steps"));
  EXPECT_FALSE(mentions("gamma"));
}

// ---- the one reader of parameters files (H)

std::string parametersError(const std::string& text, const std::string& source = "p.txt") {
  try {
    parseParametersText(text, source);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(ParametersFile, ByteOrderMarkIsSkippedInBothFormats) {
  // it read as unknown parameter "\ufeffsteps"
  EXPECT_EQ(parseParametersText("\xEF\xBB\xBFsteps=300\n", "p.txt").steps, 300);
  EXPECT_EQ(Parameters::fromKeyValue("\xEF\xBB\xBFsteps=300\n").steps, 300);
  EXPECT_EQ(parseParametersText("\xEF\xBB\xBF{\"steps\": 300}", "p.json").steps, 300);
}

TEST(ParametersFile, KeyGivenTwiceIsRefusedNamingBothLines) {
  // the last one used to win without a word
  EXPECT_EQ(parametersError("steps=300\n# note\nsmear=0.5\nsteps=400\n"),
            "p.txt line 4, column 1: parameter \"steps\" is set twice (first on line 1)");
  EXPECT_EQ(parametersError("{\"steps\": 300,\n \"steps\": 400}", "p.json"),
            "p.json line 2, column 2: member \"steps\" appears twice (first on line 1)");
}

TEST(ParametersFile, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(parametersError("steps=300\nsmear=lots\n"),
            "p.txt line 2, column 7: parameter smear: cannot read \"lots\"");
  EXPECT_EQ(parametersError("steps=300\nsmaer=0.5\n"),
            "p.txt line 2, column 1: unknown parameter \"smaer\"");
  EXPECT_EQ(parametersError("steps=300\nsmear\n"),
            "p.txt line 2, column 1: expected key=value, found \"smear\"");
  EXPECT_EQ(parametersError("{\"steps\": 300,\n  \"smear\": \"lots\"}", "p.json"),
            "p.json line 2, column 12: parameter smear: cannot read \"lots\"");
  EXPECT_EQ(parametersError("{\"steps\": ", "p.json"),
            "p.json line 1, column 11: unexpected end of text");
}

TEST(ParametersFile, BinaryJunkIsShownEscapedAndCut) {
  const std::string junk = "\x1B[2J\x07\xFF\xFE" + std::string(5000, '\x01');
  // JSON strings may not hold control bytes at all: its junk is the high half
  const std::string jsonJunk = "\xFF\xFE" + std::string(5000, '\xC0');
  const std::pair<std::string, std::string> cases[] = {
      {junk + "=1\n", "\"\\x1B[2J\\x07\\xFF\\xFE\\x01"},
      {"steps=" + junk + "\n", "\"\\x1B[2J\\x07\\xFF\\xFE\\x01"},
      {"{\"" + jsonJunk + "\": 1}", "\"\\xFF\\xFE\\xC0"},
      {"{\"steps\": 1, \"a\x01\": 2}", "control character in a string"},
  };
  for (const auto& [text, shown] : cases) {
    const std::string e = parametersError(text);
    EXPECT_NE(e.find(shown), std::string::npos) << e;
    EXPECT_LT(e.size(), 300u) << "cut, not 5000 bytes: " << e;
    for (const char c : e)
      ASSERT_TRUE(static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7F)
          << e;
  }
}

TEST(ParametersFile, BothFormatsGiveTheSameParameters) {
  Parameters p;
  p.steps = 321;
  p.arm = "simbody";
  p.feedback.smear = 0.25;
  p.tiles.resolutions = {4, 6};
  EXPECT_EQ(parseParametersText(p.toKeyValue(), "p.txt"), p);
  EXPECT_EQ(parseParametersText(p.toJson().dump(), "p.json"), p);
  EXPECT_EQ(detectParametersFormat("  \n{}"), ParametersFormat::kJson);
  EXPECT_EQ(detectParametersFormat("armModel=/tmp/{x}.json\n"), ParametersFormat::kKeyValue);
}

TEST(ParametersFile, KeysNotGivenKeepTheDefaultsPassed) {
  Parameters defaults;
  defaults.arm = "simbody";
  defaults.steps = 77;
  const Parameters p = parseParametersText("{\"steps\": 300}", "p.json", defaults);
  EXPECT_EQ(p.steps, 300);
  EXPECT_EQ(p.arm, "simbody");
}

// LiveMetrics holds a window's worth of values: a windowSteps of 2e9 took 16 GB
TEST(ParametersFile, WindowStepsIsBoundedSoNoNumberDecidesTheMemoryTaken) {
  Parameters p;
  p.task.trajectory.windowSteps = 2000000000;
  const std::vector<std::string> errors = p.validate();
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors.front().rfind("windowSteps:", 0), 0u) << errors.front();
  p.task.trajectory.windowSteps = 1000000;
  p.task.trajectory.rampSteps = 100;
  EXPECT_TRUE(p.validate().empty());
}

// The paper's learner (docs/design.md, "Parameters"): 25 tilings at each of the resolutions
// {5, 8, 12, 20} plus one bias feature, so m = 101 active features out of
// sum 25·(r + 1)^2 + 1; alpha_v = 0.1/m, alpha_mu = alpha_sigma = 0.01/m; gamma = 0.9,
// lambda_w = 0.3, lambda_v = 0.7; sigma floored at 0.01.
TEST(LearnerConfig, IsThePapersActorCriticOverThePapersTiles) {
  const ActorCriticConfig c = learnerConfig(Parameters());
  EXPECT_EQ(c.numFeatures, 25 * (6 * 6 + 9 * 9 + 13 * 13 + 21 * 21) + 1);
  EXPECT_EQ(c.activeFeatures, 101);
  EXPECT_EQ(c.agent.alphaV, 0.1);
  EXPECT_EQ(c.agent.alphaMu, 0.01);
  EXPECT_EQ(c.agent.alphaSigma, 0.01);
  EXPECT_EQ(c.agent.gamma, 0.9);
  EXPECT_EQ(c.agent.lambdaW, 0.3);
  EXPECT_EQ(c.agent.lambdaV, 0.7);
  EXPECT_EQ(c.agent.sigmaFloor, 0.01);
}

TEST(LearnerConfig, TheAgentStepsByAlphaOverTheActiveFeatures) {
  // from zero weights, reward 1: delta = 1 and e_v = 1, so each active v grows by alpha_v / m
  ActorCritic agent(learnerConfig(Parameters()));
  const int x[] = {0, 7, 18175}, next[] = {1, 2, 3};
  agent.update(x, 3, 0.0, agent.policy(x, 3), 1.0, next, 3);
  EXPECT_DOUBLE_EQ(agent.v()[7], 0.1 / 101);
  EXPECT_EQ(agent.v()[1], 0.0);
}

TEST(LearnerConfig, FollowsTheParameters) {
  Parameters p;
  p.tiles = {10, {4}, false};  // 10 tilings of 5 x 5 tiles, no bias
  p.agent.gamma = 0.5;
  p.agent.alphaV = 0.2;
  const ActorCriticConfig c = learnerConfig(p);
  EXPECT_EQ(c.numFeatures, 10 * 5 * 5);
  EXPECT_EQ(c.activeFeatures, 10);
  EXPECT_EQ(c.agent.gamma, 0.5);
  EXPECT_EQ(c.agent.alphaV, 0.2);
  EXPECT_EQ(c.agent.lambdaV, 0.7);  // the rest keep the paper's values
}

}  // namespace
}  // namespace acrl

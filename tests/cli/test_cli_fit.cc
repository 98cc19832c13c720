// acrl-cli fit-participant: the population file it writes for a demo study's participant, that a
// demo study of that twin gives the same twin again, and its refusals (an existing file, an
// unknown participant, a participant without runs, a missing database).
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/analysis/participant_fit.h"
#include "core/human/population.h"
#include "core/io/text_file.h"
#include "core/store/study_database.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {

namespace fs = std::filesystem;

class CliFit : public ::testing::Test {
 protected:
  int cli(const std::string& command, const std::string& args) {
    const std::string line = "'" + std::string(ACRL_CLI_PATH) + "' " + command + " " + args +
                             " >'" + path("out.txt") + "' 2>'" + path("err.txt") + "'";
    const int status = std::system(line.c_str());
    m_out = readTextFile(path("out.txt"));
    m_err = readTextFile(path("err.txt"));
    return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  int fit(const std::string& args) { return cli("fit-participant", args); }
  std::string path(const std::string& name) const { return (m_dir.path() / name).string(); }
  std::string arg(const std::string& name) const { return "'" + path(name) + "'"; }

  // a demo study of two simulated participants; returns the first one's code
  std::string demoStudy() {
    EXPECT_EQ(cli("demo-study",
                  "--db " + arg("demo.sqlite") + " --participants 2 --seeds 0 --steps 2400"),
              0)
        << m_err;
    const store::StudyDatabase db(path("demo.sqlite"), store::StudyDatabase::OpenFor::kReading);
    return db.participants(db.studies().at(0).id).at(0).code;
  }

  test::TempDir m_dir{"cli-fit"};
  std::string m_out, m_err;
};

TEST_F(CliFit, WritesTheParticipantsTwinAsAPopulationOfOne) {
  const std::string code = demoStudy();
  ASSERT_EQ(
      fit("--db " + arg("demo.sqlite") + " --participant " + code + " --out " + arg("twin.json")),
      0)
      << m_err;
  const human::Population twin = human::parsePopulation(readTextFile(path("twin.json")), "twin");
  EXPECT_EQ(twin.name, "twin-" + code);
  EXPECT_NE(twin.description.find(code), std::string::npos) << twin.description;
  // the file holds the fit of the participant's runs, parameter by parameter
  const store::StudyDatabase db(path("demo.sqlite"), store::StudyDatabase::OpenFor::kReading);
  const analysis::ParticipantFit expected =
      analysis::fitParticipant(analysis::loadParticipantRuns(db, code));
  ASSERT_TRUE(expected.control && expected.feedback);
  EXPECT_EQ(
      human::parsePopulation(
          human::populationJson(human::populationOf(expected.params, "twin-" + code)), "expected")
          .control,
      twin.control);
  ASSERT_EQ(twin.feedbackStyles.size(), 1u);
  EXPECT_EQ(twin.feedbackStyles[0].feedback.at("pressesPerStep").value,
            expected.params.feedback.pressesPerStep);
  // it says what it estimated and what it kept
  const auto lineOf = [this](const std::string& key) {
    const std::size_t at = m_out.find("  " + key + " ");
    return at == std::string::npos ? std::string() : m_out.substr(at, m_out.find('\n', at) - at);
  };
  EXPECT_NE(lineOf("control.delayMeanSteps").find("estimated"), std::string::npos) << m_out;
  EXPECT_NE(lineOf("feedback.pressesPerStep").find("estimated"), std::string::npos) << m_out;
  for (const std::string& key : expected.kept)
    EXPECT_NE(lineOf(key).find("kept (the model's default)"), std::string::npos) << m_out;

  // --name names it
  ASSERT_EQ(fit("--db " + arg("demo.sqlite") + " --participant " + code + " --out " +
                arg("named.json") + " --name pilot-twin"),
            0)
      << m_err;
  EXPECT_EQ(human::parsePopulation(readTextFile(path("named.json")), "named").name, "pilot-twin");
}

TEST_F(CliFit, ATwinPilotedInADemoStudyIsFittedAgainToItself) {
  ASSERT_EQ(cli("demo-study", "--db " + arg("first.sqlite") + " --participants 1 --seeds 0"), 0)
      << m_err;
  const auto firstCode = [this](const std::string& file) {
    const store::StudyDatabase db(path(file), store::StudyDatabase::OpenFor::kReading);
    return db.participants(db.studies().at(0).id).at(0).code;
  };
  ASSERT_EQ(fit("--db " + arg("first.sqlite") + " --participant " + firstCode("first.sqlite") +
                " --out " + arg("twin.json")),
            0)
      << m_err;
  // the twin as the population of a new demo study, and its own twin
  ASSERT_EQ(cli("demo-study", "--db " + arg("again.sqlite") + " --population " + arg("twin.json") +
                                  " --participants 1 --seeds 0"),
            0)
      << m_err;
  ASSERT_EQ(fit("--db " + arg("again.sqlite") + " --participant " + firstCode("again.sqlite") +
                " --out " + arg("again.json")),
            0)
      << m_err;
  const auto read = [this](const std::string& file) {
    const human::Population p = human::parsePopulation(readTextFile(path(file)), file);
    return std::make_pair(p.control.at("delayMeanSteps").value,
                          p.feedbackStyles.at(0).feedback.at("pressesPerStep").value);
  };
  const auto [delay, rate] = read("twin.json");
  const auto [delayAgain, rateAgain] = read("again.json");
  EXPECT_NEAR(delayAgain, delay, 2.0);
  EXPECT_NEAR(rateAgain, rate, 0.1 * rate);
}

TEST_F(CliFit, AnExistingFileIsKeptWithoutForce) {
  const std::string code = demoStudy();
  { std::ofstream(path("mine.json")) << "my own file\n"; }
  const std::string args =
      "--db " + arg("demo.sqlite") + " --participant " + code + " --out " + arg("mine.json");
  EXPECT_EQ(fit(args), 2);
  EXPECT_EQ(readTextFile(path("mine.json")), "my own file\n");
  EXPECT_NE(m_err.find("--force"), std::string::npos) << m_err;
  EXPECT_EQ(fit(args + " --force"), 0) << m_err;
  EXPECT_NO_THROW(human::parsePopulation(readTextFile(path("mine.json")), "mine"));
  // a folder is never replaced
  fs::create_directory(path("folder"));
  EXPECT_EQ(fit("--db " + arg("demo.sqlite") + " --participant " + code + " --out " +
                arg("folder") + " --force"),
            2);
  EXPECT_TRUE(fs::is_directory(path("folder")));
}

TEST_F(CliFit, AnUnknownParticipantOrOneWithoutRunsIsRefused) {
  demoStudy();
  EXPECT_EQ(fit("--db " + arg("demo.sqlite") + " --participant P-NONE --out " + arg("t.json")), 2);
  EXPECT_NE(m_err.find("has no participant P-NONE"), std::string::npos) << m_err;
  EXPECT_FALSE(fs::exists(path("t.json")));

  std::string waiting;  // enrolled, no run yet
  {
    store::StudyDatabase db(path("demo.sqlite"));
    waiting = db.enrolParticipant(db.studies().at(0).id).code;
  }
  EXPECT_EQ(
      fit("--db " + arg("demo.sqlite") + " --participant " + waiting + " --out " + arg("t.json")),
      2);
  EXPECT_NE(m_err.find("nothing to fit"), std::string::npos) << m_err;
  EXPECT_FALSE(fs::exists(path("t.json")));
}

TEST_F(CliFit, AMissingDatabaseIsNotCreated) {
  EXPECT_EQ(fit("--db " + arg("missing.sqlite") + " --participant P-ABCD --out " + arg("t.json")),
            1);
  EXPECT_NE(m_err.find("missing.sqlite: no such file"), std::string::npos) << m_err;
  EXPECT_FALSE(fs::exists(path("missing.sqlite")));
  EXPECT_FALSE(fs::exists(path("t.json")));
  EXPECT_EQ(fit("--participant P-ABCD --out " + arg("t.json")), 2);  // no --db
  EXPECT_NE(m_err.find("--db is required"), std::string::npos) << m_err;
}

}  // namespace
}  // namespace acrl

// acrl-cli render, driven as a user would: PNG files, refusal to overwrite, logged steps.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class CliRender : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("acrl-render-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  int cli(const std::string& args) {
    const std::string cmd = std::string(ACRL_CLI_PATH) + " " + args + " >" +
                            (dir_ / "out.txt").string() + " 2>" + (dir_ / "err.txt").string();
    return WEXITSTATUS(std::system(cmd.c_str()));
  }
  std::string err() { return slurp(dir_ / "err.txt"); }
  std::string path(const std::string& name) { return (dir_ / name).string(); }

  fs::path dir_;
};

// width and height from a PNG's IHDR chunk
std::pair<int, int> pngSize(const std::string& png) {
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

TEST_F(CliRender, WritesAPngOfTheRequestedSize) {
  ASSERT_EQ(
      cli("render --left 0.6 --right 1.2 --out " + path("a.png") + " --width 320 --height 200"), 0)
      << err();
  const std::string png = slurp(path("a.png"));
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(pngSize(png), std::make_pair(320, 200));
  EXPECT_FALSE(fs::exists(path("a.png.partial")));
}

TEST_F(CliRender, DifferentAnglesGiveDifferentImages) {
  ASSERT_EQ(cli("render --left 0.3 --right 0.3 --no-text --out " + path("a.png")), 0) << err();
  ASSERT_EQ(cli("render --left 1.3 --right 0.3 --no-text --out " + path("b.png")), 0) << err();
  EXPECT_NE(slurp(path("a.png")), slurp(path("b.png")));
}

TEST_F(CliRender, RefusesToOverwriteWithoutForce) {
  std::ofstream(path("keep.png")) << "precious";
  EXPECT_EQ(cli("render --left 0.6 --out " + path("keep.png")), 2);
  EXPECT_NE(err().find("--force"), std::string::npos) << err();
  EXPECT_EQ(slurp(path("keep.png")), "precious");
  EXPECT_EQ(cli("render --left 0.6 --force --out " + path("keep.png")), 0) << err();
  EXPECT_EQ(slurp(path("keep.png")).substr(1, 3), "PNG");
}

TEST_F(CliRender, AStepOfALoggedRunShowsThatStepsAngles) {
  ASSERT_EQ(cli("batch --conditions simC --runs 1 --steps 60 --out " + path("b")), 0) << err();
  // the row of step 42, read independently of the renderer
  std::ifstream csv(path("b/runs/simC-seed1.csv"));
  std::string line, learner, target;
  std::getline(csv, line);  // header: step,time_s,target_rad,learner_rad,...
  while (std::getline(csv, line)) {
    std::stringstream fields(line);
    std::string step, time;
    std::getline(fields, step, ',');
    std::getline(fields, time, ',');
    std::getline(fields, target, ',');
    std::getline(fields, learner, ',');
    if (step == "42") break;
  }
  ASSERT_FALSE(learner.empty());
  ASSERT_EQ(cli("render --run " + path("b/runs/simC-seed1.csv") + " --step 42 --no-text --out " +
                path("run.png")),
            0)
      << err();
  ASSERT_EQ(cli("render --left " + learner + " --right " + target + " --target " + target +
                " --no-text --out " + path("angles.png")),
            0)
      << err();
  EXPECT_EQ(slurp(path("run.png")), slurp(path("angles.png")));
}

TEST_F(CliRender, AMissingStepIsAUsageError) {
  ASSERT_EQ(cli("batch --conditions simC --runs 1 --steps 20 --out " + path("b")), 0) << err();
  EXPECT_EQ(
      cli("render --run " + path("b/runs/simC-seed1.csv") + " --step 500 --out " + path("x.png")),
      2);
  EXPECT_NE(err().find("no step 500"), std::string::npos) << err();
  EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(CliRender, ABadRobotModelIsNamed) {
  std::ofstream(path("arms.json")) << "{\"format\": \"acrl-arm-model\", \"version\": 1";
  EXPECT_EQ(cli("render --left 0.5 --model " + path("arms.json") + " --out " + path("x.png")), 2);
  EXPECT_NE(err().find("arms.json"), std::string::npos) << err();
  EXPECT_NE(err().find("malformed"), std::string::npos) << err();
}

TEST_F(CliRender, NeedsAnglesOrARun) {
  EXPECT_EQ(cli("render --out " + path("x.png")), 2);
  EXPECT_EQ(cli("render --left abc --out " + path("x.png")), 2);
  EXPECT_EQ(cli("render --run nothing.csv --out " + path("x.png")), 2);
}

}  // namespace

// "nan" compared false with both bounds of the angle's range and was drawn; "inf" was refused
TEST_F(CliRender, NonFiniteAnglesAreRefusedAlike) {
  for (const std::string bad : {"nan", "-nan", "NaN", "inf", "-inf", "1e999"}) {
    EXPECT_EQ(cli("render --left " + bad + " --out " + path("x.png")), 2) << bad;
    EXPECT_NE(err().find("--left must be a finite number"), std::string::npos)
        << bad << ": " << err();
    EXPECT_EQ(cli("render --left 0.5 --right " + bad + " --out " + path("x.png")), 2) << bad;
    EXPECT_EQ(cli("render --left 0.5 --target " + bad + " --out " + path("x.png")), 2) << bad;
  }
  EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(CliRender, AJunkArgumentIsEchoedEscaped) {
  EXPECT_EQ(cli("render --left \"$(printf '\\033[2J\\377')\" --out " + path("x.png")), 2);
  EXPECT_NE(err().find("\"\\x1B[2J\\xFF\""), std::string::npos) << err();
  for (const char c : err()) EXPECT_FALSE(c == '\x1b' || static_cast<unsigned char>(c) >= 0x80);
}

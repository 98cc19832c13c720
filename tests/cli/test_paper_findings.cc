// The issue's "done when": a demo study of 13 participants of the paper2017 population, and its
// report, show the paper's qualitative findings (docs/design.md section 3.8, The human model), each
// checked here from the report's per_run.csv as a researcher would read it: acrl-cli demo-study
// --population paper2017 --participants 13 --db D, then acrl-cli report --db D --out R.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/io/csv.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& text) { return "'" + text + "'"; }

// `acrl-cli ARGS`: its exit status, stderr in `err`.
int cli(const std::string& args, const fs::path& dir, std::string& err) {
  const fs::path errFile = dir / "stderr.txt";
  const std::string command = quoted(ACRL_CLI_PATH) + " " + args + " >/dev/null 2>" +
                              quoted(errFile.string()) + " </dev/null";
  const int status = std::system(command.c_str());
  err = readTextFile(errFile);
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// per_run.csv's rows of the participants: participant -> condition -> column -> cell.
using Row = std::map<std::string, std::string>;
using Runs = std::map<std::string, std::map<std::string, Row>>;

double number(const Row& row, const std::string& column) {
  const auto v = parseDouble(row.at(column));
  EXPECT_TRUE(v.has_value()) << column << " = \"" << row.at(column) << "\"";
  return v.value_or(-1.0);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

// About 20 steps (660 ms) from a set-point change to the participant's answer: Fig. 2.
void reactionDelayInC(const Runs& runs) {
  std::vector<double> delays;
  for (const auto& [participant, own] : runs)
    delays.push_back(number(own.at("C"), "reaction_delay_steps"));
  const double m = median(delays);
  EXPECT_GE(m, 15.0) << "median reaction delay in C";
  EXPECT_LE(m, 25.0) << "median reaction delay in C";
}

// Fig. 6: two feedback styles, one group under 400 presses per run and one over.
void twoFeedbackStylesInF(const Runs& runs) {
  int under = 0, over = 0;
  for (const auto& [participant, own] : runs) {
    const double presses = number(own.at("F"), "feedback_count");
    under += presses < 400;
    over += presses > 400;
  }
  EXPECT_GE(under, 2) << "participants under 400 presses in F";
  EXPECT_GE(over, 2) << "participants over 400 presses in F";
}

// Doing both at once costs feedback: fewer presses in C+F than in F for most participants...
void sparserFeedbackInCf(const Runs& runs) {
  int fewer = 0;
  for (const auto& [participant, own] : runs)
    fewer += number(own.at("CF"), "feedback_count") < number(own.at("F"), "feedback_count");
  EXPECT_GE(fewer, 9) << "participants with fewer presses in C+F than in F";
}

// ... and control: a larger EMG error in C+F than in C for most (Fig. 5).
void noisierControlInCf(const Runs& runs) {
  int larger = 0;
  for (const auto& [participant, own] : runs)
    larger += number(own.at("CF"), "emg_error") > number(own.at("C"), "emg_error");
  EXPECT_GE(larger, 8) << "participants with a larger EMG error in C+F than in C";
}

// Fig. 3: feedback drops while the target moves. Per feedback condition, the median over its
// runs of the presses per step while the target moves is below that at rest, and so is most
// participants' own.
void fewerPressesWhileTheTargetMoves(const Runs& runs) {
  for (const char* condition : {"CF", "F"}) {
    std::vector<double> moving, rest;
    int lower = 0;
    for (const auto& [participant, own] : runs) {
      moving.push_back(number(own.at(condition), "presses_moving_per_step"));
      rest.push_back(number(own.at(condition), "presses_rest_per_step"));
      lower += moving.back() < rest.back();
    }
    EXPECT_LT(median(moving), median(rest)) << condition << ": presses per step, moving vs rest";
    EXPECT_GE(lower, 9) << condition << ": participants pressing less while the target moves";
  }
}

// One test, so that the study (about 40 runs of 10400 steps) is made once.
TEST(PaperFindings, APaper2017DemoStudysReportShowsThePapersFindings) {
  const test::TempDir dir("acrl-paper-findings");
  const fs::path db = dir.path() / "D.sqlite", report = dir.path() / "R";
  std::string err;
  ASSERT_EQ(cli("demo-study --population paper2017 --participants 13 --db " + quoted(db.string()),
                dir.path(), err),
            0)
      << err;
  ASSERT_EQ(cli("report --db " + quoted(db.string()) + " --out " + quoted(report.string()),
                dir.path(), err),
            0)
      << err;
  const CsvTable t = readCsvFile((report / "per_run.csv").string());
  Runs runs;
  for (const auto& cells : t.rows) {
    Row row;
    for (std::size_t c = 0; c < t.header.size(); ++c) row[t.header[c]] = cells[c];
    if (!row["participant"].empty()) runs[row["participant"]][row["condition"]] = row;
  }
  ASSERT_EQ(runs.size(), 13u);
  for (const auto& [participant, own] : runs) ASSERT_EQ(own.size(), 3u) << participant;
  reactionDelayInC(runs);
  twoFeedbackStylesInF(runs);
  sparserFeedbackInCf(runs);
  noisierControlInCf(runs);
  fewerPressesWhileTheTargetMoves(runs);
}

}  // namespace
}  // namespace acrl

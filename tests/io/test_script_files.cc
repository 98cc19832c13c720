// The press and control-script CSVs of acrl-cli batch (core/signals/script_files.h): a
// byte-order mark is skipped, errors name file, line and column, junk is shown escaped.
#include "core/signals/script_files.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/io/csv.h"

namespace acrl {
namespace {

std::string csvError(const std::function<void()>& parse) {
  try {
    parse();
  } catch (const CsvError& e) {
    return e.what();
  }
  return "";
}

TEST(ScriptFiles, PressesReadWithAByteOrderMarkAndCrlf) {
  // Excel's "CSV UTF-8": the first column read as "\xEF\xBB\xBFstep" and was not found
  const auto presses =
      parsePressCsv("\xEF\xBB\xBFstep,button\r\n3,reward\r\n9,punish\r\n", "p.csv");
  ASSERT_EQ(presses.size(), 2u);
  EXPECT_EQ(presses[0].step, 3);
  EXPECT_TRUE(presses[0].reward);
  EXPECT_EQ(presses[1].step, 9);
  EXPECT_FALSE(presses[1].reward);
}

TEST(ScriptFiles, ABadPressNamesLineAndColumnWithTheFieldEscaped) {
  EXPECT_EQ(csvError([] { parsePressCsv("step,button\n1,reward\n2,\x1B[2Jpunish\n", "p.csv"); }),
            "p.csv line 3, column 2: button \"\\x1B[2Jpunish\": expected reward or punish");
  EXPECT_EQ(csvError([] { parsePressCsv("button,step\nreward,-4\n", "p.csv"); }),
            "p.csv line 2, column 2: step \"-4\": expected a whole number >= 0");
  EXPECT_EQ(
      csvError([] { parsePressCsv("step,button,step\n1,reward,1\n", "p.csv"); }),
      "p.csv line 1, column 3: column \"step\" appears twice in the header (first as column 1)");
}

TEST(ScriptFiles, ControlScriptReadsItsSignalColumn) {
  const auto v = parseControlScriptCsv("\xEF\xBB\xBFtime,signal\n0,0.25\n1,0.5\n", "c.csv");
  EXPECT_EQ(v, (std::vector<double>{0.25, 0.5}));
}

TEST(ScriptFiles, ANonFiniteSignalNamesLineAndColumn) {
  EXPECT_EQ(csvError([] { parseControlScriptCsv("time,signal\n0,0.1\n1,nan\n", "c.csv"); }),
            "c.csv line 3, column 2: signal \"nan\": expected a finite number");
  const std::string junk = csvError(
      [] { parseControlScriptCsv("signal\n" + std::string(5000, '\xFF') + "\n", "c.csv"); });
  EXPECT_LT(junk.size(), 300u);
  for (const char c : junk) ASSERT_LT(static_cast<unsigned char>(c), 0x80) << junk;
}

// a step number sizes nothing: the presses are as many as the rows
TEST(ScriptFiles, AHugeStepTakesNoMoreMemoryThanASmallOne) {
  const auto presses = parsePressCsv("step,button\n9223372036854775807,reward\n", "p.csv");
  ASSERT_EQ(presses.size(), 1u);
  EXPECT_EQ(presses[0].step, 9223372036854775807LL);
}

}  // namespace
}  // namespace acrl

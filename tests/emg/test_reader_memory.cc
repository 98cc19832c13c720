// No reader's memory grows with a number in its input, only with the input's size: each reader
// is given a short text holding a huge count, index, rate or size, and either refuses it or
// returns a result that takes about as much memory as the text (measured with mallinfo2, the
// heap in use while the result is alive). A jump of 1e9 in a raw log's sample_index once grew
// acrl-cli emg past 2.7 GB.
#include <malloc.h>

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/emg/myo_readings_file.h"
#include "core/emg/raw_emg_file.h"
#include "core/io/csv.h"
#include "core/io/json.h"
#include "core/robot/arm_model.h"
#include "core/signals/script_files.h"
#include "core/study/parameters.h"

namespace acrl {
namespace {

constexpr std::size_t kSlackBytes = 1 << 20;  // a result of a short text stays far below 1 MB

std::size_t heapInUse() { return mallinfo2().uordblks; }

// Runs `parse` (which keeps its result alive inside) and returns the heap it grew by; a
// refusal (any exception) counts as none.
std::size_t growthOf(const std::function<void()>& parse, bool* refused) {
  const std::size_t before = heapInUse();
  std::size_t peak = before;
  *refused = false;
  try {
    parse();
  } catch (const std::exception&) {
    *refused = true;
  }
  peak = std::max(peak, heapInUse());
  return peak - before;
}

const std::string kRawHead =
    "# acrl raw-emg 1\n# sample_rate_hz: 200\n" + std::string(kRawEmgColumns) + "\n";

TEST(ReaderMemory, RawEmgLogWithAHugeIndexOrRateIsRefused) {
  for (const std::string& text :
       {kRawHead + "0,0,1,2,3,4,5,6,7,8\n1000000000,5000000,1,2,3,4,5,6,7,8\n",
        kRawHead + "1000000000000000,5000000000000,1,2,3,4,5,6,7,8\n",
        "# acrl raw-emg 1\n# sample_rate_hz: 1e12\n" + std::string(kRawEmgColumns) +
            "\n0,0,1,2,3,4,5,6,7,8\n60000000000000,60,1,2,3,4,5,6,7,8\n"}) {
    bool refused = false;
    const std::size_t grown = growthOf([&] { parseRawEmg(text, "r.csv"); }, &refused);
    EXPECT_TRUE(refused) << text;
    EXPECT_LT(grown, kSlackBytes);
  }
}

TEST(ReaderMemory, RawEmgLogWithTheLongestGapItMayHoldStaysSmall) {
  bool refused = true;
  EmgRecording rec;
  const std::size_t grown = growthOf(
      [&] {
        rec = parseRawEmg(kRawHead + "0,0,1,2,3,4,5,6,7,8\n12001,60.005,1,2,3,4,5,6,7,8\n", "r");
      },
      &refused);
  EXPECT_FALSE(refused);
  EXPECT_EQ(rec.samples.size(), 2u);
  EXPECT_LT(grown, kSlackBytes);
}

TEST(ReaderMemory, MyoReadingsWithAHugeLabelIsRefused) {
  bool refused = false;
  growthOf([&] { parseMyoReadings("1,2,3,4,5,6,7,8,9223372036854775807\n", "m.txt"); }, &refused);
  EXPECT_TRUE(refused);
}

TEST(ReaderMemory, ParametersWithHugeSizesParseSmallAndAreRefusedByValidate) {
  for (const std::string& text :
       {std::string("steps=9223372036854775807\n"), std::string("windowSteps=2000000000\n"),
        std::string("numTilings=1000\nresolutions=1000,1000,1000\n"),
        std::string("{\"windowSteps\": 2000000000, \"steps\": 1e18}")}) {
    bool refused = true;
    Parameters p;
    const std::size_t grown = growthOf([&] { p = parseParametersText(text, "p"); }, &refused);
    EXPECT_LT(grown, kSlackBytes) << text;
    if (!refused) {
      EXPECT_FALSE(p.validate().empty()) << text;
    }
  }
}

TEST(ReaderMemory, PressAndControlScriptsTakeARowPerRow) {
  bool refused = true;
  std::vector<ScriptedPress> presses;
  const std::size_t grown = growthOf(
      [&] { presses = parsePressCsv("step,button\n9223372036854775807,reward\n", "p.csv"); },
      &refused);
  EXPECT_FALSE(refused);
  EXPECT_EQ(presses.size(), 1u);
  EXPECT_LT(grown, kSlackBytes);
  growthOf([&] { parseControlScriptCsv("signal\n1e308\n", "c.csv"); }, &refused);
  EXPECT_FALSE(refused);
}

TEST(ReaderMemory, ModelAndJsonWithHugeNumbersOrDepthAreRefused) {
  bool refused = false;
  growthOf([&] { ArmModel::parse("{\"format\": \"acrl-arm-model\", \"version\": 1e308}", "m"); },
           &refused);
  EXPECT_TRUE(refused);
  const std::size_t grown =
      growthOf([&] { parseJson(std::string(100000, '[') + std::string(100000, ']')); }, &refused);
  EXPECT_TRUE(refused) << "nesting is bounded";
  EXPECT_LT(grown, kSlackBytes);
}

}  // namespace
}  // namespace acrl

// libFuzzer target for the press CSV that `acrl-cli batch --presses FILE` reads (parsePressCsv,
// core/signals/script_files.h): columns `step` and `button`, one scripted press per row. An
// accepted file's presses are whole steps >= 0, one per row, and survive being written back.
#include <string>

#include "core/io/csv.h"
#include "core/signals/script_files.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<acrl::ScriptedPress> presses;
  if (!acrl::fuzz::accepts(
          [&] { presses = acrl::parsePressCsv(acrl::fuzz::text(data, size), "fuzz.csv"); }))
    return 0;
  std::string again = "step,button\n";
  for (const acrl::ScriptedPress& p : presses) {
    acrl::fuzz::require(p.step >= 0);
    again += std::to_string(p.step) + (p.reward ? ",reward\n" : ",punish\n");
  }
  const std::vector<acrl::ScriptedPress> reread = acrl::parsePressCsv(again, "again.csv");
  acrl::fuzz::require(reread.size() == presses.size());
  for (std::size_t i = 0; i < presses.size(); ++i)
    acrl::fuzz::require(reread[i].step == presses[i].step && reread[i].reward == presses[i].reward);
  return 0;
}

// libFuzzer target for the control script that `acrl-cli batch --control-script FILE` reads
// (parseControlScriptCsv, core/signals/script_files.h): a `signal` column, one control value per
// step. An accepted script's values are finite and read back exactly from the shortest text
// that the project writes for them.
#include <cmath>
#include <string>

#include "core/io/number_format.h"
#include "core/signals/script_files.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<double> signal;
  if (!acrl::fuzz::accepts(
          [&] { signal = acrl::parseControlScriptCsv(acrl::fuzz::text(data, size), "fuzz.csv"); }))
    return 0;
  std::string again = "signal\n";
  for (const double v : signal) {
    acrl::fuzz::require(std::isfinite(v));
    again += acrl::formatDouble(v) + "\n";
  }
  const std::vector<double> reread = acrl::parseControlScriptCsv(again, "again.csv");
  acrl::fuzz::require(reread == signal);
  return 0;
}

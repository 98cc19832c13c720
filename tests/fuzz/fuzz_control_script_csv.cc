// libFuzzer target for the control script that `acrl-cli batch --control-script FILE` reads: a
// `signal` column, one control value per step. The reading mirrors readControlScript() in
// app/cli/batch_command.cc (an internal function of the command; the CSV reader and the number
// parser it is made of are the project's core/io): every signal is a finite number.
#include <cmath>

#include "tests/fuzz/fuzz_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  acrl::CsvTable table;
  if (!acrl::fuzz::readTable(data, size, table)) return 0;
  std::size_t col = 0;
  if (!acrl::fuzz::accepts([&] { col = table.column("signal", "fuzz.csv"); })) return 0;
  for (const auto& row : table.rows) {
    const auto value = acrl::parseDouble(row[col]);
    if (!value || !std::isfinite(*value)) return 0;
    acrl::fuzz::checkNumber(*value);
  }
  return 0;
}

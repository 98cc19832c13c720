// libFuzzer target for the press CSV that `acrl-cli batch --presses FILE` reads: columns `step`
// and `button`, one scripted press per row. The reading mirrors readPresses() in
// app/cli/batch_command.cc (an internal function of the command; the CSV reader and the number
// parser it is made of are the project's core/io): a step is an integer >= 0, a button is
// `reward` or `punish`.
#include <cmath>

#include "tests/fuzz/fuzz_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  acrl::CsvTable table;
  if (!acrl::fuzz::readTable(data, size, table)) return 0;
  std::size_t stepCol = 0, buttonCol = 0;
  if (!acrl::fuzz::accepts([&] {
        stepCol = table.column("step", "fuzz.csv");
        buttonCol = table.column("button", "fuzz.csv");
      }))
    return 0;
  for (const auto& row : table.rows) {
    const auto step = acrl::parseInt(row[stepCol]);
    if (!step || *step < 0 || (row[buttonCol] != "reward" && row[buttonCol] != "punish")) return 0;
    const auto again = acrl::parseInt(std::to_string(*step));
    acrl::fuzz::require(again && *again == *step);
  }
  return 0;
}

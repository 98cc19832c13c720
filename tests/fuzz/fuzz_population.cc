// libFuzzer target for the population reader (parsePopulation, the files of demo-study
// --population and of fit-participant).
//
// Besides the sanitizers' checks: a population that was read is written back (populationJson)
// to a text that reads again to the same population, and participants can be drawn from it.
#include "core/human/population.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = acrl::fuzz::text(data, size);
  acrl::human::Population population;
  if (acrl::fuzz::accepts([&] { population = acrl::human::parsePopulation(text, "fuzz.json"); })) {
    const std::string written = acrl::human::populationJson(population);
    acrl::fuzz::require(acrl::human::parsePopulation(written, "written.json") == population);
    acrl::fuzz::require(acrl::human::drawParticipants(population, 3, 7).size() == 3u);
  }
  return 0;
}

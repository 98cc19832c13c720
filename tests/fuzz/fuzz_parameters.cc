// libFuzzer target for the parameters reader, both of its formats: key=value lines
// (Parameters::fromKeyValue) and JSON (Parameters::fromJson), and liveParameters(), which picks
// between them as the studio does for a parameters file.
//
// Besides the sanitizers' checks: parameters that were read are readable back from their own
// record, in both formats, unchanged (a run is reproducible from its record), and validate()
// answers for any of them.
#include "core/io/json.h"
#include "core/study/live_parameters.h"
#include "core/study/parameters.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using acrl::Parameters;
using acrl::fuzz::require;

void checkRecord(const Parameters& p) {
  (void)p.validate();
  require(Parameters::fromKeyValue(p.toKeyValue()) == p);
  require(Parameters::fromJson(acrl::parseJson(p.toJson().dump(0))) == p);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = acrl::fuzz::text(data, size);
  Parameters p;
  if (acrl::fuzz::accepts([&] { p = Parameters::fromKeyValue(text); })) checkRecord(p);
  if (acrl::fuzz::accepts([&] { p = Parameters::fromJson(acrl::parseJson(text)); })) checkRecord(p);
  if (acrl::fuzz::accepts([&] { p = acrl::liveParameters(text); })) checkRecord(p);
  acrl::fuzz::accepts([&] { (void)acrl::setsParameter(text, "arm"); });
  return 0;
}

#include "core/study/participant_code.h"

#include "core/random/rng.h"

namespace acrl {
namespace {

// digits and consonants that cannot be misread for one another when written by hand
constexpr char kAlphabet[] = "34679CDFGHJKMNPQRTVWXY";
constexpr std::uint64_t kAlphabetSize = sizeof(kAlphabet) - 1;
constexpr int kLength = 4;

}  // namespace

std::string participantCode(std::uint64_t studySeed, std::int64_t participantIndex, int attempt) {
  const std::uint64_t seed =
      mixSeed(mixSeed(studySeed, static_cast<std::uint64_t>(participantIndex)),
              static_cast<std::uint64_t>(attempt));
  Rng rng(seed, RngStream::kParticipantCode);
  std::string code = "P-";
  for (int i = 0; i < kLength; ++i) code += kAlphabet[rng.below(kAlphabetSize)];
  return code;
}

bool isParticipantCode(const std::string& text) {
  if (text.size() != 2 + kLength || text.compare(0, 2, "P-") != 0) return false;
  for (std::size_t i = 2; i < text.size(); ++i) {
    bool known = false;
    for (std::uint64_t k = 0; k < kAlphabetSize; ++k) known |= text[i] == kAlphabet[k];
    if (!known) return false;
  }
  return true;
}

}  // namespace acrl

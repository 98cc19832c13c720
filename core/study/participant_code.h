#pragma once

#include <cstdint>
#include <string>

namespace acrl {

/// A participant's pseudonymous code, "P-" and four characters from an alphabet without look-
/// alikes (no 0/O, 1/I/L, 2/Z, 5/S, 8/B) and without vowels, so that no code spells a word or
/// a person's initials: for example "P-7KXR". Drawn from the study seed and the participant's
/// index plus `attempt` (the caller retries with the next attempt when a code is taken).
std::string participantCode(std::uint64_t studySeed, std::int64_t participantIndex,
                            int attempt = 0);

/// True for text of participantCode()'s form.
bool isParticipantCode(const std::string& text);

}  // namespace acrl

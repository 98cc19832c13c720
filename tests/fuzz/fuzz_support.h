#pragma once

// What every reader's fuzz target shares: the input as text, and the contract a reader keeps.
// A reader may refuse an input only with one of its documented errors, all of which derive from
// std::runtime_error (ParameterError, JsonError, ArmModelError, EmgFileError, CsvError,
// FileError); anything else escaping it (std::out_of_range, std::bad_alloc, a crash, a hang, a
// sanitizer report, memory that grows with a number in the input) fails the target.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace acrl::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A property of an accepted input that does not hold: a bug, reported as a crash.
inline void require(bool condition) {
  if (!condition) std::abort();
}

/// Runs `read`; a documented refusal is a normal outcome, so it returns false.
template <typename F>
bool accepts(F&& read) {
  try {
    read();
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

}  // namespace acrl::fuzz

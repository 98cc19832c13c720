#include "core/device/myo_error.h"

#include <array>
#include <cstddef>

namespace acrl::myo {
namespace {

struct MyoErrorWords {
  const char* name;
  const char* message;
};

// each code's log name and sentence side by side, in the order of MyoError
constexpr std::array<MyoErrorWords, 11> kWords = {{
    {"none", "No error."},
    {"no-adapter",
     "No Bluetooth adapter was found. Plug in a Bluetooth LE dongle (or the Myo's own) and check "
     "that the bluetooth service is running."},
    {"adapter-off", "The Bluetooth adapter is switched off. Switch it on and try again."},
    {"adapter-failed", "The Bluetooth adapter could not start a scan."},
    {"permission-denied",
     "This program is not allowed to use Bluetooth. Ask the administrator for access to the "
     "bluetooth service."},
    {"no-device",
     "No Myo armband was found. Check that it is charged and awake (move it), and that no other "
     "program is connected to it."},
    {"connection-refused", "The Myo armband refused the connection."},
    {"connect-timeout", "Connecting to the Myo armband timed out."},
    {"services-missing", "The device does not offer the Myo armband's services; is it a Myo?"},
    {"command-failed", "The Myo armband did not confirm a command."},
    {"link-lost", "The link to the Myo armband was lost and could not be restored."},
}};
static_assert(kWords.size() == static_cast<std::size_t>(MyoError::kLinkLost) + 1,
              "one row per MyoError");

MyoErrorWords words(MyoError error) {
  const auto i = static_cast<std::size_t>(error);
  return i < kWords.size() ? kWords[i] : MyoErrorWords{"unknown", "Unknown error."};
}

}  // namespace

const char* myoErrorMessage(MyoError error) { return words(error).message; }

const char* myoErrorName(MyoError error) { return words(error).name; }

}  // namespace acrl::myo

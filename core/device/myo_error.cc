#include "core/device/myo_error.h"

namespace acrl::myo {

const char* myoErrorMessage(MyoError error) {
  switch (error) {
    case MyoError::kNone:
      return "No error.";
    case MyoError::kNoAdapter:
      return "No Bluetooth adapter was found. Plug in a Bluetooth LE dongle (or the Myo's own) "
             "and check that the bluetooth service is running.";
    case MyoError::kAdapterOff:
      return "The Bluetooth adapter is switched off. Switch it on and try again.";
    case MyoError::kAdapterFailed:
      return "The Bluetooth adapter could not start a scan.";
    case MyoError::kPermissionDenied:
      return "This program is not allowed to use Bluetooth. Ask the administrator for access "
             "to the bluetooth service.";
    case MyoError::kNoDeviceFound:
      return "No Myo armband was found. Check that it is charged and awake (move it), and "
             "that no other program is connected to it.";
    case MyoError::kConnectionRefused:
      return "The Myo armband refused the connection.";
    case MyoError::kConnectTimeout:
      return "Connecting to the Myo armband timed out.";
    case MyoError::kServicesMissing:
      return "The device does not offer the Myo armband's services; is it a Myo?";
    case MyoError::kCommandFailed:
      return "The Myo armband did not confirm a command.";
    case MyoError::kLinkLost:
      return "The link to the Myo armband was lost and could not be restored.";
  }
  return "Unknown error.";
}

const char* myoErrorName(MyoError error) {
  switch (error) {
    case MyoError::kNone:
      return "none";
    case MyoError::kNoAdapter:
      return "no-adapter";
    case MyoError::kAdapterOff:
      return "adapter-off";
    case MyoError::kAdapterFailed:
      return "adapter-failed";
    case MyoError::kPermissionDenied:
      return "permission-denied";
    case MyoError::kNoDeviceFound:
      return "no-device";
    case MyoError::kConnectionRefused:
      return "connection-refused";
    case MyoError::kConnectTimeout:
      return "connect-timeout";
    case MyoError::kServicesMissing:
      return "services-missing";
    case MyoError::kCommandFailed:
      return "command-failed";
    case MyoError::kLinkLost:
      return "link-lost";
  }
  return "unknown";
}

}  // namespace acrl::myo

#pragma once

// Why talking to a Myo armband failed. Each failure has its own code, so that the UI can
// translate by code and the CLI can map codes to exit statuses.

namespace acrl::myo {

enum class MyoError {
  kNone,
  kNoAdapter,          ///< no Bluetooth adapter (or no BlueZ service) on this computer
  kAdapterOff,         ///< the adapter is there but powered off
  kAdapterFailed,      ///< the adapter refused to scan for another reason
  kPermissionDenied,   ///< the system denied this program access to Bluetooth
  kNoDeviceFound,      ///< no Myo armband answered the scan in time
  kConnectionRefused,  ///< the armband (or BlueZ) refused or aborted the connection
  kConnectTimeout,     ///< connecting or discovering the services took too long
  kServicesMissing,    ///< connected, but a Myo service or characteristic is missing
  kCommandFailed,      ///< a start-up command or read was refused or not confirmed in time
  kLinkLost,           ///< the link was lost mid-stream and reconnecting failed
};

/// A user-readable English sentence for `error`; the UI translates it by code.
const char* myoErrorMessage(MyoError error);
/// A short stable identifier for logs, e.g. "no-adapter".
const char* myoErrorName(MyoError error);

}  // namespace acrl::myo

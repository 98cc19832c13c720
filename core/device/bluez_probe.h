#pragma once

// Why BlueZ cannot be used, asked of the system bus directly. QtBluetooth's discovery agent
// swallows BlueZ's errors (a refused StartDiscovery just finds nothing), and its adapter list
// is empty for a missing daemon and a denied one alike.

#include <QString>

#include "core/device/myo_error.h"

namespace acrl::myo {

/// Asks org.bluez on the system bus for its adapters. Returns kNone when an adapter is present
/// and powered; kNoAdapter when there is no system bus, no BlueZ or no adapter; kAdapterOff when
/// the adapter is powered off; kPermissionDenied when the bus policy or BlueZ refuses this
/// user. `detail` receives the bus's own message. Blocks for one D-Bus round trip or two (at
/// most about a second); call it before scanning, not while streaming. Any thread.
MyoError probeBluez(QString* detail);

}  // namespace acrl::myo

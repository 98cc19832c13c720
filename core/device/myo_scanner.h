#pragma once

// Finds Myo armbands with a Bluetooth LE scan.

#include <QBluetoothDeviceDiscoveryAgent>
#include <QBluetoothDeviceInfo>
#include <QObject>
#include <QString>
#include <QTimer>
#include <vector>

#include "core/device/myo_error.h"

namespace acrl::myo {

/// One armband seen by a scan.
struct MyoDeviceInfo {
  QBluetoothDeviceInfo info;  ///< what MyoClient::start() connects to
  QString address;            ///< "D0:5F:B8:21:54:71"
  QString name;               ///< the advertised name, usually "Myo"
  int rssiDbm = 0;            ///< signal strength at the last advertisement (dBm)
};

/// True for a device that advertises the Myo control service or, failing that (BlueZ drops
/// 128-bit UUIDs that do not fit the advertisement), is named "Myo".
bool looksLikeMyo(const QBluetoothDeviceInfo& info);

/// A Bluetooth LE scan (QBluetoothDeviceDiscoveryAgent, LE method) that keeps the Myo armbands.
///
/// Thread contract: lives on the thread that created it, which must run a Qt event loop; its
/// signals are emitted on that thread. Nothing blocks. Not thread-safe.
class MyoScanner : public QObject {
  Q_OBJECT

 public:
  explicit MyoScanner(QObject* parent = nullptr);
  ~MyoScanner() override;

  /// Scans for `durationMs` (> 0) milliseconds. With a non-empty `address` the scan looks for
  /// that armband only and ends as soon as it is seen. Ends with finished() or failed(),
  /// always asynchronously, never both; a scan already running is dropped without a signal.
  void start(int durationMs, const QString& address = {});
  /// Ends the scan now, with finished().
  void stop();
  bool isActive() const { return m_active; }
  /// The armbands seen so far, in order of discovery (the latest RSSI of each).
  const std::vector<MyoDeviceInfo>& devices() const { return m_devices; }

 signals:
  /// An armband was seen for the first time in this scan.
  void deviceFound(const acrl::myo::MyoDeviceInfo& device);
  /// The scan is over; devices() holds what it found, which may be nothing.
  void finished();
  /// The scan could not run: kNoAdapter, kAdapterOff, kAdapterFailed or kPermissionDenied;
  /// `detail` is the system's own (English) message.
  void failed(acrl::myo::MyoError error, const QString& detail);

 private:
  void onDeviceDiscovered(const QBluetoothDeviceInfo& info);
  void onAgentError(QBluetoothDeviceDiscoveryAgent::Error error);
  void finish();
  void fail(MyoError error, const QString& detail);

  QBluetoothDeviceDiscoveryAgent* m_agent = nullptr;
  QTimer m_timer;
  QString m_address;
  bool m_active = false;
  std::vector<MyoDeviceInfo> m_devices;
};

}  // namespace acrl::myo

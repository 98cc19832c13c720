#pragma once

// The Bluetooth LE client of the Myo armband: connect, start the EMG stream, rebuild its 200 Hz
// timeline, watch the link, reconnect, and leave the armband as it was found.

#include <QBluetoothDeviceInfo>
#include <QBluetoothUuid>
#include <QByteArray>
#include <QElapsedTimer>
#include <QLowEnergyController>
#include <QLowEnergyService>
#include <QObject>
#include <QString>
#include <QTimer>
#include <cstdint>
#include <string>
#include <vector>

#include "core/device/emg_timeline.h"
#include "core/device/myo_error.h"
#include "core/device/myo_protocol.h"

namespace acrl::myo {

/// How the client talks to the armband. Times in milliseconds.
struct MyoClientConfig {
  EmgMode emgMode = EmgMode::kRaw;  ///< kRaw or kFiltered
  /// Per connect attempt, from connectToDevice() until every service's details are known: BlueZ
  /// itself waits for ServicesResolved without a timeout.
  int connectTimeoutMs = 10000;
  int connectAttempts = 2;           ///< first connection; BlueZ often aborts the first try
  int commandTimeoutMs = 3000;       ///< per start-up write or read
  int shutdownStepTimeoutMs = 1000;  ///< per shutdown write, and for the disconnect
  int staleAfterMs = 1000;           ///< no EMG for this long is a stale link
  int reconnectAttempts = 4;         ///< after a stale or lost link
  int firstBackoffMs = 250;          ///< before the first reconnect; doubles each attempt
  int maxBackoffMs = 4000;
  /// A short vibration ends the first connection's start-up, so the participant feels which
  /// armband is in use; reconnects never vibrate (they happen mid-session). Off for a client
  /// that connects to an armband this application already greeted.
  bool vibrateOnConnect = true;
};

/// What the armband said about itself; read once per connection.
struct ArmbandStatus {
  QString address;
  QString name;
  std::string firmware;     ///< "1.5.1970"; empty if the read failed
  int batteryPercent = -1;  ///< -1 if the armband has no battery service or the read failed
};

/// One Myo armband over Bluetooth LE (QLowEnergyController, the BlueZ D-Bus backend on Linux).
///
/// start() connects, discovers the services and looks every characteristic up by UUID (BlueZ
/// handles are synthetic), reads the firmware version and battery level, then runs the
/// start-up sequence one confirmed write at a time: sleep mode never, set_mode (the configured
/// EMG mode, IMU and classifier off), notifications on for all four EMG characteristics, and on
/// the first connection only (and only with vibrateOnConnect) a short vibration. EMG counts from
/// the moment all four characteristics notify (what arrives while they are being subscribed is
/// dropped, so the timeline starts whole); it goes through an EmgTimeline and comes out as
/// samplesReceived(). No EMG for staleAfterMs, or a disconnect while streaming, emits linkStalled()
/// and starts bounded reconnects with back-off; the first EMG after a reconnect emits
/// streamingResumed(). stop() writes set_mode none and sleep mode normal (each confirmed or timed
/// out) and disconnects, then emits stopped().
///
/// Thread contract: lives on the thread that created it, which must run a Qt event loop;
/// every signal is emitted on that thread, and nothing blocks. Not thread-safe: call it from
/// that thread only; a consumer on another thread (the session runner) connects with
/// Qt::QueuedConnection (the signal argument types are registered for that).
class MyoClient : public QObject {
  Q_OBJECT

 public:
  enum class State {
    kIdle,          ///< not started
    kConnecting,    ///< first connection and start-up
    kStreaming,     ///< start-up done; EMG flowing or awaited
    kReconnecting,  ///< after a stale or lost link
    kStopping,      ///< shutdown writes, then the disconnect
    kStopped,       ///< after stop(): the armband was left as found
    kFailed,        ///< after failed()
  };

  explicit MyoClient(MyoClientConfig config = {}, QObject* parent = nullptr);
  /// Disconnects without the shutdown writes (call stop() and wait for stopped() first).
  ~MyoClient() override;

  /// Connects to `device` (from MyoScanner). Only from kIdle; ends in failed() or in
  /// streamingStarted().
  void start(const QBluetoothDeviceInfo& device);
  /// Leaves the armband as found and disconnects; stopped() follows (also when not connected).
  void stop();

  State state() const { return m_state; }
  const MyoClientConfig& config() const { return m_config; }
  /// Valid from armbandReady() on.
  const ArmbandStatus& armband() const { return m_armband; }
  /// The rebuilt timeline: samples received, expected, missing, the gaps and the rate.
  const EmgTimeline& timeline() const { return m_timeline; }
  /// Seconds on the client's monotonic clock, the one the timeline's arrival times use.
  double nowS() const;
  /// Reconnects that brought the stream back.
  int reconnects() const { return m_reconnects; }

 signals:
  /// Connected, and the firmware and battery were read (armband() holds them); EMG follows.
  /// Emitted again after each reconnect.
  void armbandReady();
  /// The start-up sequence is confirmed: the armband streams.
  void streamingStarted();
  /// The samples of one notification (two, numbered on the 200 Hz timeline; the index skips
  /// any samples found lost before them).
  void samplesReceived(const std::vector<acrl::myo::TimedSample>& samples);
  /// The link went stale or dropped (error kLinkLost); reconnecting has begun. Pause the run.
  void linkStalled(acrl::myo::MyoError error, const QString& detail);
  /// EMG flows again after linkStalled().
  void streamingResumed();
  /// Terminal: the client gave up and is disconnected. Samples received so far stay valid.
  void failed(acrl::myo::MyoError error, const QString& detail);
  /// After stop(): the armband was left as found (as far as it confirmed) and disconnected.
  void stopped();
  /// One line of progress, for a log.
  void progress(const QString& message);

 private:
  enum class Which { kControl, kEmg, kBattery };
  /// One exchange of the start-up or shutdown sequence, confirmed before the next begins.
  struct Step {
    enum class Kind { kWrite, kEnableNotify, kRead } kind;
    Which service;
    QBluetoothUuid characteristic;
    QByteArray value;  ///< what kWrite and kEnableNotify write
    bool optional;     ///< a failure moves on to the next step instead of failing the attempt
    bool acceptEmgAfter = false;  ///< EMG counts once this step is confirmed
  };

  void attempt();
  void onControllerConnected();
  void onServicesDiscovered();
  void onServiceStateChanged();
  void onControllerError(QLowEnergyController::Error error);
  void onControllerDisconnected();
  void onAttemptTimeout();
  void attemptFailed(MyoError error, const QString& detail);
  void scheduleReconnect();
  void linkLost(const QString& detail);
  void fail(MyoError error, const QString& detail);
  void teardown();

  void runSteps(std::vector<Step> steps, int timeoutMs, void (MyoClient::*done)());
  void nextStep();
  void stepDone();
  void stepFailed(const QString& detail);
  void startupDone();
  void shutdownWritesDone();
  void finishStop();

  void onCharacteristicChanged(const QLowEnergyCharacteristic& c, const QByteArray& value);
  void onCharacteristicRead(const QLowEnergyCharacteristic& c, const QByteArray& value);
  void checkWatchdog();
  void onServiceError(QLowEnergyService* service, QLowEnergyService::ServiceError error);
  void onWritten(const QBluetoothUuid& characteristic, const QByteArray& value);
  QLowEnergyService* watch(const QBluetoothUuid& uuid);
  QLowEnergyService* service(Which which) const;
  QString missingCharacteristic() const;
  void readsDone();
  void scheduleAttempt();

  MyoClientConfig m_config;
  State m_state = State::kIdle;
  QBluetoothDeviceInfo m_device;
  ArmbandStatus m_armband;
  QLowEnergyController* m_controller = nullptr;
  QLowEnergyService* m_control = nullptr;
  QLowEnergyService* m_emg = nullptr;
  QLowEnergyService* m_battery = nullptr;
  QTimer m_attemptTimer;
  QTimer m_stepTimer;
  QTimer m_retryTimer;
  QTimer m_watchdog;
  QElapsedTimer m_clock;
  int m_attemptsLeft = 0;
  int m_backoffMs = 0;
  int m_reconnects = 0;
  bool m_servicesReady = false;
  bool m_awaitingResume = false;
  bool m_acceptEmg = false;
  double m_lastEmgS = 0.0;

  std::vector<Step> m_steps;
  std::size_t m_stepIndex = 0;
  int m_stepTimeoutMs = 0;
  void (MyoClient::*m_stepsDone)() = nullptr;

  EmgTimeline m_timeline;
  std::vector<TimedSample> m_batch;
};

}  // namespace acrl::myo

Q_DECLARE_METATYPE(acrl::myo::MyoError)
Q_DECLARE_METATYPE(std::vector<acrl::myo::TimedSample>)

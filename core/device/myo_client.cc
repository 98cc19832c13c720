#include "core/device/myo_client.h"

#include <QLowEnergyCharacteristic>
#include <QLowEnergyDescriptor>
#include <algorithm>
#include <array>
#include <variant>

namespace acrl::myo {
namespace {

constexpr int kWatchdogPeriodMs = 100;

QBluetoothUuid myoUuid(std::uint16_t shortId) {
  return QBluetoothUuid(QString::fromStdString(uuid(shortId)));
}

QByteArray toQBytes(const Bytes& bytes) {
  return QByteArray(reinterpret_cast<const char*>(bytes.data()),
                    static_cast<qsizetype>(bytes.size()));
}

const std::uint8_t* data(const QByteArray& bytes) {
  return reinterpret_cast<const std::uint8_t*>(bytes.constData());
}

const QBluetoothUuid kCccd(QBluetoothUuid::DescriptorType::ClientCharacteristicConfiguration);

// EmgData0..3, compared as QBluetoothUuid so a notification costs no string conversion.
const std::array<QBluetoothUuid, 4>& emgUuids() {
  static const std::array<QBluetoothUuid, 4> uuids = {
      myoUuid(kEmgCharacteristics[0]), myoUuid(kEmgCharacteristics[1]),
      myoUuid(kEmgCharacteristics[2]), myoUuid(kEmgCharacteristics[3])};
  return uuids;
}

int emgIndex(const QBluetoothUuid& u) {
  const auto& uuids = emgUuids();
  const auto it = std::find(uuids.begin(), uuids.end(), u);
  return it == uuids.end() ? -1 : static_cast<int>(it - uuids.begin());
}

QString hex(const QByteArray& bytes) { return QString::fromLatin1(bytes.toHex(' ')); }

}  // namespace

MyoClient::MyoClient(MyoClientConfig config, QObject* parent) : QObject(parent), m_config(config) {
  qRegisterMetaType<acrl::myo::MyoError>("acrl::myo::MyoError");
  qRegisterMetaType<std::vector<acrl::myo::TimedSample>>("std::vector<acrl::myo::TimedSample>");
  m_clock.start();
  m_batch.reserve(kSamplesPerNotification * 8);
  for (QTimer* t : {&m_attemptTimer, &m_stepTimer, &m_retryTimer}) t->setSingleShot(true);
  connect(&m_attemptTimer, &QTimer::timeout, this, &MyoClient::onAttemptTimeout);
  connect(&m_stepTimer, &QTimer::timeout, this, [this] {
    stepFailed(QStringLiteral("no confirmation within %1 ms").arg(m_stepTimeoutMs));
  });
  connect(&m_retryTimer, &QTimer::timeout, this, &MyoClient::attempt);
  m_watchdog.setInterval(kWatchdogPeriodMs);
  connect(&m_watchdog, &QTimer::timeout, this, &MyoClient::checkWatchdog);
}

MyoClient::~MyoClient() { teardown(); }

double MyoClient::nowS() const { return static_cast<double>(m_clock.nsecsElapsed()) * 1e-9; }

// ---- connecting ---------------------------------------------------------------------------------

void MyoClient::start(const QBluetoothDeviceInfo& device) {
  if (m_state != State::kIdle) return;
  m_device = device;
  m_armband = ArmbandStatus{};
  m_armband.address = device.address().toString();
  m_armband.name = device.name();
  m_state = State::kConnecting;
  m_attemptsLeft = std::max(1, m_config.connectAttempts) - 1;
  m_backoffMs = m_config.firstBackoffMs;
  attempt();
}

void MyoClient::attempt() {
  teardown();
  emit progress(QStringLiteral("connecting to %1").arg(m_armband.address));
  m_controller = QLowEnergyController::createCentral(m_device, this);
  connect(m_controller, &QLowEnergyController::connected, this, &MyoClient::onControllerConnected);
  connect(m_controller, &QLowEnergyController::discoveryFinished, this,
          &MyoClient::onServicesDiscovered);
  connect(m_controller, &QLowEnergyController::errorOccurred, this, &MyoClient::onControllerError);
  connect(m_controller, &QLowEnergyController::disconnected, this,
          &MyoClient::onControllerDisconnected);
  // Qt (on BlueZ) waits for ServicesResolved forever: every attempt gets its own deadline
  m_attemptTimer.start(m_config.connectTimeoutMs);
  m_controller->connectToDevice();
}

void MyoClient::onControllerConnected() {
  emit progress(QStringLiteral("connected; discovering services"));
  m_controller->discoverServices();
}

void MyoClient::onServicesDiscovered() {
  const QList<QBluetoothUuid> found = m_controller->services();
  for (std::uint16_t id : {kControlService, kEmgService}) {
    if (!found.contains(myoUuid(id))) {
      attemptFailed(MyoError::kServicesMissing,
                    QStringLiteral("no service %1").arg(QString::fromStdString(uuid(id))));
      return;
    }
  }
  m_control = watch(myoUuid(kControlService));
  m_emg = watch(myoUuid(kEmgService));
  const QBluetoothUuid battery(static_cast<quint16>(kBatteryService));
  if (found.contains(battery)) m_battery = watch(battery);
  for (QLowEnergyService* s : {m_control, m_emg, m_battery})
    if (s) s->discoverDetails(QLowEnergyService::SkipValueDiscovery);
}

QLowEnergyService* MyoClient::watch(const QBluetoothUuid& uuid) {
  QLowEnergyService* s = m_controller->createServiceObject(uuid, this);
  if (!s) return nullptr;
  connect(s, &QLowEnergyService::stateChanged, this, &MyoClient::onServiceStateChanged);
  connect(s, &QLowEnergyService::characteristicChanged, this, &MyoClient::onCharacteristicChanged);
  connect(s, &QLowEnergyService::characteristicRead, this, &MyoClient::onCharacteristicRead);
  connect(
      s, &QLowEnergyService::characteristicWritten, this,
      [this](const QLowEnergyCharacteristic& c, const QByteArray& v) { onWritten(c.uuid(), v); });
  connect(s, &QLowEnergyService::descriptorWritten, this,
          [this](const QLowEnergyDescriptor& d, const QByteArray& v) { onWritten(d.uuid(), v); });
  connect(s, &QLowEnergyService::errorOccurred, this,
          [this, s](QLowEnergyService::ServiceError e) { onServiceError(s, e); });
  return s;
}

QLowEnergyService* MyoClient::service(Which which) const {
  switch (which) {
    case Which::kControl:
      return m_control;
    case Which::kEmg:
      return m_emg;
    case Which::kBattery:
      return m_battery;
  }
  return nullptr;
}

void MyoClient::onServiceStateChanged() {
  if (m_servicesReady) return;
  for (QLowEnergyService* s : {m_control, m_emg, m_battery})
    if (s && s->state() != QLowEnergyService::RemoteServiceDiscovered) return;
  if (!m_control || !m_emg) return;
  m_servicesReady = true;
  m_attemptTimer.stop();
  if (const QString missing = missingCharacteristic(); !missing.isEmpty()) {
    attemptFailed(MyoError::kServicesMissing, missing);
    return;
  }
  std::vector<Step> reads = {
      {Step::Kind::kRead, Which::kControl, myoUuid(kFirmwareCharacteristic), {}, true}};
  if (m_battery)
    reads.push_back({Step::Kind::kRead,
                     Which::kBattery,
                     QBluetoothUuid(static_cast<quint16>(kBatteryLevelCharacteristic)),
                     {},
                     true});
  runSteps(std::move(reads), m_config.commandTimeoutMs, &MyoClient::readsDone);
}

QString MyoClient::missingCharacteristic() const {
  for (std::uint16_t id : {kFirmwareCharacteristic, kCommandCharacteristic})
    if (!m_control->characteristic(myoUuid(id)).isValid())
      return QStringLiteral("no characteristic %1").arg(QString::fromStdString(uuid(id)));
  for (const QBluetoothUuid& u : emgUuids()) {
    const QLowEnergyCharacteristic c = m_emg->characteristic(u);
    if (!c.isValid()) return QStringLiteral("no characteristic %1").arg(u.toString());
    if (!c.descriptor(kCccd).isValid())
      return QStringLiteral("characteristic %1 has no 0x2902 descriptor").arg(u.toString());
  }
  return {};
}

void MyoClient::readsDone() {
  emit progress(QStringLiteral("firmware %1, battery %2 %")
                    .arg(QString::fromStdString(m_armband.firmware))
                    .arg(m_armband.batteryPercent));
  emit armbandReady();
  const auto command = [](const Bytes& bytes) {
    return Step{Step::Kind::kWrite, Which::kControl, myoUuid(kCommandCharacteristic),
                toQBytes(bytes), false};
  };
  // sleep mode "never" first, or the armband drops the link after about 30 s
  std::vector<Step> steps = {
      command(setSleepMode(SleepMode::kNeverSleep)),
      command(setMode(m_config.emgMode, ImuMode::kNone, ClassifierMode::kDisabled))};
  for (const QBluetoothUuid& u : emgUuids())
    steps.push_back({Step::Kind::kEnableNotify, Which::kEmg, u, toQBytes(kNotificationsOn), false});
  steps.back().acceptEmgAfter = true;
  // a vibration mid-session would startle the participant: only the first connection greets
  if (m_config.vibrateOnConnect && m_state == State::kConnecting)
    steps.push_back(command(vibrateShort()));
  runSteps(std::move(steps), m_config.commandTimeoutMs, &MyoClient::startupDone);
}

void MyoClient::startupDone() {
  const bool first = m_state == State::kConnecting;
  m_state = State::kStreaming;
  m_lastEmgS = nowS();  // the watchdog counts from here
  m_watchdog.start();
  emit progress(QStringLiteral("streaming"));
  if (first) emit streamingStarted();
}

// ---- failures and reconnects --------------------------------------------------------------------

void MyoClient::onControllerError(QLowEnergyController::Error error) {
  const QString detail = m_controller ? m_controller->errorString() : QString();
  switch (m_state) {
    case State::kConnecting:
    case State::kReconnecting:
      attemptFailed(error == QLowEnergyController::InvalidBluetoothAdapterError
                        ? MyoError::kNoAdapter
                        : MyoError::kConnectionRefused,
                    detail);
      return;
    case State::kStreaming:
      linkLost(detail);
      return;
    default:
      return;  // stopping: the disconnect or its timeout ends it
  }
}

void MyoClient::onControllerDisconnected() {
  switch (m_state) {
    case State::kConnecting:
    case State::kReconnecting:
      attemptFailed(MyoError::kConnectionRefused, QStringLiteral("disconnected while connecting"));
      return;
    case State::kStreaming:
      linkLost(QStringLiteral("the armband disconnected"));
      return;
    case State::kStopping:
      finishStop();
      return;
    default:
      return;
  }
}

void MyoClient::onAttemptTimeout() {
  if (m_state == State::kStopping) {
    finishStop();
    return;
  }
  attemptFailed(
      MyoError::kConnectTimeout,
      QStringLiteral("no connection with services within %1 ms").arg(m_config.connectTimeoutMs));
}

void MyoClient::attemptFailed(MyoError error, const QString& detail) {
  teardown();
  emit progress(QStringLiteral("attempt failed: %1 (%2)").arg(myoErrorName(error), detail));
  const bool retryable = error == MyoError::kConnectionRefused ||
                         error == MyoError::kConnectTimeout || error == MyoError::kCommandFailed;
  if (retryable && m_attemptsLeft > 0) {
    scheduleAttempt();
    return;
  }
  if (m_state == State::kReconnecting)
    fail(MyoError::kLinkLost, QStringLiteral("%1 reconnect attempts failed; the last: %2")
                                  .arg(m_config.reconnectAttempts)
                                  .arg(detail));
  else
    fail(error, detail);
}

void MyoClient::scheduleAttempt() {
  --m_attemptsLeft;
  m_retryTimer.start(m_backoffMs);
  m_backoffMs = std::min(2 * m_backoffMs, m_config.maxBackoffMs);
}

void MyoClient::checkWatchdog() {
  if (m_state == State::kStreaming && nowS() - m_lastEmgS > m_config.staleAfterMs * 1e-3)
    linkLost(QStringLiteral("no EMG for %1 ms").arg(m_config.staleAfterMs));
}

void MyoClient::linkLost(const QString& detail) {
  teardown();
  m_state = State::kReconnecting;
  m_timeline.markInterruption();
  m_awaitingResume = true;
  m_attemptsLeft = m_config.reconnectAttempts;
  m_backoffMs = m_config.firstBackoffMs;
  emit linkStalled(MyoError::kLinkLost, detail);
  if (m_attemptsLeft <= 0) {
    fail(MyoError::kLinkLost, detail);
    return;
  }
  scheduleAttempt();
}

void MyoClient::fail(MyoError error, const QString& detail) {
  // the link is gone for good: what the armband sent since the last notification is lost
  if (error == MyoError::kLinkLost) m_timeline.endLost(nowS());
  teardown();
  m_retryTimer.stop();
  m_state = State::kFailed;
  emit failed(error, detail);
}

void MyoClient::teardown() {
  m_attemptTimer.stop();
  m_stepTimer.stop();
  m_watchdog.stop();
  m_steps.clear();
  m_servicesReady = false;
  m_acceptEmg = false;
  // deleteLater: teardown() may run inside a signal of the object it drops
  for (QLowEnergyService** s : {&m_control, &m_emg, &m_battery}) {
    if (*s) {
      (*s)->disconnect(this);
      (*s)->deleteLater();
    }
    *s = nullptr;
  }
  if (m_controller) {
    m_controller->disconnect(this);
    if (m_controller->state() != QLowEnergyController::UnconnectedState)
      m_controller->disconnectFromDevice();
    m_controller->deleteLater();
    m_controller = nullptr;
  }
}

// ---- the confirmed, one-at-a-time exchanges -----------------------------------------------------

void MyoClient::runSteps(std::vector<Step> steps, int timeoutMs, void (MyoClient::*done)()) {
  m_steps = std::move(steps);
  m_stepIndex = 0;
  m_stepTimeoutMs = timeoutMs;
  m_stepsDone = done;
  nextStep();
}

void MyoClient::nextStep() {
  if (m_stepIndex >= m_steps.size()) {
    m_stepTimer.stop();
    m_steps.clear();
    (this->*m_stepsDone)();
    return;
  }
  const Step& step = m_steps[m_stepIndex];
  QLowEnergyService* s = service(step.service);
  const QLowEnergyCharacteristic c =
      s ? s->characteristic(step.characteristic) : QLowEnergyCharacteristic();
  if (!c.isValid()) {
    stepFailed(QStringLiteral("no characteristic %1").arg(step.characteristic.toString()));
    return;
  }
  m_stepTimer.start(m_stepTimeoutMs);
  switch (step.kind) {
    case Step::Kind::kWrite:
      s->writeCharacteristic(c, step.value, QLowEnergyService::WriteWithResponse);
      return;
    case Step::Kind::kEnableNotify:
      // Qt on BlueZ turns this CCCD write into StartNotify
      s->writeDescriptor(c.descriptor(kCccd), step.value);
      return;
    case Step::Kind::kRead:
      s->readCharacteristic(c);
      return;
  }
}

void MyoClient::stepDone() {
  m_stepTimer.stop();
  if (m_steps[m_stepIndex].acceptEmgAfter) m_acceptEmg = true;
  ++m_stepIndex;
  nextStep();
}

void MyoClient::stepFailed(const QString& detail) {
  if (m_stepIndex >= m_steps.size()) return;
  const Step& step = m_steps[m_stepIndex];
  const QString target = step.characteristic.toString();
  const QString what = step.kind == Step::Kind::kRead
                           ? QStringLiteral("read of %1").arg(target)
                           : QStringLiteral("write of %1 to %2").arg(hex(step.value), target);
  if (step.optional) {
    emit progress(QStringLiteral("%1 failed (%2); going on").arg(what, detail));
    stepDone();
    return;
  }
  attemptFailed(MyoError::kCommandFailed, QStringLiteral("%1: %2").arg(what, detail));
}

void MyoClient::onWritten(const QBluetoothUuid& uuid, const QByteArray& value) {
  if (m_stepIndex >= m_steps.size()) return;
  const Step& step = m_steps[m_stepIndex];
  const bool matches = step.kind == Step::Kind::kWrite
                           ? uuid == step.characteristic
                           : step.kind == Step::Kind::kEnableNotify && uuid == kCccd;
  // a late confirmation of an earlier write (stop() during start-up) must not count
  if (matches && value == step.value) stepDone();
}

void MyoClient::onCharacteristicRead(const QLowEnergyCharacteristic& c, const QByteArray& value) {
  if (m_stepIndex >= m_steps.size()) return;
  const Step& step = m_steps[m_stepIndex];
  if (step.kind != Step::Kind::kRead || c.uuid() != step.characteristic) return;
  if (step.service == Which::kBattery) {
    const Parsed<int> level =
        parseBatteryLevel(data(value), static_cast<std::size_t>(value.size()));
    if (const int* percent = std::get_if<int>(&level)) m_armband.batteryPercent = *percent;
  } else {
    const Parsed<FirmwareVersion> v =
        parseFirmwareVersion(data(value), static_cast<std::size_t>(value.size()));
    if (const auto* firmware = std::get_if<FirmwareVersion>(&v))
      m_armband.firmware = firmware->text();
  }
  stepDone();
}

void MyoClient::onServiceError(QLowEnergyService* s, QLowEnergyService::ServiceError error) {
  if (m_stepIndex >= m_steps.size() || service(m_steps[m_stepIndex].service) != s) return;
  if (error == QLowEnergyService::NoError) return;
  stepFailed(QStringLiteral("service error %1").arg(static_cast<int>(error)));
}

// ---- EMG
// ------------------------------------------------------------------------------------------

void MyoClient::onCharacteristicChanged(const QLowEnergyCharacteristic& c,
                                        const QByteArray& value) {
  if (!m_acceptEmg) return;
  const int index = emgIndex(c.uuid());
  if (index < 0) return;
  const Parsed<EmgPacket> packet =
      parseEmgPacket(data(value), static_cast<std::size_t>(value.size()));
  const auto* p = std::get_if<EmgPacket>(&packet);
  if (!p) {
    emit progress(QString::fromStdString("ignored an EMG notification: " +
                                         std::get<ParseError>(packet).reason));
    return;
  }
  const double arrivalS = nowS();
  m_lastEmgS = arrivalS;
  m_batch.clear();
  m_timeline.add(index, *p, arrivalS, m_batch);
  if (m_awaitingResume) {
    m_awaitingResume = false;
    ++m_reconnects;
    emit streamingResumed();
  }
  emit samplesReceived(m_batch);
}

// ---- stopping
// -------------------------------------------------------------------------------------

void MyoClient::stop() {
  switch (m_state) {
    case State::kStopping:
      return;
    case State::kIdle:
    case State::kStopped:
    case State::kFailed:
      QTimer::singleShot(0, this, [this] { emit stopped(); });
      return;
    default:
      break;
  }
  // stopped while the link is down: the stream ends lost, its tail counted as missing
  if (m_state == State::kReconnecting) m_timeline.endLost(nowS());
  m_retryTimer.stop();
  m_watchdog.stop();
  if (!m_servicesReady) {  // nothing was written yet that needs undoing
    teardown();
    m_state = State::kStopped;
    QTimer::singleShot(0, this, [this] { emit stopped(); });
    return;
  }
  m_state = State::kStopping;
  emit progress(QStringLiteral("leaving the armband as found"));
  const auto command = [](const Bytes& bytes) {
    return Step{Step::Kind::kWrite, Which::kControl, myoUuid(kCommandCharacteristic),
                toQBytes(bytes), true};
  };
  runSteps({command(setMode(EmgMode::kNone, ImuMode::kNone, ClassifierMode::kDisabled)),
            command(setSleepMode(SleepMode::kNormal))},
           m_config.shutdownStepTimeoutMs, &MyoClient::shutdownWritesDone);
}

void MyoClient::shutdownWritesDone() {
  m_acceptEmg = false;
  if (!m_controller || m_controller->state() == QLowEnergyController::UnconnectedState) {
    finishStop();
    return;
  }
  m_attemptTimer.start(m_config.shutdownStepTimeoutMs);  // onAttemptTimeout then finishes
  m_controller->disconnectFromDevice();
}

void MyoClient::finishStop() {
  teardown();
  m_state = State::kStopped;
  emit progress(QStringLiteral("disconnected"));
  emit stopped();
}

}  // namespace acrl::myo

#include "core/device/myo_scanner.h"

#include <QBluetoothLocalDevice>
#include <QBluetoothUuid>

#include "core/device/bluez_probe.h"
#include "core/device/myo_protocol.h"

namespace acrl::myo {
namespace {

QBluetoothUuid qUuid(std::uint16_t shortId) {
  return QBluetoothUuid(QString::fromStdString(uuid(shortId)));
}

// BlueZ reports a D-Bus policy refusal or a polkit denial only as the text of its error.
bool mentionsPermission(const QString& text) {
  for (const char* word : {"AccessDenied", "NotAuthorized", "ermission", "not allowed"})
    if (text.contains(QLatin1String(word))) return true;
  return false;
}

}  // namespace

bool looksLikeMyo(const QBluetoothDeviceInfo& info) {
  return info.serviceUuids().contains(qUuid(kControlService)) ||
         info.name() == QLatin1String("Myo");
}

MyoScanner::MyoScanner(QObject* parent) : QObject(parent) {
  m_timer.setSingleShot(true);
  connect(&m_timer, &QTimer::timeout, this, &MyoScanner::finish);
}

MyoScanner::~MyoScanner() {
  if (m_agent) m_agent->stop();
}

void MyoScanner::start(int durationMs, const QString& address) {
  m_active = false;  // a running scan is dropped without finished()
  m_timer.stop();
  if (m_agent) {
    m_agent->disconnect(this);
    m_agent->stop();
    m_agent->deleteLater();
    m_agent = nullptr;
  }
  m_devices.clear();
  m_address = address.toUpper();
  m_active = true;
  // check the adapter first: the discovery agent reports a missing, switched-off or denied
  // adapter differently per Qt version and backend, or (a refused scan) not at all
  QString detail;
  const MyoError problem = probeBluez(&detail);
  const QList<QBluetoothHostInfo> adapters = problem == MyoError::kNone
                                                 ? QBluetoothLocalDevice::allDevices()
                                                 : QList<QBluetoothHostInfo>();
  if (adapters.isEmpty()) {
    const MyoError error = problem != MyoError::kNone ? problem : MyoError::kNoAdapter;
    QTimer::singleShot(0, this, [this, error, detail] { fail(error, detail); });
    return;
  }
  m_agent = new QBluetoothDeviceDiscoveryAgent(adapters.front().address(), this);
  // our own timer ends the scan, so the agent's timeout only has to be longer
  m_agent->setLowEnergyDiscoveryTimeout(durationMs + 60000);
  connect(m_agent, &QBluetoothDeviceDiscoveryAgent::deviceDiscovered, this,
          &MyoScanner::onDeviceDiscovered);
  connect(m_agent, &QBluetoothDeviceDiscoveryAgent::deviceUpdated, this,
          [this](const QBluetoothDeviceInfo& info, QBluetoothDeviceInfo::Fields) {
            onDeviceDiscovered(info);
          });
  connect(m_agent, &QBluetoothDeviceDiscoveryAgent::errorOccurred, this, &MyoScanner::onAgentError);
  connect(m_agent, &QBluetoothDeviceDiscoveryAgent::finished, this, &MyoScanner::finish);
  m_timer.start(durationMs);
  m_agent->start(QBluetoothDeviceDiscoveryAgent::LowEnergyMethod);
}

void MyoScanner::stop() {
  if (m_active) finish();
}

void MyoScanner::onDeviceDiscovered(const QBluetoothDeviceInfo& info) {
  if (!m_active || !looksLikeMyo(info)) return;
  const QString address = info.address().toString().toUpper();
  if (!m_address.isEmpty() && address != m_address) return;
  for (MyoDeviceInfo& known : m_devices) {
    if (known.address == address) {
      known.info = info;
      known.rssiDbm = info.rssi();
      return;
    }
  }
  m_devices.push_back(MyoDeviceInfo{info, address, info.name(), info.rssi()});
  emit deviceFound(m_devices.back());
  if (!m_address.isEmpty()) finish();
}

void MyoScanner::onAgentError(QBluetoothDeviceDiscoveryAgent::Error error) {
  if (!m_active) return;
  const QString detail = m_agent->errorString();
  switch (error) {
    case QBluetoothDeviceDiscoveryAgent::PoweredOffError:
      fail(MyoError::kAdapterOff, detail);
      return;
    case QBluetoothDeviceDiscoveryAgent::InvalidBluetoothAdapterError:
      fail(MyoError::kNoAdapter, detail);
      return;
    case QBluetoothDeviceDiscoveryAgent::MissingPermissionsError:
      fail(MyoError::kPermissionDenied, detail);
      return;
    default:
      fail(mentionsPermission(detail) ? MyoError::kPermissionDenied : MyoError::kAdapterFailed,
           detail);
  }
}

void MyoScanner::finish() {
  if (!m_active) return;
  m_active = false;
  m_timer.stop();
  if (m_agent && m_agent->isActive()) m_agent->stop();
  emit finished();
}

void MyoScanner::fail(MyoError error, const QString& detail) {
  if (!m_active) return;
  m_active = false;
  m_timer.stop();
  if (m_agent && m_agent->isActive()) m_agent->stop();
  emit failed(error, detail);
}

}  // namespace acrl::myo

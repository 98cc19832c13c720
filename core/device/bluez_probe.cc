#include "core/device/bluez_probe.h"

#include <QDBusArgument>
#include <QDBusConnection>
#include <QDBusError>
#include <QDBusMessage>
#include <QDBusObjectPath>
#include <QVariantMap>
#include <utility>
#include <vector>

namespace acrl::myo {
namespace {

constexpr int kCallTimeoutMs = 1000;

const QString kBluez = QStringLiteral("org.bluez");

bool isDenied(const QDBusError& error) {
  return error.type() == QDBusError::AccessDenied ||
         error.name() == QLatin1String("org.bluez.Error.NotAuthorized") ||
         error.name() == QLatin1String("org.bluez.Error.NotPermitted");
}

// The adapters (object path, powered) in a GetManagedObjects reply, demarshalled by hand:
// registering the reply's types here would change how QtBluetooth's own proxies of the same
// types receive their signals (it then misses InterfacesAdded).
std::vector<std::pair<QString, bool>> adaptersIn(const QDBusMessage& reply) {
  std::vector<std::pair<QString, bool>> adapters;
  const QDBusArgument arg = reply.arguments().value(0).value<QDBusArgument>();
  arg.beginMap();
  while (!arg.atEnd()) {
    QDBusObjectPath path;
    arg.beginMapEntry();
    arg >> path;
    arg.beginMap();
    while (!arg.atEnd()) {
      QString iface;
      QVariantMap props;
      arg.beginMapEntry();
      arg >> iface >> props;
      arg.endMapEntry();
      if (iface == QLatin1String("org.bluez.Adapter1"))
        adapters.emplace_back(path.path(), props.value(QStringLiteral("Powered")).toBool());
    }
    arg.endMap();
    arg.endMapEntry();
  }
  arg.endMap();
  return adapters;
}

}  // namespace

MyoError probeBluez(QString* detail) {
  QDBusConnection bus = QDBusConnection::systemBus();
  if (!bus.isConnected()) {
    *detail = QStringLiteral("no system bus: %1").arg(bus.lastError().message());
    return MyoError::kNoAdapter;
  }
  const QDBusMessage objects =
      bus.call(QDBusMessage::createMethodCall(kBluez, QStringLiteral("/"),
                                              QStringLiteral("org.freedesktop.DBus.ObjectManager"),
                                              QStringLiteral("GetManagedObjects")),
               QDBus::Block, kCallTimeoutMs);
  if (objects.type() == QDBusMessage::ErrorMessage) {
    *detail = objects.errorMessage();
    return isDenied(QDBusError(objects)) ? MyoError::kPermissionDenied : MyoError::kNoAdapter;
  }
  const std::vector<std::pair<QString, bool>> adapters = adaptersIn(objects);
  if (adapters.empty()) {
    *detail = QStringLiteral("BlueZ lists no adapter");
    return MyoError::kNoAdapter;
  }
  const auto& [path, powered] = adapters.front();
  if (!powered) {
    *detail = QStringLiteral("%1 is powered off").arg(path);
    return MyoError::kAdapterOff;
  }
  // reading the object list may be allowed where calling the adapter is not
  const QDBusMessage reply =
      bus.call(QDBusMessage::createMethodCall(kBluez, path, QStringLiteral("org.bluez.Adapter1"),
                                              QStringLiteral("GetDiscoveryFilters")),
               QDBus::Block, kCallTimeoutMs);
  if (reply.type() == QDBusMessage::ErrorMessage && isDenied(QDBusError(reply))) {
    *detail = reply.errorMessage();
    return MyoError::kPermissionDenied;
  }
  *detail = path;
  return MyoError::kNone;
}

}  // namespace acrl::myo

#pragma once

// Runs a private D-Bus daemon and the mock BlueZ (mock_bluez.py) on it, and points this
// process's system bus at it. Both are children of this process with a parent-death signal, and
// the mock also leaves when its stdin closes, so neither outlives the test, however it ends.
//
// Qt connects to the system bus once per process: start one MockBluez before the first
// QtBluetooth call and keep it for the whole process (a gtest Environment does).

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <QByteArray>
#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QTest>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace acrl::test {

class MockBluez {
 public:
  /// Starts dbus-daemon with `busConfig` and the mock with `script` streaming `recording`.
  /// Throws std::runtime_error if either fails to start within `timeoutMs`.
  MockBluez(const QString& busConfig, const QString& script, const QString& recording,
            int timeoutMs = 20000) {
    configure(m_bus);
    m_bus.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    m_bus.start(QStringLiteral("dbus-daemon"),
                {QStringLiteral("--config-file=") + busConfig, QStringLiteral("--nofork"),
                 QStringLiteral("--print-address")});
    if (!m_bus.waitForStarted(timeoutMs)) throw std::runtime_error("dbus-daemon did not start");
    QDeadlineTimer deadline(timeoutMs);
    while (!m_bus.canReadLine() && !deadline.hasExpired()) m_bus.waitForReadyRead(100);
    m_address = QString::fromUtf8(m_bus.readLine()).trimmed();
    if (m_address.isEmpty()) throw std::runtime_error("dbus-daemon printed no address");
    ::setenv("DBUS_SYSTEM_BUS_ADDRESS", m_address.toUtf8().constData(), 1);
    // without it Qt probes bluetoothd, falls back to its kernel ATT backend and fails
    ::setenv("BLUETOOTH_FORCE_DBUS_LE_VERSION", "5.66", 1);

    configure(m_mock);
    m_mock.setProcessChannelMode(QProcess::SeparateChannels);
    m_mock.setReadChannel(QProcess::StandardOutput);
    m_mock.setProcessEnvironment(QProcessEnvironment::systemEnvironment());
    QObject::connect(&m_mock, &QProcess::readyReadStandardError,
                     [this] { m_mockLog += m_mock.readAllStandardError(); });
    QObject::connect(&m_mock, &QProcess::readyReadStandardOutput, [this] { readEvents(); });
    m_mock.start(QStringLiteral("/usr/bin/python3"), {script, recording});
    if (!m_mock.waitForStarted(timeoutMs)) throw std::runtime_error("the mock BlueZ did not start");
    if (!waitFor([this] { return count("ready") > 0; }, timeoutMs))
      throw std::runtime_error("the mock BlueZ did not get ready: " + m_mockLog.toStdString());
  }

  ~MockBluez() {
    m_mock.closeWriteChannel();  // the mock leaves when its stdin closes
    if (!m_mock.waitForFinished(3000)) m_mock.kill();
    m_mock.waitForFinished(1000);
    m_bus.terminate();
    if (!m_bus.waitForFinished(3000)) m_bus.kill();
    m_bus.waitForFinished(1000);
  }
  MockBluez(const MockBluez&) = delete;
  MockBluez& operator=(const MockBluez&) = delete;

  const QString& address() const { return m_address; }

  /// Sends one command (see mock_bluez.py) and waits until the mock confirms it.
  bool command(const QString& line, int timeoutMs = 10000) {
    const int before = count("done");
    m_mock.write((line + QLatin1Char('\n')).toUtf8());
    m_mock.waitForBytesWritten(timeoutMs);
    return waitFor([&] { return count("done") > before; }, timeoutMs);
  }

  /// Every event the mock reported so far, in order.
  const std::vector<QJsonObject>& events() const { return m_events; }
  /// The events named `name` from index `from` on.
  std::vector<QJsonObject> events(const char* name, std::size_t from = 0) const {
    std::vector<QJsonObject> out;
    for (std::size_t i = from; i < m_events.size(); ++i)
      if (m_events[i].value(QLatin1String("event")).toString() == QLatin1String(name))
        out.push_back(m_events[i]);
    return out;
  }
  int count(const char* name, std::size_t from = 0) const {
    return static_cast<int>(events(name, from).size());
  }
  /// What the mock wrote to stderr (its log), for failure messages.
  std::string log() const { return m_mockLog.toStdString(); }

  /// Runs the event loop until `done()` or `timeoutMs` ran out; returns done().
  template <typename Predicate>
  static bool waitFor(Predicate done, int timeoutMs) {
    return QTest::qWaitFor(done, timeoutMs);
  }

 private:
  static void configure(QProcess& p) {
    p.setChildProcessModifier([] { ::prctl(PR_SET_PDEATHSIG, SIGKILL); });
  }

  void readEvents() {
    while (m_mock.canReadLine()) {
      const QByteArray line = m_mock.readLine().trimmed();
      const QJsonDocument doc = QJsonDocument::fromJson(line);
      if (doc.isObject()) m_events.push_back(doc.object());
    }
  }

  QProcess m_bus;
  QProcess m_mock;
  QString m_address;
  QString m_mockLog;
  std::vector<QJsonObject> m_events;
};

}  // namespace acrl::test

#pragma once

// The project's mock Myo armband for tests that drive the application: a private D-Bus with the
// mock BlueZ (mock_bluez.py) streaming a real recording, and a driver that scans, connects and
// calibrates a real EmgSourcePanel by clicking its buttons, with the stream aligned so that the
// calibration's 5 s relaxed phase gets the recording's rest and its 5 s flexed phase flexion.
//
// In a Qt Test (QTEST_MAIN has made the application):
//
//   std::unique_ptr<test::MockArmband> m_armband;
//   void initTestCase() {   // once per process, before anything scans
//     if (const QString why = test::MockArmband::unavailable(); !why.isEmpty()) QSKIP(...);
//     m_armband = std::make_unique<test::MockArmband>();
//   }
//   ...
//   QString why;
//   QVERIFY2(m_armband->connectAndCalibrate(*window.emgPanel(), &why), qPrintable(why));
//
// Qt opens the system bus once per process, on the first Bluetooth call: construct the
// MockArmband before that and keep it for the whole process (its constructor points
// DBUS_SYSTEM_BUS_ADDRESS at the private bus). For a child process (acrl-studio started with
// QProcess) pass environment(). The target needs ACRL_SOURCE_DIR defined as the source tree.

#include <QAbstractButton>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStandardPaths>
#include <QString>
#include <QTest>
#include <memory>
#include <stdexcept>
#include <vector>

#include "tests/device/mock_bluez.h"
#include "ui/emg_source/emg_source_panel.h"

#ifndef ACRL_SOURCE_DIR
#error "mock_armband.h needs ACRL_SOURCE_DIR (the source tree) defined for the test target"
#endif

namespace acrl::test {

class MockArmband {
 public:
  /// The armband's default stream: a participant's wrist flexion cued every 5 s, starting
  /// with 5 s of rest (myo-readings 21547-1/1.txt).
  static QString flexionRecording() { return dataFile("21547-1/1.txt"); }
  /// A stream without contrast: the same participant at rest for 60 s (21547-1/0.txt); a
  /// calibration on it is refused.
  static QString restOnlyRecording() { return dataFile("21547-1/0.txt"); }

  /// Why the mock cannot run here (no dbus-daemon, or no python3-dbus / python3-gi for
  /// /usr/bin/python3), or empty when it can. For QSKIP.
  static QString unavailable() {
    if (QStandardPaths::findExecutable(QStringLiteral("dbus-daemon")).isEmpty())
      return QStringLiteral("needs dbus-daemon");
    if (QProcess::execute(QStringLiteral("/usr/bin/python3"),
                          {QStringLiteral("-c"), QStringLiteral("import dbus, gi")}) != 0)
      return QStringLiteral("needs /usr/bin/python3 with python3-dbus and python3-gi");
    return {};
  }

  /// Starts the private bus and the mock streaming `recording` (a myo-readings file), and
  /// points this process's system bus at it. Throws std::runtime_error if either fails.
  explicit MockArmband(const QString& recording = flexionRecording())
      : m_bluez(std::make_unique<MockBluez>(sourceDir() + "tests/device/mock_bus.conf",
                                            sourceDir() + "tests/device/mock_bluez.py", recording)),
        m_recording(recording) {}

  /// The mock itself: its commands (drop, stall, refuse N, ...) and the events it reported.
  MockBluez& bluez() { return *m_bluez; }

  /// This process's environment with the mock's bus as the system bus: for a child process.
  QProcessEnvironment environment() const {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("DBUS_SYSTEM_BUS_ADDRESS"), m_bluez->address());
    env.insert(QStringLiteral("BLUETOOTH_FORCE_DBUS_LE_VERSION"), QStringLiteral("5.66"));
    return env;
  }

  /// Streams `recording` from its first line from now on (the armband "changes participant").
  bool load(const QString& recording) {
    if (!m_bluez->command(QStringLiteral("load ") + recording)) return false;
    m_recording = recording;
    return true;
  }

  /// Clicks Scan, waits until the armband is listed, clicks Connect and waits until it streams
  /// (Calibrate becomes clickable). Returns false with `why` set (the panel's status line).
  bool connect(ui::EmgSourcePanel& panel, QString* why, int timeoutMs = 30000) {
    auto* scan = button(panel, "myoScan");
    auto* connect = button(panel, "myoConnect");
    auto* calibrate = button(panel, "myoCalibrate");
    auto* devices = panel.findChild<QComboBox*>(QStringLiteral("myoDevices"));
    if (!scan || !connect || !calibrate || !devices)
      return fail(why, "the panel has no Myo buttons");
    if (!scan->isEnabled()) {
      const auto* note = panel.findChild<QLabel*>(QStringLiteral("emgNotNeeded"));
      return fail(
          why, "Scan is disabled: " + (note && !note->isHidden() ? note->text() : scan->toolTip()));
    }
    click(scan);
    if (!QTest::qWaitFor([&] { return devices->count() > 0 && connect->isEnabled(); }, timeoutMs))
      return fail(why, "no armband listed: " + panel.statusText());
    click(connect);
    if (!QTest::qWaitFor([&] { return calibrate->isEnabled(); }, timeoutMs))
      return fail(why, "not streaming: " + panel.statusText());
    return true;
  }

  /// Clicks Calibrate and, at once, has the mock stream the first stretch of the recording
  /// with 5 s of rest then 5 s of a movement (so the panel's cues and the stream agree), then
  /// waits the 10 s the calibration takes. Returns whether it was accepted; `why` gets the
  /// panel's status line either way.
  bool calibrate(ui::EmgSourcePanel& panel, QString* why, int timeoutMs = 30000) {
    auto* calibrate = button(panel, "myoCalibrate");
    auto* cue = panel.findChild<QLabel*>(QStringLiteral("emgInstruction"));
    if (!calibrate || !cue) return fail(why, "the panel has no Calibrate button");
    if (!calibrate->isEnabled()) return fail(why, "Calibrate is disabled: " + calibrate->toolTip());
    const int line = restThenMovementLine();
    click(calibrate);
    if (line >= 0 && !m_bluez->command(QStringLiteral("seek %1").arg(line)))
      return fail(why, "the mock did not seek");
    if (!QTest::qWaitFor([&] { return cue->isHidden() && calibrate->isEnabled(); }, timeoutMs))
      return fail(why, "the calibration did not end: " + panel.statusText());
    if (why) *why = panel.statusText();
    return panel.calibration().has_value();
  }

  /// connect() then calibrate().
  bool connectAndCalibrate(ui::EmgSourcePanel& panel, QString* why, int timeoutMs = 30000) {
    return connect(panel, why, timeoutMs) && calibrate(panel, why, timeoutMs);
  }

 private:
  static QString sourceDir() { return QStringLiteral(ACRL_SOURCE_DIR "/"); }
  static QString dataFile(const char* name) {
    return sourceDir() + "tests/data/myo-readings/" + QLatin1String(name);
  }

  static QAbstractButton* button(ui::EmgSourcePanel& panel, const char* name) {
    return panel.findChild<QAbstractButton*>(QLatin1String(name));
  }
  // a real mouse click where the button is on screen; click() where it is not (an offscreen
  // test that never shows the panel)
  static void click(QAbstractButton* b) {
    if (b->isVisible())
      QTest::mouseClick(b, Qt::LeftButton);
    else
      b->click();
  }
  static bool fail(QString* why, const QString& text) {
    if (why) *why = text;
    return false;
  }

  // The first line of a rest cue followed by at least 4.5 s of rest and 4.5 s of a movement,
  // or -1 when the recording has none (a rest-only file is streamed from where it is).
  int restThenMovementLine() const {
    QFile file(m_recording);
    if (!file.open(QIODevice::ReadOnly)) return -1;
    std::vector<int> labels;
    while (!file.atEnd()) {
      const QList<QByteArray> fields = file.readLine().trimmed().split(',');
      if (fields.size() >= 9) labels.push_back(fields[8].toInt());
    }
    constexpr int kPhaseLines = 900;  // 4.5 s at 200 Hz
    const auto runLength = [&labels](std::size_t from, bool rest) {
      std::size_t end = from;
      while (end < labels.size() && (labels[end] == 0) == rest) ++end;
      return end - from;
    };
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (labels[i] != 0 || (i > 0 && labels[i - 1] == 0)) continue;
      const std::size_t rest = runLength(i, true);
      if (rest >= kPhaseLines && runLength(i + rest, false) >= kPhaseLines)
        return static_cast<int>(i);
    }
    return -1;
  }

  std::unique_ptr<MockBluez> m_bluez;
  QString m_recording;
};

}  // namespace acrl::test

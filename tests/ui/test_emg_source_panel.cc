// The EMG source panel with the project's mock armband (tests/device/mock_armband.h): Connect as
// soon as an armband is listed, one vibration per application run, a calibration refused when
// its flexion does not separate from rest, status messages that follow the state, and the
// buttons locked (with a reason) while a session runs or the condition does not use the panel.
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QtTest>
#include <algorithm>

#include "tests/device/mock_armband.h"
#include "ui/emg_source/emg_source_panel.h"

using namespace acrl;

namespace {

constexpr int kWaitMs = 20000;
const QString kVibrate = QStringLiteral("030101");  // vibrate, short

}  // namespace

class EmgSourcePanelTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<test::MockArmband> m_armband;

  test::MockBluez& mock() { return m_armband->bluez(); }
  static QPushButton* button(ui::EmgSourcePanel& panel, const char* name) {
    return panel.findChild<QPushButton*>(QLatin1String(name));
  }
  // the command-characteristic writes of value `hex` since event `from`
  int writes(const QString& hex, std::size_t from) {
    int n = 0;
    for (const QJsonObject& e : mock().events("write", from))
      n += e.value("value").toString() == hex;
    return n;
  }
  void waitStreaming(ui::EmgSourcePanel& panel) {
    QTRY_VERIFY_WITH_TIMEOUT(button(panel, "myoCalibrate")->isEnabled(), kWaitMs);
  }

 private slots:
  void initTestCase() {
    if (const QString why = test::MockArmband::unavailable(); !why.isEmpty())
      QSKIP(qPrintable(why));
    m_armband = std::make_unique<test::MockArmband>();
  }

  void init() { QVERIFY(mock().command(QStringLiteral("reset"))); }

  void connectIsClickableAsSoonAsTheArmbandIsListed() {
    ui::EmgSourcePanel panel("myo");
    panel.show();
    QElapsedTimer clock;
    clock.start();
    QTest::mouseClick(button(panel, "myoScan"), Qt::LeftButton);
    auto* devices = panel.findChild<QComboBox*>(QStringLiteral("myoDevices"));
    QTRY_VERIFY_WITH_TIMEOUT(devices->count() == 1, kWaitMs);
    // the scan runs 8 s; the armband appears after about 0.2 s and can be chosen at once
    QVERIFY(button(panel, "myoConnect")->isEnabled());
    QVERIFY2(clock.elapsed() < 6000, qPrintable(QString::number(clock.elapsed())));
    QVERIFY(!button(panel, "myoScan")->isEnabled());  // still scanning
    QTest::mouseClick(button(panel, "myoConnect"), Qt::LeftButton);
    waitStreaming(panel);
    QVERIFY2(clock.elapsed() < 7500, "connected before the 8 s scan would have ended");
  }

  void armbandVibratesOnceAcrossReconnectsAndReconnections() {
    const std::size_t from = mock().events().size();
    ui::EmgSourcePanel panel("myo");
    QString why;
    QVERIFY2(m_armband->connect(panel, &why), qPrintable(why));
    QCOMPARE(writes(kVibrate, from), 1);
    // the link drops mid-session and comes back: no second vibration
    QVERIFY(mock().command(QStringLiteral("drop")));
    QTRY_VERIFY_WITH_TIMEOUT(panel.statusText().startsWith("Streaming again"), kWaitMs);
    // the experimenter disconnects and connects again in the same run: none either
    QTest::mouseClick(button(panel, "myoDisconnect"), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(button(panel, "myoScan")->isEnabled(), kWaitMs);
    QVERIFY2(m_armband->connect(panel, &why), qPrintable(why));
    QCOMPARE(mock().count("connect", from), 3);
    QCOMPARE(writes(kVibrate, from), 1);
  }

  void calibrationOnRestThenFlexionIsAccepted() {
    ui::EmgSourcePanel panel("myo");
    QString why;
    QVERIFY2(m_armband->connectAndCalibrate(panel, &why), qPrintable(why));
    QVERIFY(panel.calibration().has_value());
    QVERIFY2(panel.calibration()->separation >= 3.5, qPrintable(why));
    QVERIFY2(why.startsWith("Calibrated: rest ") && why.contains("separation d = "),
             qPrintable(why));
  }

  void calibrationOnARestOnlyStreamIsRefusedWithWhatToDo() {
    QVERIFY(m_armband->load(test::MockArmband::restOnlyRecording()));
    ui::EmgSourcePanel panel("myo");
    QString why;
    QVERIFY2(m_armband->connect(panel, &why), qPrintable(why));
    QVERIFY2(!m_armband->calibrate(panel, &why), qPrintable(why));
    QVERIFY(!panel.calibration().has_value());
    QVERIFY2(why.startsWith("Calibration refused: flexion does not stand out from rest"),
             qPrintable(why));
    QVERIFY2(why.contains("at least 3.5 needed") && why.contains("calibrate again"),
             qPrintable(why));
    ui::SessionSetup setup;
    QString error;
    QVERIFY(!panel.fillSetup(setup, &error));
    QVERIFY2(error.contains("Calibrate"), qPrintable(error));
  }

  void resumeRequestGoesOnceTheSessionResumes() {
    ui::EmgSourcePanel panel("myo");
    QString why;
    QVERIFY2(m_armband->connect(panel, &why), qPrintable(why));
    panel.setSessionLive(true, false);
    QVERIFY(mock().command(QStringLiteral("drop")));
    QTRY_VERIFY_WITH_TIMEOUT(panel.statusText().contains("session paused itself"), kWaitMs);
    panel.setSessionLive(true, true);  // the runner paused on the fault
    QTRY_VERIFY_WITH_TIMEOUT(panel.statusText() == "Streaming again: resume the session (F6).",
                             kWaitMs);
    panel.setSessionLive(true, false);  // resumed
    QCOMPARE(panel.statusText(), QString("Streaming."));
  }

  void resumeRequestGoesOnceTheSessionStops() {
    ui::EmgSourcePanel panel("myo");
    QString why;
    QVERIFY2(m_armband->connect(panel, &why), qPrintable(why));
    panel.setSessionLive(true, true);
    QVERIFY(mock().command(QStringLiteral("drop")));
    QTRY_VERIFY_WITH_TIMEOUT(panel.statusText() == "Streaming again: resume the session (F6).",
                             kWaitMs);
    panel.setSessionLive(false);  // stopped instead
    QCOMPARE(panel.statusText(), QString("Streaming."));
  }

  void linkLostDuringASessionSaysSoInFull() {
    ui::EmgSourcePanel panel("myo");
    QString why;
    QVERIFY2(m_armband->connect(panel, &why), qPrintable(why));
    QVERIFY(mock().command(QStringLiteral("refuse 100")));
    panel.setSessionLive(true, false);
    QVERIFY(mock().command(QStringLiteral("drop")));
    QTRY_VERIFY_WITH_TIMEOUT(panel.statusText().startsWith("The link to the armband was lost"),
                             kWaitMs);
    const QString text = panel.statusText();
    QVERIFY2(!text.contains(".."), qPrintable(text));
    QVERIFY2(text.contains("(no EMG") || text.contains("(the armband disconnected)"),
             qPrintable(text));
    QVERIFY2(text.contains("resume it (F6)"), qPrintable(text));
    auto* status = panel.findChild<QLabel*>(QStringLiteral("myoStatus"));
    QVERIFY(status->wordWrap());  // all of it shows, however narrow the panel
  }

  void armbandButtonsAreOffWithAReasonWhileASessionRuns() {
    ui::EmgSourcePanel panel("myo");
    QString why;
    QVERIFY2(m_armband->connect(panel, &why), qPrintable(why));
    QTest::mouseClick(button(panel, "myoDisconnect"), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(button(panel, "myoScan")->isEnabled(), kWaitMs);
    panel.setSessionLive(true);
    for (const char* name : {"myoScan", "myoConnect", "myoCalibrate", "myoDisconnect"}) {
      QVERIFY2(!button(panel, name)->isEnabled(), name);
      QVERIFY2(button(panel, name)->toolTip().contains("session runs"), name);
    }
    panel.setSessionLive(false);
    QVERIFY(button(panel, "myoScan")->isEnabled());
    QVERIFY(button(panel, "myoScan")->toolTip().isEmpty());
  }

  void panelNotNeededSaysWhyAndWhatToDo() {
    ui::EmgSourcePanel panel("simulated");
    panel.show();
    auto* note = panel.findChild<QLabel*>(QStringLiteral("emgNotNeeded"));
    QVERIFY(note && !note->isVisible());
    panel.setNeeded(false);
    QVERIFY(!button(panel, "myoScan")->isEnabled());
    QVERIFY(note->isVisible() && note->isEnabled());
    QVERIFY2(note->text().contains("C and C+F") && note->text().contains("choose one of them"),
             qPrintable(note->text()));
    panel.setNeeded(true);
    QVERIFY(!note->isVisible());
    QVERIFY(button(panel, "myoScan")->isEnabled());
  }
};

QTEST_MAIN(EmgSourcePanelTest)
#include "test_emg_source_panel.moc"

// The real Myo client and `acrl-cli myo`, over QtBluetooth's BlueZ D-Bus backend, against the
// mock BlueZ (mock_bluez.py) on a private bus. The mock streams a real recording; the expected
// samples are that file's lines, read here independently.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/device/myo_client.h"
#include "core/device/myo_scanner.h"
#include "core/emg/raw_emg_file.h"
#include "tests/device/mock_bluez.h"
#include "tests/device/run_scan.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {

using myo::MyoError;

const QString kMyoAddress = QStringLiteral("D0:5F:B8:21:54:71");
const std::string kRecording =
    std::string(ACRL_SOURCE_DIR) + "/tests/data/myo-readings/21547-1/1.txt";
constexpr int kWaitMs = 20000;  // generous: a loaded 2-core machine

// The recording's samples: the first eight fields of each line.
const std::vector<myo::EmgSample>& recordingSamples() {
  static const std::vector<myo::EmgSample> samples = [] {
    std::vector<myo::EmgSample> out;
    std::ifstream in(kRecording);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      std::stringstream fields(line);
      myo::EmgSample s{};
      std::string field;
      for (int c = 0; c < myo::kEmgChannels && std::getline(fields, field, ','); ++c)
        s[c] = static_cast<std::int8_t>(std::stoi(field));
      out.push_back(s);
    }
    return out;
  }();
  return samples;
}

// CI systems set CI to a non-empty value ("true", "1"): there a missing dependency fails.
bool runningOnCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && *ci != '\0';
}

class MockBluezEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    static int argc = 1;
    static char name[] = "test_myo_mock_bluez";
    static char* argv[] = {name, nullptr};
    m_app = new QCoreApplication(argc, argv);
    if (QStandardPaths::findExecutable(QStringLiteral("dbus-daemon")).isEmpty()) {
      unavailable = "no dbus-daemon on PATH (Debian package dbus)";
      return;
    }
    if (QProcess::execute(QStringLiteral("/usr/bin/python3"),
                          {QStringLiteral("-c"), QStringLiteral("import dbus, gi")}) != 0) {
      unavailable =
          "/usr/bin/python3 cannot import dbus and gi (Debian packages python3-dbus "
          "and python3-gi)";
      return;
    }
    const QString dir = QStringLiteral(ACRL_SOURCE_DIR "/tests/device/");
    try {
      mock = new test::MockBluez(dir + "mock_bus.conf", dir + "mock_bluez.py",
                                 QString::fromStdString(kRecording));
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  void TearDown() override {
    delete mock;
    mock = nullptr;
  }

  std::string unavailable;
  std::string error;
  test::MockBluez* mock = nullptr;

 private:
  QCoreApplication* m_app = nullptr;  // lives to the end of the process, like Qt's statics
};

MockBluezEnvironment* const g_env = static_cast<MockBluezEnvironment*>(
    ::testing::AddGlobalTestEnvironment(new MockBluezEnvironment));

// What a client reported, collected from its signals.
struct ClientLog {
  std::vector<myo::TimedSample> samples;
  std::vector<std::size_t> connectionStarts = {0};  ///< where each connection's samples begin
  bool ready = false, started = false, stopped = false;
  int stalls = 0, resumes = 0;
  double stalledAtS = -1.0;
  MyoError failure = MyoError::kNone;
  QString detail;

  void attach(myo::MyoClient& c) {
    QObject::connect(&c, &myo::MyoClient::armbandReady, [this] { ready = true; });
    QObject::connect(&c, &myo::MyoClient::streamingStarted, [this] { started = true; });
    QObject::connect(&c, &myo::MyoClient::samplesReceived,
                     [this](const std::vector<myo::TimedSample>& s) {
                       samples.insert(samples.end(), s.begin(), s.end());
                     });
    QObject::connect(&c, &myo::MyoClient::linkStalled, [this, &c](MyoError, const QString& d) {
      ++stalls;
      stalledAtS = c.nowS();
      detail = d;
    });
    QObject::connect(&c, &myo::MyoClient::streamingResumed, [this] {
      ++resumes;
      connectionStarts.push_back(samples.size());
    });
    QObject::connect(&c, &myo::MyoClient::failed, [this](MyoError e, const QString& d) {
      failure = e;
      detail = d;
    });
    QObject::connect(&c, &myo::MyoClient::stopped, [this] { stopped = true; });
  }
};

struct CliResult {
  int code = -1;
  std::string out, err;
};

class MockBluezTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!g_env->unavailable.empty()) {
      // on CI a skip would leave the Bluetooth client untested under a green run
      if (runningOnCi())
        FAIL() << "CI is set, so the mock BlueZ must run, but it cannot: " << g_env->unavailable
               << ". ./dev.sh installs what it needs.";
      GTEST_SKIP() << g_env->unavailable << " (with CI set, this fails)";
    }
    ASSERT_NE(g_env->mock, nullptr) << g_env->error;
    ASSERT_TRUE(mock().command(QStringLiteral("reset"))) << mock().log();
    m_from = mock().events().size();
  }

  static test::MockBluez& mock() { return *g_env->mock; }
  static bool waitFor(const std::function<bool()>& done, int timeoutMs = kWaitMs) {
    return test::MockBluez::waitFor(done, timeoutMs);
  }

  // The values written to the command characteristic since the test began, as hex.
  std::vector<std::string> commandWrites() const {
    std::vector<std::string> out;
    for (const QJsonObject& e : mock().events("write", m_from)) {
      if (e.value("uuid").toString() !=
          QString::fromStdString(myo::uuid(myo::kCommandCharacteristic)))
        continue;
      EXPECT_EQ(e.value("type").toString(), "request") << "every command is WriteWithResponse";
      out.push_back(e.value("value").toString().toStdString());
    }
    return out;
  }

  // The recording's lines the mock delivered since the test began, one list per connection.
  std::vector<std::vector<int>> deliveredPerConnection() const {
    std::vector<std::vector<int>> out;
    const auto& events = mock().events();
    for (std::size_t i = m_from; i < events.size(); ++i) {
      const QString name = events[i].value("event").toString();
      if (name == "connect") out.emplace_back();
      if (name != "stream" || out.empty()) continue;
      for (int line = events[i].value("first").toInt(); line < events[i].value("end").toInt();
           ++line)
        out.back().push_back(line);
    }
    out.erase(std::remove_if(out.begin(), out.end(), [](const auto& g) { return g.empty(); }),
              out.end());
    return out;
  }

  // Checks the samples of each connection (`received`, split at `starts`) against what the
  // mock delivered on it: the same values in the same order, on a gapless timeline, after at
  // most a second of samples dropped while the four characteristics were being subscribed.
  void expectDelivered(const std::vector<myo::TimedSample>& received,
                       std::vector<std::size_t> starts) const {
    const std::vector<std::vector<int>> delivered = deliveredPerConnection();
    ASSERT_EQ(starts.size(), delivered.size()) << "connections that streamed";
    starts.push_back(received.size());
    const auto& lines = recordingSamples();
    for (std::size_t g = 0; g < delivered.size(); ++g) {
      const std::size_t begin = starts[g], count = starts[g + 1] - begin;
      ASSERT_GE(delivered[g].size(), count) << "connection " << g;
      const std::size_t preRoll = delivered[g].size() - count;
      EXPECT_LE(preRoll, 200u) << "connection " << g;
      for (std::size_t i = 0; i < count; ++i) {
        const myo::TimedSample& s = received[begin + i];
        ASSERT_TRUE(s.channels == lines[delivered[g][preRoll + i]])
            << "connection " << g << " sample " << i;
        ASSERT_EQ(s.index, received[begin].index + static_cast<std::int64_t>(i))
            << "connection " << g;
      }
      if (g > 0 && count > 0) {
        EXPECT_GT(received[begin].index, received[begin - 1].index);
      }
    }
  }

  // Scans for the mock's armband; returns false (with a failure) if it is not found.
  static bool findMyo(QBluetoothDeviceInfo* device) {
    const test::ScanResult r = test::runScan(kWaitMs, kWaitMs, kMyoAddress);
    EXPECT_EQ(r.error, MyoError::kNone) << myo::myoErrorName(r.error);
    if (r.devices.empty()) return false;
    *device = r.devices.front().info;
    return true;
  }

  // Finds the armband, gives the mock `condition`, connects with `config` and returns how the
  // client failed (kNone if it did not fail in time); `elapsedMs` receives the time it took.
  static MyoError connectFailure(const myo::MyoClientConfig& config, const char* condition,
                                 qint64* elapsedMs = nullptr) {
    myo::MyoClient client(config);
    ClientLog log;
    log.attach(client);
    QBluetoothDeviceInfo device;
    if (!findMyo(&device)) return MyoError::kNone;
    EXPECT_TRUE(mock().command(QString::fromLatin1(condition)));
    QElapsedTimer clock;
    clock.start();
    client.start(device);
    EXPECT_TRUE(waitFor([&] { return log.failure != MyoError::kNone; }));
    if (elapsedMs) *elapsedMs = clock.elapsed();
    return log.failure;
  }

  // Streams, has the mock interrupt the link with `command`, and waits until the client
  // reconnected and streamed `samples` more; returns when the link was reported stalled (on
  // the client's clock, from the command).
  static double interruptAndResume(myo::MyoClient& client, ClientLog& log, const char* command,
                                   std::size_t samples) {
    startAndStream(client, log, samples);
    const double beforeS = client.nowS();
    EXPECT_TRUE(mock().command(QString::fromLatin1(command)));
    EXPECT_TRUE(waitFor([&] { return log.stalls > 0; }));
    EXPECT_TRUE(waitFor([&] { return log.resumes > 0; })) << myo::myoErrorName(log.failure);
    const std::size_t atResume = log.samples.size();
    EXPECT_TRUE(waitFor([&] { return log.samples.size() >= atResume + samples; }));
    stopAndWait(client, log);
    return log.stalledAtS - beforeS;
  }

  static myo::MyoClientConfig fastConfig() {
    myo::MyoClientConfig config;
    config.connectTimeoutMs = 8000;
    config.firstBackoffMs = 100;
    return config;
  }

  // Connects `client` and waits until it streams `samples` samples.
  static void startAndStream(myo::MyoClient& client, ClientLog& log, std::size_t samples) {
    QBluetoothDeviceInfo device;
    ASSERT_TRUE(findMyo(&device));
    client.start(device);
    ASSERT_TRUE(waitFor([&] { return log.started || log.failure != MyoError::kNone; }))
        << "no streamingStarted";
    ASSERT_EQ(log.failure, MyoError::kNone) << log.detail.toStdString();
    ASSERT_TRUE(waitFor([&] { return log.samples.size() >= samples; })) << log.samples.size();
  }

  static void stopAndWait(myo::MyoClient& client, ClientLog& log) {
    client.stop();
    ASSERT_TRUE(waitFor([&] { return log.stopped; })) << "no stopped()";
  }

  // Runs acrl-cli ARGS to completion on the mock's bus; stdout and stderr are captured.
  static CliResult runCli(const QStringList& args, int timeoutMs = 60000) {
    QProcess p;
    p.setChildProcessModifier([] { ::prctl(PR_SET_PDEATHSIG, SIGKILL); });
    p.start(QStringLiteral(ACRL_CLI_PATH), QStringList{QStringLiteral("myo")} + args);
    CliResult r;
    if (!p.waitForStarted(10000)) return r;
    waitFor([&] { return p.state() == QProcess::NotRunning; }, timeoutMs);
    if (p.state() != QProcess::NotRunning) {
      p.kill();
      p.waitForFinished(3000);
      return r;
    }
    if (p.exitStatus() == QProcess::NormalExit) r.code = p.exitCode();
    r.out = p.readAllStandardOutput().toStdString();
    r.err = p.readAllStandardError().toStdString();
    return r;
  }

  std::size_t m_from = 0;
};

// What `acrl-cli myo record` printed at the end.
struct RecordSummary {
  long long received = -1, expected = -1, missing = -1, gaps = -1;
  long long lastGapCount = 0, lastGapFirst = -1;
};

RecordSummary recordSummary(const std::string& out) {
  RecordSummary s;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    std::sscanf(line.c_str(), "samples received: %lld of %lld expected (%lld missing)", &s.received,
                &s.expected, &s.missing);
    std::sscanf(line.c_str(), "gaps: %lld", &s.gaps);
    long long count = 0, first = 0;
    if (std::sscanf(line.c_str(), " %lld samples missing from sample %lld", &count, &first) == 2) {
      s.lastGapCount = count;
      s.lastGapFirst = first;
    }
  }
  return s;
}

// The link was lost at the end: what never came after the file's last sample is missing, as
// the last gap, and received + missing = expected.
void expectTailCounted(const RecordSummary& s, const EmgRecording& recording) {
  ASSERT_GE(s.received, 0) << "no summary";
  EXPECT_GT(s.missing, 0);
  EXPECT_GE(s.gaps, 1);
  EXPECT_EQ(s.received + s.missing, s.expected);
  EXPECT_EQ(s.lastGapFirst, recording.sampleIndices.back() + 1);
  EXPECT_EQ(s.lastGapFirst + s.lastGapCount, s.expected);
}

const std::vector<std::string> kStartup = {"090101", "0103030000", "030101"};
// a reconnect repeats the start-up without the vibration (030101)
const std::vector<std::string> kReconnect = {"090101", "0103030000"};
const std::vector<std::string> kShutdown = {"0103000000", "090100"};

std::vector<std::string> concat(std::initializer_list<std::vector<std::string>> parts) {
  std::vector<std::string> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

TEST_F(MockBluezTest, ScanListsTheArmbandWithAddressNameAndRssi) {
  const test::ScanResult r = test::runScan(1500, kWaitMs);
  ASSERT_TRUE(r.ended);
  ASSERT_EQ(r.devices.size(), 1u) << mock().log();
  EXPECT_EQ(r.devices[0].address, kMyoAddress);
  EXPECT_EQ(r.devices[0].name, "Myo");
  EXPECT_EQ(r.devices[0].rssiDbm, -52);
}

TEST_F(MockBluezTest, StreamsEverySampleInOrderAt200HzAndLeavesTheArmbandAsFound) {
  myo::MyoClient client(fastConfig());
  ClientLog log;
  log.attach(client);
  startAndStream(client, log, 600);  // 3 s
  const double rateHz = client.timeline().sampleRateHz(client.nowS());
  stopAndWait(client, log);

  EXPECT_EQ(mock().count("connect", m_from), 1);
  EXPECT_EQ(commandWrites(), concat({kStartup, kShutdown}));
  // all four EMG characteristics subscribed, before the vibration that ends the start-up
  std::vector<std::string> subscribed;
  for (const QJsonObject& e : mock().events("notify", m_from))
    if (e.value("on").toBool()) subscribed.push_back(e.value("uuid").toString().toStdString());
  std::vector<std::string> expected;
  for (std::uint16_t id : myo::kEmgCharacteristics) expected.push_back(myo::uuid(id));
  EXPECT_EQ(subscribed, expected);

  // every sample the mock delivered arrived, in order, on a gapless 200 Hz timeline
  ASSERT_GE(log.samples.size(), 600u);
  expectDelivered(log.samples, log.connectionStarts);
  EXPECT_EQ(log.samples.front().index, 0);
  EXPECT_EQ(client.timeline().samplesReceived(), static_cast<std::int64_t>(log.samples.size()));
  EXPECT_TRUE(client.timeline().gaps().empty());
  EXPECT_NEAR(rateHz, 200.0, 20.0);
  EXPECT_EQ(client.armband().firmware, "1.5.1970");
  EXPECT_EQ(client.armband().batteryPercent, 87);
  EXPECT_EQ(mock().count("disconnect", m_from), 1);
}

TEST_F(MockBluezTest, FilteredModeAsksForFilteredEmg) {
  myo::MyoClientConfig config = fastConfig();
  config.emgMode = myo::EmgMode::kFiltered;
  myo::MyoClient client(config);
  ClientLog log;
  log.attach(client);
  startAndStream(client, log, 20);
  stopAndWait(client, log);
  EXPECT_EQ(commandWrites(), concat({{"090101", "0103020000", "030101"}, kShutdown}));
}

TEST_F(MockBluezTest, StaleLinkTriggersTheWatchdogThenReconnectsAndStreamsAgain) {
  myo::MyoClient client(fastConfig());
  ClientLog log;
  log.attach(client);
  const double stalledAfterS = interruptAndResume(client, log, "stall", 200);
  EXPECT_GE(stalledAfterS, 0.9) << "the watchdog waits 1 s without EMG";
  EXPECT_NE(log.detail.indexOf("no EMG"), -1) << log.detail.toStdString();
  EXPECT_EQ(client.reconnects(), 1);
  EXPECT_EQ(mock().count("connect", m_from), 2);
  EXPECT_EQ(commandWrites(), concat({kStartup, kReconnect, kShutdown}));
  expectDelivered(log.samples, log.connectionStarts);
}

TEST_F(MockBluezTest, DroppedLinkIsReportedAtOnceAndReconnected) {
  myo::MyoClient client(fastConfig());
  ClientLog log;
  log.attach(client);
  EXPECT_LT(interruptAndResume(client, log, "drop", 100), 0.9) << "a disconnect needs no watchdog";
  EXPECT_EQ(client.reconnects(), 1);
  EXPECT_EQ(commandWrites(), concat({kStartup, kReconnect, kShutdown}));
  expectDelivered(log.samples, log.connectionStarts);
}

TEST_F(MockBluezTest, ArmbandVibratesOnlyOnTheFirstOfSeveralReconnects) {
  myo::MyoClient client(fastConfig());
  ClientLog log;
  log.attach(client);
  startAndStream(client, log, 50);
  for (int drop = 1; drop <= 2; ++drop) {
    ASSERT_TRUE(mock().command(QStringLiteral("drop")));
    ASSERT_TRUE(waitFor([&] { return log.resumes == drop; })) << myo::myoErrorName(log.failure);
  }
  stopAndWait(client, log);
  EXPECT_EQ(mock().count("connect", m_from), 3);
  const std::vector<std::string> writes = commandWrites();
  EXPECT_EQ(std::count(writes.begin(), writes.end(), "030101"), 1);
  EXPECT_EQ(writes, concat({kStartup, kReconnect, kReconnect, kShutdown}));
}

TEST_F(MockBluezTest, ClientToldNotToVibrateStartsWithoutTheVibration) {
  myo::MyoClientConfig config = fastConfig();
  config.vibrateOnConnect = false;
  myo::MyoClient client(config);
  ClientLog log;
  log.attach(client);
  startAndStream(client, log, 20);
  stopAndWait(client, log);
  EXPECT_EQ(commandWrites(), concat({kReconnect, kShutdown}));
}

TEST_F(MockBluezTest, ReconnectingGivesUpAfterTheBoundedAttempts) {
  myo::MyoClientConfig config = fastConfig();
  config.reconnectAttempts = 2;
  myo::MyoClient client(config);
  ClientLog log;
  log.attach(client);
  startAndStream(client, log, 50);
  ASSERT_TRUE(mock().command(QStringLiteral("refuse 100")));
  ASSERT_TRUE(mock().command(QStringLiteral("drop")));
  ASSERT_TRUE(waitFor([&] { return log.failure != MyoError::kNone; }));
  EXPECT_EQ(log.failure, MyoError::kLinkLost);
  EXPECT_EQ(log.stalls, 1);
  EXPECT_EQ(mock().count("connect", m_from), 1 + 2);
  EXPECT_EQ(client.state(), myo::MyoClient::State::kFailed);
}

TEST_F(MockBluezTest, ConnectTimesOutWhenServicesNeverResolve) {
  myo::MyoClientConfig config = fastConfig();
  config.connectTimeoutMs = 1500;
  config.connectAttempts = 1;
  qint64 elapsedMs = 0;
  EXPECT_EQ(connectFailure(config, "hang 1", &elapsedMs), MyoError::kConnectTimeout);
  EXPECT_GE(elapsedMs, 1400);
  EXPECT_TRUE(commandWrites().empty());
}

TEST_F(MockBluezTest, RefusedConnectionIsReportedAfterItsAttempts) {
  myo::MyoClientConfig config = fastConfig();
  config.connectAttempts = 2;
  EXPECT_EQ(connectFailure(config, "refuse 5"), MyoError::kConnectionRefused);
  EXPECT_EQ(mock().count("connect", m_from), 2);
}

TEST_F(MockBluezTest, MissingEmgServiceIsReported) {
  EXPECT_EQ(connectFailure(fastConfig(), "hide-emg on"), MyoError::kServicesMissing);
  EXPECT_TRUE(commandWrites().empty());
}

// The scanner's failure under one mock condition.
MyoError scanError(test::MockBluez& mock, const QString& condition) {
  EXPECT_TRUE(mock.command(condition));
  const test::ScanResult r = test::runScan(1000, kWaitMs);
  EXPECT_TRUE(r.ended);
  return r.error;
}

TEST_F(MockBluezTest, ScanWithoutAnAdapterObjectFailsWithNoAdapter) {
  EXPECT_EQ(scanError(mock(), QStringLiteral("adapter remove")), MyoError::kNoAdapter);
}

TEST_F(MockBluezTest, ScanWithTheAdapterOffFailsWithAdapterOff) {
  EXPECT_EQ(scanError(mock(), QStringLiteral("adapter off")), MyoError::kAdapterOff);
}

TEST_F(MockBluezTest, ScanRefusedByTheBusPolicyFailsWithPermissionDenied) {
  EXPECT_EQ(scanError(mock(), QStringLiteral("deny on")), MyoError::kPermissionDenied);
}

// ---- acrl-cli myo, end to end
// ---------------------------------------------------------------------

TEST_F(MockBluezTest, CliScanListsTheArmband) {
  const CliResult r = runCli({"scan", "--seconds", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find(kMyoAddress.toStdString()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Myo"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-52 dBm"), std::string::npos) << r.out;
}

TEST_F(MockBluezTest, CliScanWithoutAnAdapterExits3) {
  ASSERT_TRUE(mock().command(QStringLiteral("adapter remove")));
  const CliResult r = runCli({"scan", "--seconds", "1"});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("No Bluetooth adapter"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

TEST_F(MockBluezTest, CliScanFindingNoArmbandExits4) {
  ASSERT_TRUE(mock().command(QStringLiteral("hide-device on")));
  const CliResult r = runCli({"scan", "--seconds", "1"});
  EXPECT_EQ(r.code, 4) << r.err;
}

TEST_F(MockBluezTest, CliRecordWritesEverySampleAndKeepsAnExistingFile) {
  test::TempDir dir("acrl-myo-record");
  const std::string out = (dir.path() / "emg.txt").string();
  const CliResult r = runCli({"record", "--seconds", "2", "--out", QString::fromStdString(out)});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("samples received"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sample rate"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gaps: 0"), std::string::npos) << r.out;
  EXPECT_EQ(commandWrites(), concat({kStartup, kShutdown}));

  const EmgRecording recording = readRawEmgFile(out);
  ASSERT_GE(recording.samples.size(), 350u);
  std::vector<myo::TimedSample> written;
  for (std::size_t i = 0; i < recording.samples.size(); ++i)
    written.push_back({recording.sampleIndices[i], recording.samples[i]});
  expectDelivered(written, {0});

  const CliResult again =
      runCli({"record", "--seconds", "1", "--out", QString::fromStdString(out)});
  EXPECT_EQ(again.code, 2) << again.err;
  EXPECT_EQ(readRawEmgFile(out).samples.size(), written.size()) << "the first file is kept";
}

TEST_F(MockBluezTest, CliRecordWhoseLinkCannotBeRestoredExits6AndKeepsTheSamples) {
  test::TempDir dir("acrl-myo-record");
  const std::string out = (dir.path() / "emg.txt").string();
  QProcess p;
  p.setChildProcessModifier([] { ::prctl(PR_SET_PDEATHSIG, SIGKILL); });
  p.start(QStringLiteral(ACRL_CLI_PATH),
          {"myo", "record", "--seconds", "60", "--out", QString::fromStdString(out)});
  // the writer flushes once per second of samples: wait for the first second on disk, then
  // take the armband away for good
  const QString part = QString::fromStdString(out + ".part");
  ASSERT_TRUE(waitFor([&] { return QFileInfo(part).size() > 4000; }, 30000));
  ASSERT_TRUE(mock().command(QStringLiteral("refuse 100")));
  ASSERT_TRUE(mock().command(QStringLiteral("drop")));
  ASSERT_TRUE(waitFor([&] { return p.state() == QProcess::NotRunning; }, 60000));
  EXPECT_EQ(p.exitCode(), 6) << p.readAllStandardError().toStdString();
  const EmgRecording recording = readRawEmgFile(out);
  std::vector<myo::TimedSample> written;
  for (std::size_t i = 0; i < recording.samples.size(); ++i)
    written.push_back({recording.sampleIndices[i], recording.samples[i]});
  expectDelivered(written, {0});
  // the lost tail is counted: it read "466 of 1191 expected (0 missing)" and "gaps: 0"
  const RecordSummary summary = recordSummary(p.readAllStandardOutput().toStdString());
  expectTailCounted(summary, recording);
}

// --seconds ran out while reconnecting: that is a lost link (exit 6), not a finished recording
TEST_F(MockBluezTest, CliRecordWhoseTimeRunsOutWhileReconnectingExits6) {
  test::TempDir dir("acrl-myo-record");
  const std::string out = (dir.path() / "emg.txt").string();
  QProcess p;
  p.setChildProcessModifier([] { ::prctl(PR_SET_PDEATHSIG, SIGKILL); });
  p.start(QStringLiteral(ACRL_CLI_PATH),
          {"myo", "record", "--seconds", "3", "--out", QString::fromStdString(out)});
  const QString part = QString::fromStdString(out + ".part");
  ASSERT_TRUE(waitFor([&] { return QFileInfo(part).size() > 4000; }, 30000));
  // four reconnect attempts back off 0.25 + 0.5 + 1 + 2 s: still at it when the 3 s are up
  ASSERT_TRUE(mock().command(QStringLiteral("refuse 100")));
  ASSERT_TRUE(mock().command(QStringLiteral("drop")));
  ASSERT_TRUE(waitFor([&] { return p.state() == QProcess::NotRunning; }, 60000));
  const std::string err = p.readAllStandardError().toStdString();
  EXPECT_EQ(p.exitCode(), 6) << err;
  EXPECT_NE(err.find("not restored before the end of the recording"), std::string::npos) << err;
  const EmgRecording recording = readRawEmgFile(out);
  const RecordSummary summary = recordSummary(p.readAllStandardOutput().toStdString());
  expectTailCounted(summary, recording);
  EXPECT_LT(summary.expected, 3 * 200 + 50) << "counted up to the end of the 3 s, no further";
}

}  // namespace
}  // namespace acrl

// acrl-cli myo: scan for Myo armbands, and record raw EMG from one.
#include <QCoreApplication>
#include <QDateTime>
#include <QLoggingCategory>
#include <QTimer>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/qt_application.h"
#include "app/cli/subcommand.h"
#include "core/device/myo_client.h"
#include "core/device/myo_scanner.h"
#include "core/emg/raw_emg_file.h"
#include "core/io/text_file.h"

namespace acrl::cli {
namespace {

using myo::MyoError;

// Exit codes of `acrl-cli myo` beyond the shared ones (0 ok, 1 file error, 2 usage).
enum MyoExitCode { kExitBluetooth = 3, kExitNoDevice = 4, kExitConnect = 5, kExitLinkLost = 6 };

const char* const kExitCodesHelp =
    "Exit codes:\n"
    "  0  done\n"
    "  1  the output file could not be written\n"
    "  2  usage error (also: FILE exists and --force was not given)\n"
    "  3  no Bluetooth adapter, adapter off, or permission denied\n"
    "  4  no Myo armband found\n"
    "  5  connecting failed or timed out, or the device lacks the Myo services\n"
    "  6  the link was lost mid-recording and not restored: reconnecting failed, --seconds\n"
    "     ran out while reconnecting, or the link was down for more than 60 s (longer than\n"
    "     a raw-EMG log may hold without samples; the recording ends before that gap). The\n"
    "     samples so far are kept in FILE; the summary counts the lost ones as missing";

int exitCodeFor(MyoError error) {
  using E = MyoError;
  if (error == E::kNone) return kExitOk;
  if (error == E::kNoDeviceFound) return kExitNoDevice;
  if (error == E::kLinkLost) return kExitLinkLost;
  const bool adapter = error == E::kNoAdapter || error == E::kAdapterOff ||
                       error == E::kAdapterFailed || error == E::kPermissionDenied;
  return adapter ? kExitBluetooth : kExitConnect;  // the rest: refused, timed out, not a Myo
}

void printError(MyoError error, const QString& detail) {
  std::fprintf(stderr, "acrl-cli myo: %s (%s)\n", myo::myoErrorMessage(error), qPrintable(detail));
}

const Subcommand& scanSubcommand() {
  static const Subcommand command{
      "myo scan",
      "acrl-cli myo scan [--seconds N]",
      "Scans for Myo armbands (Bluetooth LE) and lists each one found: address,\n"
      "name and signal strength.\n\n" +
          std::string(kExitCodesHelp),
      {
          "--seconds N: how long to scan, default 5",
          "--verbose: show Qt's Bluetooth log on stderr",
      },
      ""};
  return command;
}

const Subcommand& recordSubcommand() {
  static const Subcommand command{
      "myo record",
      "acrl-cli myo record --seconds N --out FILE [options]",
      "Connects to a Myo armband, starts its EMG stream and writes every 200 Hz sample to\n"
      "FILE (the raw-EMG log, written as FILE.part and renamed when complete). A stale\n"
      "link (no EMG for 1 s) is reported and reconnected. At the end it prints the samples\n"
      "received, the sample rate and the gaps, and leaves the armband as it found it (EMG\n"
      "off, normal sleep). Ctrl-C stops early, the same way.\n\n" +
          std::string(kExitCodesHelp),
      {
          "--seconds N: how long to record, from the first sample",
          "--out FILE: raw-EMG log to write; an existing file is kept unless --force",
          "--force: overwrite an existing FILE",
          "--device ADDRESS: the armband's address (default: the first Myo found)",
          "--mode MODE: raw (default) or filtered: the armband's EMG mode",
          "--scan-seconds N: how long to look for the armband, default 10",
          "--verbose: log each connection step, and Qt's Bluetooth log, to stderr",
      },
      ""};
  return command;
}

std::string myoHelp() {
  return "Usage: acrl-cli myo scan [--seconds N]\n"
         "       acrl-cli myo record --seconds N --out FILE [--device ADDRESS]\n"
         "                           [--mode raw|filtered] [--force]\n\n"
         "Pilots and records with the Thalmic Myo armband over Bluetooth LE (BlueZ).\n"
         "'acrl-cli myo scan --help' and 'acrl-cli myo record --help' describe the options.\n\n" +
         std::string(kExitCodesHelp) + "\n";
}

// QtBluetooth needs an event loop; acrl-cli is otherwise a plain program. Qt's own Bluetooth
// warnings repeat what our one-line messages say, so they show only with --verbose.
std::unique_ptr<QCoreApplication> makeApplication(bool verbose) {
  if (!verbose) QLoggingCategory::setFilterRules(QStringLiteral("qt.bluetooth*=false"));
  if (QCoreApplication::instance()) return nullptr;
  return makeQtApplication<QCoreApplication>(false);
}

std::atomic<bool> g_interrupted{false};
extern "C" void onInterrupt(int) { g_interrupted = true; }

struct ScanOptions {
  int seconds = 5;
  bool verbose = false;
};

ScanOptions parseScanOptions(const Arguments& a) {
  return {static_cast<int>(a.integer("seconds", 5, 1, 3600)), a.has("verbose")};
}

int scan(const ScanOptions& o, SubcommandRun&) {
  const int seconds = o.seconds;
  const auto app = makeApplication(o.verbose);
  myo::MyoScanner scanner;
  int code = kExitOk;
  QObject::connect(&scanner, &myo::MyoScanner::deviceFound, [](const myo::MyoDeviceInfo& d) {
    std::printf("%s  %-12s %4d dBm\n", qPrintable(d.address), qPrintable(d.name), d.rssiDbm);
    std::fflush(stdout);
  });
  QObject::connect(&scanner, &myo::MyoScanner::finished, [&] {
    if (scanner.devices().empty()) {
      std::fprintf(stderr, "acrl-cli myo: %s (scanned %d s)\n",
                   myo::myoErrorMessage(MyoError::kNoDeviceFound), seconds);
      code = kExitNoDevice;
    }
    QCoreApplication::exit(0);
  });
  QObject::connect(&scanner, &myo::MyoScanner::failed, [&](MyoError error, const QString& detail) {
    printError(error, detail);
    code = exitCodeFor(error);
    QCoreApplication::exit(0);
  });
  scanner.start(seconds * 1000);
  QCoreApplication::exec();
  return code;
}

struct RecordOptions {
  int seconds = 0;
  int scanSeconds = 10;
  std::string out;
  QString device;
  myo::EmgMode mode = myo::EmgMode::kRaw;
  bool verbose = false;
};

RecordOptions parseRecordOptions(const Arguments& a) {
  RecordOptions o;
  if (!a.has("seconds")) throw UsageError("--seconds is required");
  if (a.value("out").empty()) throw UsageError("--out is required and must name a file");
  o.seconds = static_cast<int>(a.integer("seconds", 0, 1, 86400));
  o.scanSeconds = static_cast<int>(a.integer("scan-seconds", 10, 1, 3600));
  o.out = a.value("out");
  if (std::filesystem::exists(o.out) && !a.has("force"))
    throw UsageError(o.out + " already exists; pass --force to overwrite it");
  o.device = QString::fromStdString(a.value("device"));
  const std::string mode = a.value("mode", "raw");
  if (mode == "filtered")
    o.mode = myo::EmgMode::kFiltered;
  else if (mode != "raw")
    throw UsageError("--mode must be raw or filtered, not " + quotedForMessage(mode));
  o.verbose = a.has("verbose");
  return o;
}

void printSummary(const myo::MyoClient& client) {
  const myo::EmgTimeline& t = client.timeline();
  const double now = client.nowS();
  std::printf("armband: %s, firmware %s, battery %d %%\n", qPrintable(client.armband().address),
              client.armband().firmware.empty() ? "unknown" : client.armband().firmware.c_str(),
              client.armband().batteryPercent);
  std::printf("samples received: %lld of %lld expected (%lld missing)\n",
              static_cast<long long>(t.samplesReceived()),
              static_cast<long long>(t.samplesExpected(now)),
              static_cast<long long>(t.samplesMissing()));
  std::printf("sample rate: %.1f Hz\n", t.sampleRateHz(now));
  std::printf("gaps: %zu\n", t.gaps().size());
  for (const myo::SampleGap& g : t.gaps())
    std::printf("  %lld samples missing from sample %lld (t = %.3f s)\n",
                static_cast<long long>(g.count), static_cast<long long>(g.firstIndex),
                static_cast<double>(g.firstIndex) / myo::kEmgSampleRateHz);
  std::printf("reconnects: %d\n", client.reconnects());
}

// One recording: scan, connect, stream into the writer, stop. Runs the event loop.
class Recorder {
 public:
  explicit Recorder(RecordOptions options) : m_options(std::move(options)) {
    myo::MyoClientConfig config;
    config.emgMode = m_options.mode;
    m_client = std::make_unique<myo::MyoClient>(config);
  }

  int run() {
    // the first armband (or the one asked for) ends the scan
    QObject::connect(&m_scanner, &myo::MyoScanner::deviceFound, [this] { m_scanner.stop(); });
    QObject::connect(&m_scanner, &myo::MyoScanner::finished, [this] { onScanned(); });
    QObject::connect(&m_scanner, &myo::MyoScanner::failed,
                     [this](MyoError e, const QString& d) { end(e, d); });
    myo::MyoClient* c = m_client.get();
    QObject::connect(c, &myo::MyoClient::progress, [this](const QString& m) {
      if (m_options.verbose) std::fprintf(stderr, "acrl-cli myo: %s\n", qPrintable(m));
    });
    QObject::connect(c, &myo::MyoClient::armbandReady, [this] { openWriter(); });
    QObject::connect(c, &myo::MyoClient::streamingStarted, [this] {
      std::fprintf(stderr, "acrl-cli myo: recording %d s to %s\n", m_options.seconds,
                   m_options.out.c_str());
      QTimer::singleShot(m_options.seconds * 1000, m_client.get(), [this] { m_client->stop(); });
    });
    QObject::connect(c, &myo::MyoClient::samplesReceived,
                     [this](const std::vector<myo::TimedSample>& s) { append(s); });
    QObject::connect(c, &myo::MyoClient::linkStalled, [](MyoError, const QString& detail) {
      std::fprintf(stderr, "acrl-cli myo: link stalled (%s); reconnecting\n", qPrintable(detail));
    });
    QObject::connect(c, &myo::MyoClient::streamingResumed,
                     [] { std::fprintf(stderr, "acrl-cli myo: streaming again\n"); });
    QObject::connect(c, &myo::MyoClient::failed,
                     [this](MyoError e, const QString& d) { end(e, d); });
    QObject::connect(c, &myo::MyoClient::stopped, [this] { end(MyoError::kNone, {}); });
    // Ctrl-C stops the way --seconds does: the armband is left as found
    QTimer interruptPoll;
    QObject::connect(&interruptPoll, &QTimer::timeout, [this] {
      if (g_interrupted.exchange(false)) stopSoon();
    });
    interruptPoll.start(100);

    std::fprintf(stderr, "acrl-cli myo: looking for %s\n",
                 m_options.device.isEmpty() ? "a Myo armband" : qPrintable(m_options.device));
    m_scanner.start(m_options.scanSeconds * 1000, m_options.device);
    QCoreApplication::exec();
    return m_code;
  }

 private:
  void onScanned() {
    if (m_stopping) return;
    if (m_scanner.devices().empty()) {
      end(MyoError::kNoDeviceFound, QStringLiteral("scanned %1 s").arg(m_options.scanSeconds));
      return;
    }
    const myo::MyoDeviceInfo& d = m_scanner.devices().front();
    std::fprintf(stderr, "acrl-cli myo: connecting to %s (%s, %d dBm)\n", qPrintable(d.address),
                 qPrintable(d.name), d.rssiDbm);
    m_client->start(d.info);
  }

  void openWriter() {
    if (m_writer) return;  // a reconnect: keep writing the same file
    RawEmgHeader header;
    header.emgMode = m_options.mode == myo::EmgMode::kFiltered ? "filtered" : "raw";
    header.firmware = m_client->armband().firmware;
    header.batteryPercent = m_client->armband().batteryPercent;
    header.startedUtc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    header.sampleRateHz = myo::kEmgSampleRateHz;
    try {
      m_writer = std::make_unique<RawEmgWriter>(m_options.out, header);
    } catch (const std::exception& e) {
      fileFailed(e.what());
    }
  }

  void append(const std::vector<myo::TimedSample>& samples) {
    if (!m_writer || m_fileError || m_gapTooLong) return;
    try {
      for (const myo::TimedSample& s : samples) m_writer->append(s.index, s.channels);
    } catch (const RawEmgGapError& e) {
      // the log keeps what came before the gap and stays readable; the rest is another recording
      std::fprintf(stderr,
                   "acrl-cli myo: the link was down for %.1f s, longer than the %.0f s a raw-EMG "
                   "log may hold without samples; the recording ends before that gap\n",
                   e.gapS(), kMaxRawEmgGapS);
      m_gapTooLong = true;
      stopSoon();
    } catch (const std::exception& e) {
      fileFailed(e.what());
    }
  }

  void fileFailed(const std::string& what) {
    std::fprintf(stderr, "acrl-cli myo: %s\n", what.c_str());
    m_fileError = true;
    stopSoon();
  }

  void stopSoon() {
    m_stopping = true;
    if (m_scanner.isActive()) m_scanner.stop();  // onScanned() then connects to nothing
    m_client->stop();
  }

  void end(MyoError error, const QString& detail) {
    if (m_ended) return;
    m_ended = true;
    if (error == MyoError::kNone && m_client->timeline().endedLost()) {
      error = MyoError::kLinkLost;  // the recording's time ran out while reconnecting
      printError(error, QStringLiteral("not restored before the end of the recording"));
    } else if (error != MyoError::kNone) {
      printError(error, detail);
    }
    if (m_gapTooLong) error = MyoError::kLinkLost;
    m_code = m_fileError ? kExitFailure : exitCodeFor(error);
    if (m_writer) {
      printSummary(*m_client);
      try {
        if (!m_fileError) {
          m_writer->finish();
          std::printf("wrote %lld samples to %s\n",
                      static_cast<long long>(m_writer->samplesWritten()), m_options.out.c_str());
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "acrl-cli myo: %s\n", e.what());
        m_code = kExitFailure;
      }
    }
    QCoreApplication::exit(0);
  }

  RecordOptions m_options;
  myo::MyoScanner m_scanner;
  std::unique_ptr<myo::MyoClient> m_client;
  std::unique_ptr<RawEmgWriter> m_writer;
  bool m_fileError = false;
  bool m_gapTooLong = false;  // the writer refused a gap a raw-EMG log may not hold
  bool m_stopping = false;
  bool m_ended = false;
  int m_code = kExitOk;
};

int record(const RecordOptions& options, SubcommandRun&) {
  const auto app = makeApplication(options.verbose);
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  Recorder recorder(options);
  return recorder.run();
}

}  // namespace

std::vector<Subcommand> myoSubcommands() { return {scanSubcommand(), recordSubcommand()}; }

int myoCommand(const std::vector<std::string>& args) {
  const std::string sub = args.empty() ? std::string() : args[0];
  if (sub.empty() || sub == "--help" || sub == "-h" || sub == "help") {
    std::fprintf(sub.empty() ? stderr : stdout, "%s", myoHelp().c_str());
    return sub.empty() ? kExitUsage : kExitOk;
  }
  if (sub != "scan" && sub != "record") {
    std::fprintf(stderr, "acrl-cli myo: unknown subcommand \"%s\"; use scan or record\n",
                 sub.c_str());
    return kExitUsage;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (sub == "scan") return runSubcommand(rest, scanSubcommand(), parseScanOptions, scan);
  return runSubcommand(rest, recordSubcommand(), parseRecordOptions, record);
}

}  // namespace acrl::cli

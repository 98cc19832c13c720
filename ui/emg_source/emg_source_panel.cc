#include "ui/emg_source/emg_source_panel.h"

#include <QBluetoothDeviceInfo>
#include <QButtonGroup>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include "core/emg/emg_recording_reader.h"
#include "core/emg/recorded_emg_control.h"
#include "core/signals/simulated_emg.h"
#include "ui/emg_source/myo_error_text.h"
#include "ui/theme/theme_colours.h"

namespace acrl {
namespace ui {
namespace {

constexpr int kScanMs = 8000;
constexpr int kCalibrationPhaseMs = 5000;  // 5 s relaxed, then 5 s flexed
constexpr double kRecordingCalibrationS = 10.0;

// A session's handle on the panel's LiveControl: the panel keeps feeding it for as long as
// either holds it.
class SharedLiveControl final : public ControlSource {
 public:
  explicit SharedLiveControl(std::shared_ptr<LiveControl> live) : m_live(std::move(live)) {}
  double signal(std::int64_t step) override { return m_live->signal(step); }
  std::string name() const override { return m_live->name(); }
  std::optional<std::string> fault() const override { return m_live->fault(); }
  std::optional<std::chrono::steady_clock::time_point> newestSampleTime() const override {
    return m_live->newestSampleTime();
  }

 private:
  std::shared_ptr<LiveControl> m_live;
};

// A recording replayed in real time, one value per step (the runner keeps the time), looped;
// the first ten seconds calibrate the pipeline and are not replayed.
class RecordingControl final : public ControlSource {
 public:
  RecordingControl(EmgRecording recording, const EmgPipelineConfig& config,
                   const EmgCalibration& calibration)
      : m_recording(std::move(recording)),
        m_control(m_recording, config, calibration,
                  static_cast<std::int64_t>(kRecordingCalibrationS * m_recording.sampleRateHz()),
                  true) {}
  double signal(std::int64_t step) override { return m_control.signal(step); }
  std::string name() const override { return m_control.name(); }

 private:
  EmgRecording m_recording;  // outlives m_control, which reads it
  RecordedEmgControl m_control;
};

}  // namespace

EmgSourcePanel::EmgSourcePanel(const QString& initial, QWidget* parent)
    : QWidget(parent),
      m_box(new QGroupBox(tr("EMG source (conditions C and C+F)"), this)),
      m_notNeeded(new QLabel(this)),
      m_simulated(new QRadioButton(tr("Simulated participant"), this)),
      m_file(new QRadioButton(tr("Replay a recording"), this)),
      m_myo(new QRadioButton(tr("Myo armband"), this)),
      m_path(new QLineEdit(this)),
      m_browse(new QPushButton(tr("Browse…"), this)),
      m_scan(new QPushButton(tr("Scan"), this)),
      m_devices(new QComboBox(this)),
      m_connect(new QPushButton(tr("Connect"), this)),
      m_calibrate(new QPushButton(tr("Calibrate"), this)),
      m_disconnect(new QPushButton(tr("Disconnect"), this)),
      m_myoStatus(new QLabel(tr("Not connected."), this)),
      m_instruction(new QLabel(this)),
      m_pipeline(m_pipelineConfig) {
  buildLayout();
  if (initial.startsWith("file:")) {
    m_file->setChecked(true);
    m_path->setText(initial.mid(5));
  } else if (initial == "myo") {
    m_myo->setChecked(true);
  } else {
    m_simulated->setChecked(true);
  }
  connect(m_browse, &QPushButton::clicked, this, [this] {
    const QString file =
        QFileDialog::getOpenFileName(this, tr("EMG recording"), m_path->text(),
                                     tr("EMG recordings (*.txt *.csv);;All files (*)"));
    if (!file.isEmpty()) {
      m_path->setText(file);
      m_file->setChecked(true);
    }
  });
  connect(m_scan, &QPushButton::clicked, this, &EmgSourcePanel::scan);
  connect(m_connect, &QPushButton::clicked, this, &EmgSourcePanel::connectMyo);
  connect(m_disconnect, &QPushButton::clicked, this, &EmgSourcePanel::disconnectMyo);
  connect(m_calibrate, &QPushButton::clicked, this, &EmgSourcePanel::calibrate);
  connectScanner();
  m_calibrationTimer.setInterval(100);
  connect(&m_calibrationTimer, &QTimer::timeout, this, &EmgSourcePanel::calibrationTick);
  updateButtons();
}

EmgSourcePanel::~EmgSourcePanel() {
  if (m_live) m_live->setFault(tr("the Myo panel closed").toStdString());
}

void EmgSourcePanel::buildLayout() {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  // outside the group box, so it stays readable while the box is greyed out
  m_notNeeded->setObjectName("emgNotNeeded");
  m_notNeeded->setWordWrap(true);
  m_notNeeded->setText(
      tr("The EMG source is used in C and C+F only: choose one of them as the "
         "condition to use the armband or a recording."));
  m_notNeeded->setVisible(false);
  outer->addWidget(m_notNeeded);
  outer->addWidget(m_box);
  auto* grid = new QGridLayout(m_box);
  auto* group = new QButtonGroup(this);
  for (QRadioButton* r : {m_simulated, m_file, m_myo}) group->addButton(r);
  grid->addWidget(m_simulated, 0, 0, 1, 4);
  grid->addWidget(m_file, 1, 0);
  m_path->setPlaceholderText(tr("myo-readings .txt or raw-EMG .csv file"));
  grid->addWidget(m_path, 1, 1, 1, 2);
  grid->addWidget(m_browse, 1, 3);
  grid->addWidget(m_myo, 2, 0);
  m_devices->setMinimumContentsLength(24);
  m_devices->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  grid->addWidget(m_devices, 2, 1, 1, 2);
  grid->addWidget(m_scan, 2, 3);
  auto* myoButtons = new QHBoxLayout;
  for (QPushButton* b : {m_connect, m_calibrate, m_disconnect}) myoButtons->addWidget(b);
  grid->addLayout(myoButtons, 3, 1, 1, 3);
  m_myoStatus->setWordWrap(true);
  grid->addWidget(m_myoStatus, 4, 0, 1, 4);
  m_instruction->setStyleSheet("font-size: 20pt; font-weight: bold; " +
                               theme::textStyle(theme::instruction(palette())));
  m_instruction->setVisible(false);
  grid->addWidget(m_instruction, 5, 0, 1, 4);
  const std::pair<QWidget*, const char*> names[] = {{m_simulated, "emgSimulated"},
                                                    {m_file, "emgFile"},
                                                    {m_myo, "emgMyo"},
                                                    {m_path, "emgPath"},
                                                    {m_browse, "emgBrowse"},
                                                    {m_scan, "myoScan"},
                                                    {m_devices, "myoDevices"},
                                                    {m_connect, "myoConnect"},
                                                    {m_calibrate, "myoCalibrate"},
                                                    {m_disconnect, "myoDisconnect"},
                                                    {m_myoStatus, "myoStatus"},
                                                    {m_instruction, "emgInstruction"}};
  for (const auto& [widget, name] : names) widget->setObjectName(name);
  m_devices->setAccessibleName(tr("Myo armbands found"));
  m_devices->setAccessibleDescription(tr("The armbands Scan found: choose the participant's"));
  connect(group, &QButtonGroup::buttonToggled, this, [this] {
    updateButtons();
    emit healthChanged();
  });
}

void EmgSourcePanel::connectScanner() {
  connect(&m_scanner, &myo::MyoScanner::deviceFound, this, [this](const myo::MyoDeviceInfo& d) {
    m_devices->addItem(tr("%1  %2  (%3 dBm)").arg(d.name, d.address).arg(d.rssiDbm), d.address);
    setMyoStatus(tr("Found %1; Connect now, or wait for the scan to list others.").arg(d.address));
    updateButtons();
  });
  connect(&m_scanner, &myo::MyoScanner::finished, this, [this] {
    if (m_client) return;  // Connect ended the scan; the connection's messages follow
    setMyoStatus(m_scanner.devices().empty() ? myoErrorText(myo::MyoError::kNoDeviceFound)
                                             : tr("%n armband(s) found.", nullptr,
                                                  static_cast<int>(m_scanner.devices().size())));
    updateButtons();
  });
  connect(&m_scanner, &myo::MyoScanner::failed, this,
          [this](myo::MyoError e, const QString& detail) {
            setMyoStatus(myoErrorText(e, detail));
            updateButtons();
          });
}

void EmgSourcePanel::setMyoStatus(const QString& text) {
  m_askingResume = false;
  m_myoStatus->setText(text);
  emit healthChanged();
}

void EmgSourcePanel::scan() {
  m_devices->clear();
  setMyoStatus(tr("Scanning for Myo armbands…"));
  m_scanner.start(kScanMs);
  updateButtons();
}

void EmgSourcePanel::connectMyo() {
  const int index = m_devices->currentIndex();
  if (index < 0 || index >= static_cast<int>(m_scanner.devices().size())) return;
  const QBluetoothDeviceInfo device = m_scanner.devices()[static_cast<std::size_t>(index)].info;
  m_myo->setChecked(true);
  myo::MyoClientConfig config;
  config.vibrateOnConnect = !m_greeted;
  m_client = std::make_unique<myo::MyoClient>(config);
  m_scanner.stop();  // the armband is chosen: the rest of the scan would only compete with it
  m_live = std::make_shared<LiveControl>("myo");
  m_pipeline.reset();
  connectClient();
  setMyoStatus(tr("Connecting to %1…").arg(m_devices->currentData().toString()));
  m_client->start(device);
  updateButtons();
}

void EmgSourcePanel::connectClient() {
  connect(m_client.get(), &myo::MyoClient::samplesReceived, this, &EmgSourcePanel::onSamples);
  // the first connection's steps show; a reconnect's would hide why the link is down
  connect(m_client.get(), &myo::MyoClient::progress, this, [this](const QString& m) {
    if (m_client->state() == myo::MyoClient::State::kConnecting) m_myoStatus->setText(m);
  });
  connect(m_client.get(), &myo::MyoClient::streamingStarted, this, [this] {
    m_greeted = true;
    setMyoStatus(m_calibration ? tr("Streaming.") : tr("Streaming. Calibrate before a session."));
    updateButtons();
  });
  connect(m_client.get(), &myo::MyoClient::linkStalled, this,
          [this](myo::MyoError e, const QString& detail) {
            m_live->setFault(myoErrorText(e).toStdString());
            setMyoStatus(m_sessionLive ? tr("%1 The session paused itself; once the armband "
                                            "streams again, resume it (F6). Reconnecting…")
                                             .arg(myoErrorText(e, detail))
                                       : tr("%1 Reconnecting…").arg(myoErrorText(e, detail)));
          });
  connect(m_client.get(), &myo::MyoClient::streamingResumed, this, [this] {
    m_live->clearFault();
    const bool ask = m_sessionLive && m_sessionPaused;
    setMyoStatus(ask ? tr("Streaming again: resume the session (F6).") : tr("Streaming again."));
    m_askingResume = ask;
  });
  connect(m_client.get(), &myo::MyoClient::failed, this,
          [this](myo::MyoError e, const QString& detail) {
            if (m_live) m_live->setFault(myoErrorText(e).toStdString());
            // the session holds this connection's signal: a new one cannot take it over
            setMyoStatus(m_sessionLive ? tr("%1 Stop the session (Shift+F5), then connect the "
                                            "armband again.")
                                             .arg(myoErrorText(e, detail))
                                       : myoErrorText(e, detail));
            updateButtons();
          });
  connect(m_client.get(), &myo::MyoClient::stopped, this, [this] {
    setMyoStatus(tr("Disconnected; the armband was left as found."));
    updateButtons();
  });
}

void EmgSourcePanel::disconnectMyo() {
  if (!m_client) return;
  if (m_live) m_live->setFault(tr("the Myo was disconnected").toStdString());
  m_client->stop();
  updateButtons();
}

void EmgSourcePanel::calibrate() {
  m_calibrator = std::make_unique<EmgCalibrator>(m_pipelineConfig);
  m_calibrationClock.start();
  m_instruction->setText(tr("Relax your forearm… %1").arg(kCalibrationPhaseMs / 1000));
  m_instruction->setVisible(true);
  m_calibrationTimer.start();
  updateButtons();
}

void EmgSourcePanel::calibrationTick() {
  const qint64 elapsedMs = m_calibrationClock.elapsed();
  const qint64 left = (2 * kCalibrationPhaseMs - elapsedMs + 999) / 1000;
  if (elapsedMs < kCalibrationPhaseMs) {
    m_instruction->setText(tr("Relax your forearm… %1").arg(left - kCalibrationPhaseMs / 1000));
  } else if (elapsedMs < 2 * kCalibrationPhaseMs) {
    m_instruction->setText(tr("Flex your wrist and hold… %1").arg(left));
  } else {
    finishCalibration();
  }
}

void EmgSourcePanel::finishCalibration() {
  m_calibrationTimer.stop();
  m_instruction->setVisible(false);
  try {
    const EmgCalibration calibration = m_calibrator->fromLabels();
    m_calibration = calibration;
    m_pipeline.setCalibration(calibration);
    setMyoStatus(tr("Calibrated: rest %1, flexion %2 counts, separation d = %3. Ready.")
                     .arg(calibration.rest, 0, 'f', 1)
                     .arg(calibration.flex, 0, 'f', 1)
                     .arg(calibration.separation, 0, 'f', 1));
  } catch (const EmgSeparationError& e) {
    // a refused calibration must not leave the previous one (of another fit) in use
    m_calibration.reset();
    m_pipeline.setCalibration(EmgCalibration{});
    const EmgCalibration& r = e.refused();
    setMyoStatus(tr("Calibration refused: flexion does not stand out from rest (separation d = "
                    "%1, at least %2 needed; rest %3, flexion %4 counts). Check that the "
                    "armband sits snugly on the upper forearm, then calibrate again: relax "
                    "completely while it says Relax, then flex the wrist firmly and hold.")
                     .arg(r.separation, 0, 'f', 2)
                     .arg(e.minSeparation(), 0, 'f', 1)
                     .arg(r.rest, 0, 'f', 1)
                     .arg(r.flex, 0, 'f', 1));
  } catch (const std::exception& e) {
    m_calibration.reset();
    m_pipeline.setCalibration(EmgCalibration{});
    setMyoStatus(tr("Calibration failed: %1. Try again.").arg(QString::fromStdString(e.what())));
  }
  m_calibrator.reset();
  updateButtons();
}

void EmgSourcePanel::onSamples(const std::vector<myo::TimedSample>& samples) {
  std::vector<store::EmgRow> rows;
  rows.reserve(samples.size());
  const bool flexPhase = m_calibrator && m_calibrationClock.elapsed() >= kCalibrationPhaseMs;
  for (const myo::TimedSample& s : samples) {
    if (m_calibrator) m_calibrator->add(s.channels, flexPhase);
    m_pipeline.push(s.channels);
    rows.push_back(store::EmgRow{s.index, s.channels});
  }
  if (m_live) m_live->set(m_pipeline.value());
  emit rawSamples(rows);
}

bool EmgSourcePanel::fillSetup(SessionSetup& setup, QString* error) {
  if (m_simulated->isChecked()) {
    setup.control =
        std::make_unique<SimulatedEmg>(setup.params.emg, setup.params.task.trajectory, setup.seed);
    setup.emgSourceName = "simulated";
    return true;
  }
  if (m_file->isChecked()) {
    const QString path = m_path->text().trimmed();
    if (path.isEmpty()) {
      *error = tr("Choose a recording to replay.");
      return false;
    }
    try {
      EmgRecording recording = readEmgRecording(path.toStdString(), std::nullopt);
      EmgPipelineConfig config = m_pipelineConfig;
      config.stepMs = setup.params.stepMs;
      const EmgCalibration calibration =
          calibrateFromRecording(recording, config, kRecordingCalibrationS);
      setup.calibrationJson = calibration.toJson().dump();
      setup.emgSourceName = recordedControlName(recording);
      setup.control = std::make_unique<RecordingControl>(std::move(recording), config, calibration);
    } catch (const std::exception& e) {
      *error = tr("Cannot replay %1:\n%2").arg(path, QString::fromStdString(e.what()));
      return false;
    }
    return true;
  }
  if (!m_client || m_client->state() != myo::MyoClient::State::kStreaming) {
    *error = tr("Connect the Myo armband first (Scan, then Connect).");
    return false;
  }
  if (!m_calibration) {
    *error = tr("Calibrate the Myo armband first (5 s relaxed, then 5 s flexed).");
    return false;
  }
  setup.control = std::make_unique<SharedLiveControl>(m_live);
  setup.emgSourceName = "myo";
  setup.deviceFirmware = m_client->armband().firmware;
  setup.deviceBatteryPercent = m_client->armband().batteryPercent;
  setup.calibrationJson = m_calibration->toJson().dump();
  return true;
}

std::optional<double> EmgSourcePanel::envelope() const {
  if (!m_myo->isChecked() || !m_client || m_client->state() != myo::MyoClient::State::kStreaming)
    return std::nullopt;
  const EmgCalibration& c = m_pipeline.calibration();
  return (m_pipeline.activation() - c.rest) / (c.flex - c.rest);
}

QString EmgSourcePanel::healthText() const {
  if (m_simulated->isChecked()) return tr("EMG: simulated participant");
  if (m_file->isChecked()) return tr("EMG: recording %1").arg(QFileInfo(m_path->text()).fileName());
  if (!m_client) return tr("EMG: Myo not connected");
  const myo::ArmbandStatus& a = m_client->armband();
  const double rate = m_client->timeline().sampleRateHz(m_client->nowS());
  QString link;
  switch (m_client->state()) {
    case myo::MyoClient::State::kStreaming:
      link = tr("streaming");
      break;
    case myo::MyoClient::State::kReconnecting:
      link = tr("reconnecting");
      break;
    case myo::MyoClient::State::kConnecting:
      link = tr("connecting");
      break;
    default:
      link = tr("disconnected");
      break;
  }
  return tr("EMG: Myo %1, battery %2, %3 Hz, %4 lost, %5")
      .arg(a.address, a.batteryPercent < 0 ? tr("unknown") : QString("%1 %").arg(a.batteryPercent))
      .arg(rate, 0, 'f', 1)
      .arg(m_client->timeline().samplesMissing())
      .arg(link);
}

void EmgSourcePanel::setNeeded(bool needed) {
  m_needed = needed;
  updateButtons();
}

void EmgSourcePanel::setSessionLive(bool live, bool paused) {
  m_sessionLive = live;
  m_sessionPaused = live && paused;
  // "resume the session" is done (or moot) once the session runs again or has ended
  if (m_askingResume && !m_sessionPaused) setMyoStatus(tr("Streaming."));
  updateButtons();
}

void EmgSourcePanel::updateButtons() {
  using State = myo::MyoClient::State;
  const State state = m_client ? m_client->state() : State::kIdle;
  const bool streaming = state == State::kStreaming;
  const bool busy =
      state == State::kConnecting || state == State::kStreaming || state == State::kReconnecting;
  const bool usable = m_needed || busy;  // a connected armband can still be disconnected
  m_box->setEnabled(usable);
  m_notNeeded->setVisible(!usable);
  m_box->setToolTip(usable ? QString() : m_notNeeded->text());
  for (QRadioButton* r : {m_simulated, m_file, m_myo}) r->setEnabled(!m_sessionLive);
  m_path->setEnabled(!m_sessionLive);
  m_browse->setEnabled(!m_sessionLive);
  const QString running = tr("Not while a session runs: stop it first.");
  // each button: whether it may be pressed, and else why not
  const auto offer = [&running, this](QPushButton* b, bool enabled, const QString& why) {
    b->setEnabled(enabled && !m_sessionLive);
    b->setToolTip(m_sessionLive ? running : (enabled ? QString() : why));
  };
  offer(m_scan, !m_scanner.isActive() && !busy,
        m_scanner.isActive() ? tr("Scanning…") : tr("Disconnect the armband first."));
  m_devices->setEnabled(!busy && !m_sessionLive);
  offer(m_connect, !busy && m_devices->count() > 0,
        busy ? tr("An armband is connected.") : tr("Scan first: Connect needs a listed armband."));
  offer(m_calibrate, streaming && !m_calibrationTimer.isActive(),
        m_calibrationTimer.isActive() ? tr("Calibrating…") : tr("Connect the armband first."));
  offer(m_disconnect, busy, tr("No armband is connected."));
}

}  // namespace ui
}  // namespace acrl

#pragma once

#include <QComboBox>
#include <QElapsedTimer>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QTimer>
#include <QWidget>
#include <memory>
#include <optional>

#include "core/device/myo_client.h"
#include "core/device/myo_scanner.h"
#include "core/emg/emg_calibration.h"
#include "core/emg/emg_calibrator.h"
#include "core/emg/emg_pipeline.h"
#include "core/session/live_control.h"
#include "core/store/study_database.h"
#include "ui/session/session_controller.h"

namespace acrl {
namespace ui {

/// The participant's control signal for conditions with human control (C, C+F): a simulated
/// participant (for piloting), a recording replayed in real time, or a Myo armband, with its
/// scan, connect, guided calibration (5 s relaxed, then 5 s flexed, repeatable) and
/// disconnect. The Myo's samples go through the EMG pipeline into a LiveControl that the
/// session reads each step; a stalled link puts a fault on it, and the session pauses.
///
/// The armband vibrates once per application run, on its first connection: reconnects and later
/// connections do not. Connect is possible as soon as a scan lists an armband (it ends the
/// scan). A calibration whose flexion does not separate from rest is refused, with the figures
/// and what to do. While a session runs the source is locked and Scan, Connect, Calibrate and
/// Disconnect are off, each with a tooltip that says why.
///
/// The buttons have object names for tests and automation: emgSimulated, emgFile, emgMyo,
/// emgPath, emgBrowse, myoScan, myoDevices, myoConnect, myoCalibrate, myoDisconnect, myoStatus
/// (the status line), emgInstruction (the calibration cue) and emgNotNeeded (why the panel is
/// greyed out).
///
/// The panel shows state and forwards actions; the protocol, the pipeline and the calibration
/// are core's. GUI thread only (the Myo client lives on it).
class EmgSourcePanel : public QWidget {
  Q_OBJECT

 public:
  /// `initial`: "simulated", "myo" or "file:PATH" (the --emg option).
  explicit EmgSourcePanel(const QString& initial, QWidget* parent = nullptr);
  ~EmgSourcePanel() override;

  /// Fills the control source (and its name, device data and calibration) of a session.
  /// Returns false with `error` set when the chosen source is not ready.
  bool fillSetup(SessionSetup& setup, QString* error);

  /// The Myo's calibrated activation before clipping, (e - rest) / (flex - rest), for the EMG
  /// plot's raw envelope; nullopt without a streaming Myo.
  std::optional<double> envelope() const;
  /// "EMG: ..." for the status bar: the source and its health.
  QString healthText() const;
  /// Greys the panel out while it is not needed (conditions that simulate the control), with
  /// a line that says why and what to do; a connected armband keeps it usable.
  void setNeeded(bool needed);
  /// Locks the source choice and the armband's buttons while a session runs (`live`); `paused`
  /// says the session is paused, so a link that comes back asks for the session's resume, and
  /// the request goes once the session runs again or ends.
  void setSessionLive(bool live, bool paused = false);
  /// The status line's text: the armband's state, or why the session paused itself, in full.
  QString statusText() const { return m_myoStatus->text(); }
  /// The Myo's accepted calibration; nullopt before one, or after one was refused.
  const std::optional<EmgCalibration>& calibration() const { return m_calibration; }

  QRadioButton* simulatedChoice() const { return m_simulated; }
  QRadioButton* fileChoice() const { return m_file; }
  QRadioButton* myoChoice() const { return m_myo; }
  QLineEdit* filePath() const { return m_path; }

 signals:
  void healthChanged();
  /// Raw 200 Hz samples from the Myo, for the study database.
  void rawSamples(const std::vector<acrl::store::EmgRow>& samples);

 private:
  void scan();
  void connectMyo();
  void disconnectMyo();
  void calibrate();
  void calibrationTick();
  void onSamples(const std::vector<myo::TimedSample>& samples);
  void buildLayout();
  void connectScanner();
  void connectClient();
  void finishCalibration();
  void updateButtons();
  void setMyoStatus(const QString& text);

  QGroupBox* m_box;
  QLabel* m_notNeeded;
  QRadioButton* m_simulated;
  QRadioButton* m_file;
  QRadioButton* m_myo;
  QLineEdit* m_path;
  QPushButton* m_browse;
  QPushButton* m_scan;
  QComboBox* m_devices;
  QPushButton* m_connect;
  QPushButton* m_calibrate;
  QPushButton* m_disconnect;
  QLabel* m_myoStatus;
  QLabel* m_instruction;

  myo::MyoScanner m_scanner;
  std::unique_ptr<myo::MyoClient> m_client;
  EmgPipelineConfig m_pipelineConfig;
  EmgPipeline m_pipeline;
  std::optional<EmgCalibration> m_calibration;
  std::unique_ptr<EmgCalibrator> m_calibrator;
  QTimer m_calibrationTimer;            // ticks the countdown
  QElapsedTimer m_calibrationClock;     // the phases follow it, not the ticks, which run late
  std::shared_ptr<LiveControl> m_live;  // shared with the running session
  bool m_needed = true;
  bool m_sessionLive = false;
  bool m_sessionPaused = false;
  bool m_askingResume = false;  // the status asks to resume the paused session
  bool m_greeted = false;       // the armband vibrated on this application run's first connection
};

}  // namespace ui
}  // namespace acrl

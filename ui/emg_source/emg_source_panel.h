#pragma once

#include <QComboBox>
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
  /// Greys the panel out while it is not needed (conditions that simulate the control).
  void setNeeded(bool needed);
  /// Locks the source choice while a session runs.
  void setSessionLive(bool live);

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
  void updateButtons();
  void setMyoStatus(const QString& text);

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
  QTimer m_calibrationTimer;
  int m_calibrationElapsedMs = 0;
  std::shared_ptr<LiveControl> m_live;  // shared with the running session
  QString m_lastError;
  bool m_sessionLive = false;
};

}  // namespace ui
}  // namespace acrl

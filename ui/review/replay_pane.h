#pragma once

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QTreeWidget>
#include <QWidget>
#include <cstdint>
#include <vector>

#include "core/session/press_queue.h"
#include "core/store/study_database.h"
#include "core/study/parameters.h"
#include "core/study/step_record.h"

namespace acrl {
namespace ui {

class ArmView;
class LivePlots;
class TimelineSlider;

/// The replay of one run: the arm view shows the logged angles at the cursor and the three
/// plots the window that ends there, with a timeline (a click jumps to the clicked step),
/// play/pause and 1×, 4× or 16× speed. Interrupted and aborted runs are flagged. The arm and
/// the angle plot show the agent's intent, and the run's summary says what its participant's
/// window showed. The run's notes (pauses, refused presses, the experimenter's remarks) are
/// markers on the timeline at their step, with their text as tooltip, and a list (step, the
/// run's time at it, text) in which a click seeks the replay to the note's step.
///
/// GUI thread only.
class ReplayPane : public QWidget {
  Q_OBJECT

 public:
  explicit ReplayPane(QWidget* parent = nullptr);

  /// Replays `run` from its first step, with its notes. False, saying so, if it has no steps
  /// (its notes are listed all the same).
  bool setRun(const store::RunRow& run, std::vector<StepRecord> records,
              std::vector<PressEvent> presses, std::vector<store::RunNote> notes = {});
  /// Shows `text` in place of a run (one that cannot be read).
  void clear(const QString& text = {});
  /// Moves the cursor to `step` (clamped).
  void scrubTo(std::int64_t step);
  void setPlaying(bool playing);
  /// 1, 4 or 16 steps of the run per 30 ms.
  void setSpeed(int factor);

  std::int64_t cursor() const { return m_cursor; }
  const std::vector<StepRecord>& records() const { return m_records; }
  ArmView* armView() const { return m_armView; }
  LivePlots* plots() const { return m_plots; }
  QLabel* metricsLabel() const { return m_metrics; }
  TimelineSlider* timeline() const { return m_slider; }
  /// The run's notes: step, time and text, one row each, oldest first.
  QTreeWidget* notesList() const { return m_notes; }

  /// What a run's participant window showed (Parameters::display, recorded with the run):
  /// "Participant saw: the arms, target, band." or "Participant saw: the arms only."
  static QString displayText(const DisplayConfig& display);

 private:
  QLayout* buildTransport();
  void showCursor();
  void tick();
  void showNotes(const std::vector<store::RunNote>& notes);

  std::vector<StepRecord> m_records;
  std::vector<PressEvent> m_presses;
  Parameters m_params;
  std::int64_t m_cursor = 0;
  int m_speed = 1;

  ArmView* m_armView;
  LivePlots* m_plots;
  TimelineSlider* m_slider;
  QPushButton* m_play;
  QComboBox* m_speedBox;
  QLabel* m_stepLabel;
  QLabel* m_metrics;
  QTreeWidget* m_notes;
  QTimer m_timer;
};

}  // namespace ui
}  // namespace acrl

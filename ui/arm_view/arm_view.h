#pragma once

#include <QImage>
#include <QThread>
#include <QTimer>
#include <QWidget>

#include "ui/arm_view/arm_view_worker.h"

namespace acrl {
namespace ui {

/// Shows the offscreen-rendered arm view, scaled to the widget (high-DPI aware), at up to
/// 30 frames a second. Frames are drawn on a worker thread (ArmViewWorker); the widget only
/// paints the latest one, so neither the GUI nor the control loop waits on rendering.
///
/// Thread contract: GUI thread only. Feed it with setScene() / setOverlay() as often as you
/// like; it renders at most one frame per 33 ms, and only when something changed.
class ArmView : public QWidget {
  Q_OBJECT

 public:
  explicit ArmView(const ArmModel& model, QWidget* parent = nullptr);
  ~ArmView() override;

  void setScene(const ArmScene& scene);
  void setOverlay(const ArmOverlay& overlay);
  void setOptions(const ArmViewOptions& options);
  /// The agent's intent over the learner's arm; ArmIntent{} (not shown) hides it.
  void setIntent(const ArmIntent& intent);
  const ArmIntent& intent() const { return m_request.intent; }
  const ArmViewOptions& options() const { return m_request.options; }
  /// The scene last set (what the next frame shows).
  const ArmScene& scene() const { return m_request.scene; }

  /// The last frame shown (for screenshots and tests).
  const QImage& lastFrame() const { return m_frame; }
  QSize sizeHint() const override { return {640, 480}; }

 signals:
  /// A new frame has been painted.
  void frameShown();

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  void requestFrame();
  void showFrame(const QImage& frame);

  QThread m_thread;
  ArmViewWorker* m_worker;  // lives on m_thread; deleted when it finishes
  QTimer m_timer;
  ArmFrameRequest m_request;
  bool m_dirty = true;
  QImage m_frame;
  QString m_error;
};

}  // namespace ui
}  // namespace acrl

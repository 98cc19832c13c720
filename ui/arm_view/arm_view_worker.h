#pragma once

#include <QImage>
#include <QMutex>
#include <QObject>
#include <QSize>
#include <memory>

#include "core/render/arm_renderer.h"
#include "ui/arm_view/arm_overlay.h"
#include "ui/arm_view/intent_arc.h"

namespace acrl {
namespace ui {

/// One frame to draw.
struct ArmFrameRequest {
  ArmScene scene;
  ArmViewOptions options;
  ArmOverlay overlay;
  ArmIntent intent;  ///< drawn over the frame, under the overlay's text
  QSize pixels;      ///< device pixels
};

/// Renders arm-view frames on its own thread, away from the GUI and the control loop.
///
/// The session's step thread must come first: before its first frame the worker lowers its
/// own thread to nice 10 (about a tenth of a default thread's share of a busy core), and the
/// rasteriser threads llvmpipe starts for the context inherit that. ArmView also caps
/// llvmpipe at one rasteriser thread (LP_NUM_THREADS) and the frame rate at 30 per second.
///
/// Thread contract: construct it on the GUI thread and move it to a worker QThread (ArmView
/// does). post() may be called from any thread; it replaces any request not yet drawn (latest
/// wins), so a slow frame never queues work up. The renderer and its OSMesa context are
/// created, used and destroyed on the worker thread only. m_mutex guards m_pending and
/// m_hasPending.
class ArmViewWorker : public QObject {
  Q_OBJECT

 public:
  explicit ArmViewWorker(ArmModel model);
  ~ArmViewWorker() override;

  /// Asks for a frame; frameReady() follows on the worker thread's signal.
  void post(const ArmFrameRequest& request);

 signals:
  void frameReady(const QImage& frame);
  void failed(const QString& reason);

 private slots:
  void renderPending();

 private:
  ArmModel m_model;
  std::unique_ptr<ArmRenderer> m_renderer;  // worker thread only
  QMutex m_mutex;
  ArmFrameRequest m_pending;
  bool m_hasPending = false;
  bool m_failed = false;   // worker thread only
  bool m_lowered = false;  // worker thread only: its priority was lowered
};

}  // namespace ui
}  // namespace acrl

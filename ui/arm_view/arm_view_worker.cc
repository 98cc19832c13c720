#include "ui/arm_view/arm_view_worker.h"

#include <QMetaObject>
#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace acrl {
namespace ui {
namespace {

// Nice 10: under contention a CFS thread at nice 10 gets a weight of 110 against 1024 at nice 0
// (the kernel's sched_prio_to_weight), so the renderer yields to the step thread and the GUI
// yet still draws when a core is free. Raising one's own nice value needs no privilege.
constexpr int kRenderNice = 10;

void lowerThisThread() {
#ifdef __linux__
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), kRenderNice);
#endif
}

}  // namespace

ArmViewWorker::ArmViewWorker(ArmModel model) : m_model(std::move(model)) {}

ArmViewWorker::~ArmViewWorker() {
  // The GUI thread's last post() is over by now (ArmView quits and waits for this thread), but
  // that hand-over happens inside QThread, which ThreadSanitizer cannot see; taking the mutex
  // once shows it.
  QMutexLocker lock(&m_mutex);
}

void ArmViewWorker::post(const ArmFrameRequest& request) {
  bool wasIdle;
  {
    QMutexLocker lock(&m_mutex);
    wasIdle = !m_hasPending;
    m_pending = request;
    m_hasPending = true;
  }
  if (wasIdle) QMetaObject::invokeMethod(this, &ArmViewWorker::renderPending, Qt::QueuedConnection);
}

void ArmViewWorker::renderPending() {
  ArmFrameRequest request;
  {
    QMutexLocker lock(&m_mutex);
    if (!m_hasPending) return;
    request = m_pending;
    m_hasPending = false;
  }
  if (m_failed || request.pixels.isEmpty()) return;
  if (!m_lowered) {  // before the first context, whose rasteriser threads inherit it
    lowerThisThread();
    m_lowered = true;
  }
  try {
    if (!m_renderer || m_renderer->width() != request.pixels.width() ||
        m_renderer->height() != request.pixels.height()) {
      m_renderer.reset();  // one context at a time on this thread
      m_renderer =
          std::make_unique<ArmRenderer>(m_model, request.pixels.width(), request.pixels.height());
    }
    const std::vector<std::uint8_t>& rgba = m_renderer->render(request.scene, request.options);
    QImage frame = imageFromRgba(rgba.data(), m_renderer->width(), m_renderer->height());
    drawIntentArc(frame, m_model, m_renderer->viewBox(), request.options.mirror, request.intent);
    drawArmOverlay(frame, request.overlay);
    emit frameReady(frame);
  } catch (const std::exception& e) {
    m_failed = true;
    m_renderer.reset();
    emit failed(QString::fromUtf8(e.what()));
  }
}

}  // namespace ui
}  // namespace acrl

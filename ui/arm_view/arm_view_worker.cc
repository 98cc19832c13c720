#include "ui/arm_view/arm_view_worker.h"

#include <QMetaObject>

namespace acrl {
namespace ui {

ArmViewWorker::ArmViewWorker(ArmModel model) : m_model(std::move(model)) {}

ArmViewWorker::~ArmViewWorker() = default;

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
  try {
    if (!m_renderer || m_renderer->width() != request.pixels.width() ||
        m_renderer->height() != request.pixels.height()) {
      m_renderer.reset();  // one context at a time on this thread
      m_renderer =
          std::make_unique<ArmRenderer>(m_model, request.pixels.width(), request.pixels.height());
    }
    const std::vector<std::uint8_t>& rgba = m_renderer->render(request.scene, request.options);
    QImage frame = imageFromRgba(rgba.data(), m_renderer->width(), m_renderer->height());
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

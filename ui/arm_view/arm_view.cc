#include "ui/arm_view/arm_view.h"

#include <QPainter>
#include <cstdlib>
#include <mutex>

namespace acrl {
namespace ui {
namespace {

constexpr int kFramePeriodMs = 33;  // at most 30 frames a second
constexpr int kMaxSide = 2048;      // device pixels; larger widgets are scaled up

// llvmpipe starts one rasteriser thread per core for each context; on a 2-core machine two
// of them compete with the session's step thread for a frame that one draws in about 1 ms.
// One is enough. Mesa reads LP_NUM_THREADS when it creates its screen, before the first
// context of the process, so this runs before the first worker thread starts; a value the
// user set is kept.
void capRasteriserThreads() {
  static std::once_flag once;
  std::call_once(once, [] { setenv("LP_NUM_THREADS", "1", 0); });
}

}  // namespace

ArmView::ArmView(const ArmModel& model, QWidget* parent)
    : QWidget(parent), m_worker(new ArmViewWorker(model)) {
  setMinimumSize(160, 120);
  setAttribute(Qt::WA_OpaquePaintEvent);
  m_worker->moveToThread(&m_thread);
  connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
  connect(m_worker, &ArmViewWorker::frameReady, this, &ArmView::showFrame);
  connect(m_worker, &ArmViewWorker::failed, this, [this](const QString& reason) {
    m_error = tr("The arm view cannot be drawn: %1").arg(reason);
    update();
  });
  m_thread.setObjectName(QStringLiteral("arm view"));
  capRasteriserThreads();
  m_thread.start();
  m_timer.setInterval(kFramePeriodMs);
  connect(&m_timer, &QTimer::timeout, this, &ArmView::requestFrame);
  m_timer.start();
}

ArmView::~ArmView() {
  m_thread.quit();
  m_thread.wait();
}

void ArmView::setScene(const ArmScene& scene) {
  m_request.scene = scene;
  m_dirty = true;
}

void ArmView::setOverlay(const ArmOverlay& overlay) {
  m_request.overlay = overlay;
  m_dirty = true;
}

void ArmView::setOptions(const ArmViewOptions& options) {
  m_request.options = options;
  m_dirty = true;
}

void ArmView::setIntent(const ArmIntent& intent) {
  m_request.intent = intent;
  m_dirty = true;
}

void ArmView::requestFrame() {
  const qreal dpr = devicePixelRatioF();
  const QSize pixels = (QSizeF(size()) * dpr).toSize().boundedTo(QSize(kMaxSide, kMaxSide));
  if (pixels != m_request.pixels) {
    m_request.pixels = pixels;
    m_dirty = true;
  }
  if (!m_dirty || !isVisible()) return;
  m_dirty = false;
  m_worker->post(m_request);
}

void ArmView::showFrame(const QImage& frame) {
  m_frame = frame;
  update();
  emit frameShown();
}

void ArmView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  if (!m_error.isEmpty()) {
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, m_error);
    return;
  }
  if (m_frame.isNull()) return;
  // keep the frame's aspect ratio, centred
  QSizeF shown = QSizeF(m_frame.size()).scaled(QSizeF(size()), Qt::KeepAspectRatio);
  const QRectF target(QPointF((width() - shown.width()) / 2, (height() - shown.height()) / 2),
                      shown);
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  painter.drawImage(target, m_frame);
}

}  // namespace ui
}  // namespace acrl

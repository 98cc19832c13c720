#include "ui/arm_view/arm_overlay.h"

#include <QCoreApplication>
#include <QFont>
#include <QPainter>

namespace acrl {
namespace ui {

void drawArmOverlay(QImage& image, const ArmOverlay& overlay) {
  if (overlay.step < 0 && overlay.condition.isEmpty()) return;
  QPainter painter(&image);
  painter.setRenderHint(QPainter::TextAntialiasing);
  QFont font = painter.font();
  font.setPixelSize(std::max(10, image.height() / 22));
  font.setBold(true);
  painter.setFont(font);
  painter.setPen(QColor(40, 44, 52));
  const int margin = std::max(4, image.height() / 60);
  const QRect area = image.rect().adjusted(margin, margin, -margin, -margin);
  if (!overlay.condition.isEmpty())
    painter.drawText(area, Qt::AlignLeft | Qt::AlignTop, overlay.condition);
  if (overlay.step >= 0) {
    const QString text =
        overlay.totalSteps > 0
            ? QCoreApplication::translate("ArmOverlay", "step %1 / %2")
                  .arg(overlay.step)
                  .arg(overlay.totalSteps)
            : QCoreApplication::translate("ArmOverlay", "step %1").arg(overlay.step);
    painter.drawText(area, Qt::AlignRight | Qt::AlignTop, text);
  }
}

QImage imageFromRgba(const unsigned char* rgba, int width, int height) {
  return QImage(rgba, width, height, width * 4, QImage::Format_RGBA8888).copy();
}

}  // namespace ui
}  // namespace acrl

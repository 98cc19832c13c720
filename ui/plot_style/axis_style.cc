#include "ui/plot_style/axis_style.h"

#include <qcustomplot.h>

namespace acrl {
namespace ui {

void styleAxis(QCPAxis* axis, const AxisStyle& style) {
  axis->setBasePen(QPen(style.axisColour));
  axis->setTickPen(QPen(style.axisColour));
  axis->setSubTickPen(QPen(style.axisColour));
  axis->setTickLabelFont(style.tickFont);
  axis->setLabelFont(style.labelFont);
  axis->setTickLabelColor(Qt::black);
  axis->setLabelColor(Qt::black);
  axis->setTickLengthIn(0);
  axis->setTickLengthOut(style.tickLengthPx);
  axis->setSubTickLengthIn(0);
  axis->setSubTickLengthOut(2);
  if (style.compact) {
    axis->setLabelPadding(2);
    axis->setPadding(0);
    axis->grid()->setSubGridVisible(false);
  }
  axis->grid()->setPen(QPen(style.gridColour, 0));
  axis->grid()->setZeroLinePen(QPen(style.zeroLineColour, 0));
}

}  // namespace ui
}  // namespace acrl

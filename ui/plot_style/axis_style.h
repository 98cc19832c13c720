#pragma once

#include <QColor>
#include <QFont>

class QCPAxis;

namespace acrl {
namespace ui {

/// How an axis of the application's QCustomPlot figures looks: grey axis line and ticks drawn
/// outward only, black text, a light grid. The live plots and the study figures differ only in
/// these settings.
struct AxisStyle {
  QFont tickFont, labelFont;
  QColor axisColour = QColor(120, 120, 120);
  QColor gridColour = QColor(225, 225, 225);
  QColor zeroLineColour = QColor(225, 225, 225);
  int tickLengthPx = 4;
  bool compact = false;  ///< no padding around labels and ticks, no sub-grid (the live plots)
};

void styleAxis(QCPAxis* axis, const AxisStyle& style);

}  // namespace ui
}  // namespace acrl

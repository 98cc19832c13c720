#pragma once

#include <QColor>
#include <QFont>
#include <QString>
#include <string>

class QCustomPlot;
class QCPAxis;
class QCPAxisRect;
class QCPGraph;
class QCPLegend;

namespace acrl::ui {

/// The look shared by the study figures: white background, grey axes, light grid, fonts sized
/// for a figure printed at half a page's width.
namespace figure_style {

/// Point sizes: tick labels, axis labels and legends, titles.
constexpr double kTickPt = 10.0;
constexpr double kLabelPt = 11.0;
constexpr double kTitlePt = 13.0;

QFont font(double pointSize, bool bold = false);

/// A condition's colour (Okabe–Ito, readable by colour-blind readers); grey if unknown.
QColor conditionColour(const std::string& code);
/// The highlighted example run of Fig. 3: a hue no condition uses.
const QColor kExampleColour(230, 159, 0);
/// A participant's colour: the same index gives the same colour in every figure.
QColor participantColour(int index);

/// Clears `plot` to one axis rect under a title, and returns the rect.
QCPAxisRect* setUpPlot(QCustomPlot& plot, const QString& title);
/// Grey axis, ticks outside, light grid, label font.
void styleAxis(QCPAxis* axis, const QString& label);
/// A line graph on the rect's bottom and left axes.
QCPGraph* addLine(QCPAxisRect* rect, const QString& name, const QColor& colour, double widthPx,
                  Qt::PenStyle style = Qt::SolidLine);
/// A legend inside the rect's top-right (or given) corner, over a translucent white.
QCPLegend* addInsetLegend(QCPAxisRect* rect, Qt::Alignment corner = Qt::AlignTop | Qt::AlignRight);
/// A legend in a column right of the rect, for many entries (participants).
QCPLegend* addSideLegend(QCustomPlot& plot);

}  // namespace figure_style
}  // namespace acrl::ui

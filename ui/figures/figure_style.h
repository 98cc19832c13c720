#pragma once

#include <QColor>
#include <QFont>
#include <QString>
#include <QStringList>
#include <string>

class QCustomPlot;
class QCPAxis;
class QCPAxisRect;
class QCPGraph;
class QCPLegend;

namespace acrl::ui {

/// The look shared by the study figures: white background, grey axes, light grid, fonts sized
/// for a figure printed at half a page's width and scaled down for a cell of the review's grid.
/// Every text is fitted to the room the figure's size leaves it (docs/design.md, "Figures").
namespace figure_style {

/// Point sizes at the report's size: tick labels and legends, axis labels, titles.
constexpr double kTickPt = 10.0;
constexpr double kLabelPt = 11.0;
constexpr double kTitlePt = 13.0;
/// A text shortened to fit keeps its whole wording in this property of its QObject (the title
/// element, the axis, the plottable), for tooltips and for the layout check.
constexpr const char* kFullTextProperty = "acrlFullText";
/// Up to this many participants each have a legend entry; more share one.
constexpr int kMaxParticipantEntries = 8;

/// 1 at the report's size, less for a smaller plot (never below 0.75).
double textScale(const QCustomPlot& plot);
/// The figures' font at `pointSize` scaled by textScale(plot).
QFont font(const QCustomPlot& plot, double pointSize, bool bold = false);

/// A condition's colour (Okabe–Ito, readable by colour-blind readers); grey if unknown.
QColor conditionColour(const std::string& code);
/// Rewards and punishments wherever they are shown apart (Figs. 3 and 6): hues no condition
/// and no participant of the first palette uses.
const QColor kRewardColour(86, 180, 233);
const QColor kPunishColour(170, 40, 90);
/// A participant's colour: the same index gives the same colour in every figure, none grey
/// (grey is the simulated runs') and none black (the ideal signal's).
QColor participantColour(int index);

/// Pixels `text` needs in `font`, its lines stacked.
QSize textSize(const QFont& font, const QString& text);
/// `text` broken at spaces into at most `maxLines` lines of at most `width` pixels in `font`;
/// what still does not fit ends in "…".
QString fitText(const QString& text, const QFont& font, int width, int maxLines);

/// Clears `plot` to a title, one axis rect under it and an empty legend row under that, and
/// returns the rect.
QCPAxisRect* setUpPlot(QCustomPlot& plot, const QString& title);
/// The legend row setUpPlot() made: its entries are laid out in as many columns as fit.
QCPLegend* legendOf(QCustomPlot& plot);
/// Grey axis, ticks outside, light grid, label font.
void styleAxis(QCPAxis* axis, const QString& label);
/// Category labels at keys 1, 2, …: finish() rotates them when they would collide.
void setCategoryTicks(QCPAxis* axis, const QStringList& labels);
/// A line graph on the rect's bottom and left axes.
QCPGraph* addLine(QCPAxisRect* rect, const QString& name, const QColor& colour, double widthPx,
                  Qt::PenStyle style = Qt::SolidLine);
/// Fits the title, the axis labels, the category labels and the legend's columns to the
/// plot's present size, and replots. Each figure ends with it.
void finish(QCustomPlot& plot);

}  // namespace figure_style
}  // namespace acrl::ui

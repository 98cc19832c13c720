#pragma once

#include <QStringList>

class QCustomPlot;

namespace acrl::ui {

/// What a reader of a drawn figure would stumble on, read from the plot's layout after its
/// replot: every text box (the title, axis labels, tick labels, legend entries) that is cut
/// (its text, measured with QFontMetrics, needs more than its box, its axis or the plot gives
/// it), elided without its whole wording kept (figure_style::kFullTextProperty), overlaps
/// another or lies outside the plot; a legend over a plotted point, bar or box; and two legend
/// entries of one colour. Each problem is one human-readable line; none means the figure reads.
/// The figures' test runs it at every size and language (docs/design.md, "Figures").
QStringList figureLayoutProblems(QCustomPlot& plot);

}  // namespace acrl::ui

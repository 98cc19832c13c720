#pragma once

#include <functional>
#include <string>
#include <vector>

class QCustomPlot;

namespace acrl::analysis {
struct StudyData;
}

namespace acrl::ui {

/// Draws one figure into a plot, at the plot's present size.
using FigureDraw = std::function<void(QCustomPlot&)>;

/// One of the paper's six figures: the report's file stem, its English title (the report's
/// summary.md lists it), and how it is drawn.
struct StudyFigure {
  const char* stem;
  const char* title;
  FigureDraw draw;
};

/// The six figures of a study, in the paper's order: the report writes them and the review
/// shows them, from this one list. Their analyses are computed here, once; the draws hold them,
/// outlive `data`, and only draw (cheap enough to redraw at each new size). This may run on a
/// worker thread; the draws run where the plot lives.
std::vector<StudyFigure> studyFigures(const analysis::StudyData& data);

}  // namespace acrl::ui

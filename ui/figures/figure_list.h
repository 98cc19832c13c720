#pragma once

#include <cstddef>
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

/// One of the study's figures: the report's file stem, its English title (the report's
/// summary.md lists it), and how it is drawn.
struct StudyFigure {
  const char* stem;
  const char* title;
  FigureDraw draw;
};

/// How many figures studyFigures() gives: the paper's six and the feedback–MAE scatter.
constexpr std::size_t kStudyFigureCount = 7;

/// The figures of a study, the paper's six in its order and then the feedback–MAE scatter the
/// paper lacked: the report writes them and the review shows them, from this one list. Their
/// analyses are computed here, once; the draws hold them, outlive `data`, and only draw (cheap
/// enough to redraw at each new size). This may run on a worker thread; the draws run where the
/// plot lives.
std::vector<StudyFigure> studyFigures(const analysis::StudyData& data);

}  // namespace acrl::ui

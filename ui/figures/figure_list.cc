#include "ui/figures/figure_list.h"

#include <memory>

#include "core/analysis/feedback_correlation.h"
#include "core/analysis/figure_data.h"
#include "ui/figures/study_figures.h"

namespace acrl::ui {
namespace {

// A draw that owns its analysis: `figure` draws `analysis` into the plot.
template <typename Data, typename Figure>
FigureDraw drawing(Data analysis, Figure figure) {
  auto held = std::make_shared<const Data>(std::move(analysis));
  return [held, figure](QCustomPlot& plot) { figure(plot, *held); };
}

}  // namespace

std::vector<StudyFigure> studyFigures(const analysis::StudyData& data) {
  using analysis::Measure;
  using analysis::measureByCondition;
  return {
      {"fig1_mae_over_time", "MAE over time",
       drawing(analysis::maeOverTime(data), &StudyFigures::maeOverTime)},
      {"fig2_emg_window", "EMG over one window",
       drawing(analysis::emgWindow(data), &StudyFigures::emgWindow)},
      {"fig3_feedback_timing", "Feedback timing",
       drawing(analysis::feedbackTiming(data), &StudyFigures::feedbackTiming)},
      {"fig4_mae_by_condition", "MAE by condition",
       drawing(measureByCondition(data, Measure::kMae), &StudyFigures::maeByCondition)},
      {"fig5_emg_error", "EMG error by condition",
       drawing(measureByCondition(data, Measure::kEmgError), &StudyFigures::emgErrorByCondition)},
      {"fig6_feedback_count", "Feedback by condition (rewards, punishments)",
       drawing(analysis::feedbackByCondition(data), &StudyFigures::feedbackByCondition)},
      {"fig7_feedback_vs_mae", "Feedback and MAE (Spearman)",
       drawing(analysis::feedbackAndPerformance(data), &StudyFigures::feedbackAndPerformance)},
  };
}

}  // namespace acrl::ui

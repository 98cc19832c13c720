#pragma once

#include <QCoreApplication>

#include "core/analysis/figure_data.h"

class QCustomPlot;

namespace acrl::ui {

/// The paper's Figures 1-6 drawn into a QCustomPlot, from the analyses of core/analysis. Each
/// function clears the plot and builds the whole figure (title, axes with units, legend); the
/// report draws them offscreen and the review window on screen. Participant colours come from
/// figure_style::participantColour, so a participant has one colour in every figure.
class StudyFigures {
  Q_DECLARE_TR_FUNCTIONS(StudyFigures)

 public:
  /// Fig. 1: MAE per window, mean ± SD band per condition, and the reward threshold.
  static void maeOverTime(QCustomPlot& plot, const analysis::MaeOverTime& data);
  /// Fig. 2: the ideal EMG and every participant's EMG over one window.
  static void emgWindow(QCustomPlot& plot, const analysis::EmgWindow& data);
  /// Fig. 3: presses per run by window position per feedback condition, the example run as
  /// bars, and the target angle on the right axis.
  static void feedbackTiming(QCustomPlot& plot, const analysis::FeedbackTiming& data);
  /// Fig. 4: MAE over the last steps by condition.
  static void maeByCondition(QCustomPlot& plot, const analysis::MeasureByCondition& data);
  /// Fig. 5: EMG error by condition.
  static void emgErrorByCondition(QCustomPlot& plot, const analysis::MeasureByCondition& data);
  /// Fig. 6: total feedback count by condition.
  static void feedbackCountByCondition(QCustomPlot& plot, const analysis::MeasureByCondition& data);

 private:
  // Figs. 4-6: boxes (QCPStatisticalBox), each participant's values joined across the human
  // conditions in their colour, simulated runs as grey points.
  static void boxFigure(QCustomPlot& plot, const analysis::MeasureByCondition& data,
                        const QString& title, const QString& yLabel);
};

}  // namespace acrl::ui

#pragma once

#include <QColor>
#include <QCoreApplication>
#include <QString>
#include <QVector>

#include "core/analysis/feedback_correlation.h"
#include "core/analysis/figure_data.h"

class QCustomPlot;
class QCPAbstractPlottable;
class QCPGraph;

namespace acrl::ui {

/// The paper's Figures 1-6, and the feedback–performance scatter it lacked, drawn into a
/// QCustomPlot, from the analyses of core/analysis. Each function clears the plot and builds the
/// whole figure (title, axes with units, legend); the report draws them offscreen and the review
/// window on screen. Participant colours come from figure_style::participantColour, so a
/// participant has one colour in every figure.
class StudyFigures {
  Q_DECLARE_TR_FUNCTIONS(StudyFigures)

 public:
  /// Fig. 1: MAE per window, mean ± SD band per condition, and the reward threshold.
  static void maeOverTime(QCustomPlot& plot, const analysis::MaeOverTime& data);
  /// Fig. 2: the ideal EMG, and per condition the median EMG over one window with the IQR band
  /// over the participants.
  static void emgWindow(QCustomPlot& plot, const analysis::EmgWindow& data);
  /// Fig. 3: one window of one run as stacked bars (rewards, punishments), presses per window by
  /// position of all runs per feedback condition, and that window's target on the right axis.
  static void feedbackTiming(QCustomPlot& plot, const analysis::FeedbackTiming& data);
  /// Fig. 4: MAE over the last steps by condition.
  static void maeByCondition(QCustomPlot& plot, const analysis::MeasureByCondition& data);
  /// Fig. 5: EMG error by condition.
  static void emgErrorByCondition(QCustomPlot& plot, const analysis::MeasureByCondition& data);
  /// Fig. 6: feedback by condition, the rewards' and the punishments' boxes side by side.
  static void feedbackByCondition(QCustomPlot& plot, const analysis::FeedbackByCondition& data);
  /// Feedback count against MAE, a point per participant and condition, Spearman's ρ and p of
  /// each condition in its legend entry.
  static void feedbackAndPerformance(QCustomPlot& plot,
                                     const analysis::FeedbackAndPerformance& data);

 private:
  // One measure's boxes and points at each condition's key plus `offset`: boxes
  // (QCPStatisticalBox), each participant's values joined across the human conditions in their
  // colour, simulated runs as grey points. The caller puts what it wants in the legend.
  struct BoxSeries {
    const analysis::MeasureByCondition* data = nullptr;
    QString name;      ///< the boxes' legend entry
    QColor boxColour;  ///< their outline (the median's, darker)
    QColor fill;       ///< their inside
    double offset = 0.0;
    double width = 0.5;
    Qt::PenStyle lineStyle = Qt::SolidLine;
  };
  struct BoxPlottables {
    QCPAbstractPlottable* boxes = nullptr;
    QVector<QCPGraph*> participants;  ///< one line each, for those with a value
    QCPGraph* simulated = nullptr;    ///< the simulated runs' points; none without any
  };
  static BoxPlottables addBoxes(QCustomPlot& plot, const BoxSeries& series, double& low,
                                double& high);
  // Figs. 4-5: one measure's boxes, in a figure of its own.
  static void boxFigure(QCustomPlot& plot, const analysis::MeasureByCondition& data,
                        const QString& title, const QString& yLabel);
};

}  // namespace acrl::ui

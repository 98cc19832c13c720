#pragma once

#include <QCoreApplication>
#include <vector>

#include "core/sweep/sweep_collect.h"

class QCustomPlot;

namespace acrl::ui {

/// The figures of a parameter sweep (acrl-cli sweep collect; docs/design.md, "Parameter
/// sweeps"), in the study figures' look (figure_style). Each function clears the plot and draws
/// the whole figure.
class SweepFigures {
  Q_DECLARE_TR_FUNCTIONS(SweepFigures)

 public:
  /// MAE against one swept key: per condition the median over the runs at each value (the other
  /// keys pooled) with its IQR band. `curves` are one key's, a condition each.
  static void maeAgainstKey(QCustomPlot& plot, const std::vector<SweepCurve>& curves);
  /// The median MAE at each pair of values of two swept keys, for one condition: a colour per
  /// cell, from light (low) to dark (high), with its value written in it.
  static void heatMap(QCustomPlot& plot, const SweepHeatMap& data);
};

}  // namespace acrl::ui

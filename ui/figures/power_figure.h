#pragma once

#include <QCoreApplication>
#include <QString>
#include <vector>

#include "core/power/power_curve.h"
#include "core/power/power_design.h"

class QCustomPlot;

namespace acrl::ui {

/// The power curve of `acrl-cli power` (docs/design.md section 4, Power analysis): the power
/// against the number of participants with its 95 % Wilson band, a line at the conventional
/// 0.8 and one at alpha, in the study figures' look (figure_style).
class PowerFigure {
  Q_DECLARE_TR_FUNCTIONS(PowerFigure)

 public:
  /// "Power of Wilcoxon C+F vs F on feedback count, α = 0.05", and "(null check)" under --null.
  static QString title(const power::PowerDesign& design);
  /// Clears `plot` and draws the curve of `points` (participants in increasing order).
  static void draw(QCustomPlot& plot, const power::PowerDesign& design,
                   const std::vector<power::PowerPoint>& points);
};

}  // namespace acrl::ui

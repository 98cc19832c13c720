#pragma once

#include <QCoreApplication>
#include <QString>
#include <string>

#include "core/study/conditions.h"

namespace acrl {
namespace ui {

/// The one way the study runner names conditions, orders and arms: the paper's labels (C,
/// C+F, F, sim(C+F), sim(C)), never the command-line codes.
class StudyLabels {
  Q_DECLARE_TR_FUNCTIONS(StudyLabels)

 public:
  /// "C+F" for C+F.
  static QString condition(const Condition& condition);
  /// "C, C+F, F" for order 0 of conditionOrders().
  static QString order(int conditionOrder);
  /// "Simbody physics" or "kinematic ideal servo", for Parameters::arm.
  static QString arm(const std::string& arm);
};

}  // namespace ui
}  // namespace acrl

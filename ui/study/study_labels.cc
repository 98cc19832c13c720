#include "ui/study/study_labels.h"

#include "core/study/randomizer.h"

namespace acrl {
namespace ui {

QString StudyLabels::condition(const Condition& condition) {
  return QString::fromUtf8(condition.label.data(), static_cast<int>(condition.label.size()));
}

QString StudyLabels::order(int conditionOrder) {
  return QString::fromStdString(conditionOrderLabels(conditionOrder));
}

QString StudyLabels::arm(const std::string& arm) {
  if (arm == "simbody") return tr("Simbody physics");
  if (arm == "kinematic") return tr("kinematic ideal servo");
  return QString::fromStdString(arm);
}

}  // namespace ui
}  // namespace acrl

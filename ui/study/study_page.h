#pragma once

#include <QComboBox>
#include <vector>

#include "core/store/study_database.h"
#include "ui/study/runner_page.h"

namespace acrl {
namespace ui {

/// Step 1: choose the study, or create one; run its simulated conditions.
/// GUI thread only.
class StudyPage : public RunnerPage {
  Q_OBJECT

 public:
  explicit StudyPage(const StudyWorkflow& workflow, QWidget* parent = nullptr);

  /// Lists `studies`, with `selectId` selected (0: the first).
  void setStudies(const std::vector<store::StudyRow>& studies, std::int64_t selectId = 0);
  /// The selected study's id; 0 when there is none.
  std::int64_t selectedId() const;
  void refresh() override;

 signals:
  /// The selection changed; 0: none.
  void studySelected(qint64 studyId);

 private:
  QComboBox* m_studies;
  QLabel* m_details;
};

}  // namespace ui
}  // namespace acrl

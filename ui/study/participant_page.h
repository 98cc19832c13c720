#pragma once

#include <QListWidget>
#include <vector>

#include "core/store/study_database.h"
#include "ui/study/runner_page.h"

namespace acrl {
namespace ui {

/// One enrolled participant, as the list shows them.
struct ParticipantEntry {
  store::ParticipantRow row;
  int nextPosition = -1;  ///< their next unfinished part (0..2); -1 when none is left
};

/// Step 2: enrol a participant, or choose one to resume; withdraw one.
/// GUI thread only.
class ParticipantPage : public RunnerPage {
  Q_OBJECT

 public:
  explicit ParticipantPage(const StudyWorkflow& workflow, QWidget* parent = nullptr);

  /// Lists the study's participants, with `selectedId` (0: none) selected; emits nothing.
  void setParticipants(const std::vector<ParticipantEntry>& entries, std::int64_t selectedId);
  void refresh() override;

 signals:
  void participantChosen(qint64 participantId);

 private:
  QListWidget* m_list;
  QLabel* m_selected;
};

}  // namespace ui
}  // namespace acrl

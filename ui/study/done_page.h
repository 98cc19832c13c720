#pragma once

#include "ui/study/runner_page.h"

namespace acrl {
namespace ui {

/// Step 8: done; on to the next participant.
/// GUI thread only.
class DonePage : public RunnerPage {
  Q_OBJECT

 public:
  explicit DonePage(const StudyWorkflow& workflow, QWidget* parent = nullptr);
};

}  // namespace ui
}  // namespace acrl

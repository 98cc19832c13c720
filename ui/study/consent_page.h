#pragma once

#include "ui/study/runner_page.h"

namespace acrl {
namespace ui {

/// Step 3: the participant reads the consent form and consents; no run starts without it.
/// GUI thread only.
class ConsentPage : public RunnerPage {
  Q_OBJECT

 public:
  explicit ConsentPage(const StudyWorkflow& workflow, QWidget* parent = nullptr);

  /// The study's consent form version; empty when the form could not be read.
  void setFormVersion(const QString& version) { m_version = version; }
  void refresh() override;

 signals:
  void consentRequested();

 private:
  QLabel* m_state;
  QPushButton* m_show;
  QString m_version;
};

}  // namespace ui
}  // namespace acrl

#include "ui/study/runner_page.h"

#include <QStringList>

namespace acrl {
namespace ui {

RunnerPage::RunnerPage(const StudyWorkflow& workflow, const QString& title, QWidget* parent)
    : QWidget(parent),
      m_workflow(workflow),
      m_body(new QVBoxLayout),
      m_left(new QHBoxLayout),
      m_right(new QHBoxLayout),
      m_why(new QLabel(this)) {
  auto* layout = new QVBoxLayout(this);
  auto* heading = new QLabel(title, this);
  heading->setStyleSheet("font-size: 16pt; font-weight: bold;");
  layout->addWidget(heading);
  layout->addLayout(m_body, 1);
  auto* row = new QHBoxLayout;
  row->addLayout(m_left);
  row->addStretch();
  row->addLayout(m_right);
  layout->addLayout(row);
  m_why->setObjectName("why");
  m_why->setWordWrap(true);
  m_why->setStyleSheet("color: #6d4c00;");
  m_why->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  layout->addWidget(m_why);
}

QPushButton* RunnerPage::addActionButton(WorkflowAction action, const QString& text,
                                         const QString& objectName, Side side) {
  auto* button = new QPushButton(text, this);
  button->setObjectName(objectName);
  (side == Side::kLeft ? m_left : m_right)->addWidget(button);
  connect(button, &QPushButton::clicked, this, [this, action] { emit actionRequested(action); });
  m_bound.push_back({button, action});
  return button;
}

QPushButton* RunnerPage::addBackButton() {
  return addActionButton(WorkflowAction::kBack, tr("‹ Back"), "back", Side::kLeft);
}

QPushButton* RunnerPage::addPlainButton(const QString& text, const QString& objectName) {
  auto* button = new QPushButton(text, this);
  button->setObjectName(objectName);
  m_left->addWidget(button);
  return button;
}

QLabel* RunnerPage::addParagraph(const QString& text) {
  auto* label = new QLabel(text, this);
  label->setWordWrap(true);
  m_body->addWidget(label);
  return label;
}

void RunnerPage::refresh() {
  QStringList why;
  for (const Bound& b : m_bound) {
    const Refusal refusal = m_workflow.refusal(b.action);
    const bool enabled = refusal == Refusal::kNone;
    b.button->setEnabled(enabled);
    const QString text = enabled ? QString() : refusalText(refusal);
    b.button->setToolTip(text);
    // Back says why in its tooltip only: the line is for the way forward
    if (!enabled && b.action != WorkflowAction::kBack && b.button->isVisibleTo(this) &&
        !why.contains(text))
      why << text;
  }
  m_why->setText(why.join('\n'));
  m_why->setVisible(!why.isEmpty());
}

void RunnerPage::addWhy(const QString& reason) {
  if (reason.isEmpty() || m_why->text().contains(reason)) return;
  m_why->setText(m_why->text().isEmpty() ? reason : m_why->text() + '\n' + reason);
  m_why->setVisible(true);
}

void RunnerPage::showProgress(std::int64_t) {}

QString RunnerPage::refusalText(Refusal refusal) {
  switch (refusal) {
    case Refusal::kNone:
      return {};
    case Refusal::kNotInThisState:
      return tr("Not at this step.");
    case Refusal::kAtFirstStep:
      return tr("This is the first step.");
    case Refusal::kNoStudy:
      return tr("Choose a study first, or create one.");
    case Refusal::kNoParticipant:
      return tr("Enrol a participant, or choose one from the list, first.");
    case Refusal::kParticipantWithdrawn:
      return tr("This participant has withdrawn.");
    case Refusal::kNoConsent:
      return tr("No valid consent for this study's form: show the consent form first.");
    case Refusal::kArmbandNotReady:
      return tr(
          "The EMG source is not ready: connect and calibrate the Myo in the main "
          "window's EMG source panel.");
    case Refusal::kRunLive:
      return tr("A run is live: wait for it to end, or stop it in the main window.");
    case Refusal::kNoRunLive:
      return tr("No run is live.");
    case Refusal::kInstructionsNotShown:
      return tr("Show this part's instructions to the participant first.");
    case Refusal::kPartRecorded:
      return tr("The part before is recorded: it cannot be run again from here.");
    case Refusal::kSessionComplete:
      return tr("This participant's session is complete.");
  }
  return {};
}

}  // namespace ui
}  // namespace acrl

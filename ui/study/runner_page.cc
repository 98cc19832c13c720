#include "ui/study/runner_page.h"

#include <QStringList>
#include <cstddef>
#include <iterator>
#include "ui/theme/theme_colours.h"

namespace acrl {
namespace ui {

RunnerPage::RunnerPage(const StudyWorkflow& workflow, const QString& title, QWidget* parent)
    : QWidget(parent),
      m_workflow(workflow),
      m_body(new QVBoxLayout),
      m_left(new QHBoxLayout),
      m_right(new QHBoxLayout),
      m_why(new QLabel(this)),
      m_note(new QLabel(this)) {
  auto* layout = new QVBoxLayout(this);
  auto* heading = new QLabel(title, this);
  heading->setStyleSheet("font-size: 16pt; font-weight: bold;");
  layout->addWidget(heading);
  layout->addLayout(m_body, 1);
  m_note->setObjectName("note");
  m_note->setWordWrap(true);
  m_note->setStyleSheet(theme::textStyle(theme::good(palette())));
  m_note->hide();
  layout->addWidget(m_note);
  auto* row = new QHBoxLayout;
  row->addLayout(m_left);
  row->addStretch();
  row->addLayout(m_right);
  layout->addLayout(row);
  m_why->setObjectName("why");
  m_why->setWordWrap(true);
  m_why->setStyleSheet(theme::textStyle(theme::caution(palette())));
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

void RunnerPage::setNote(const QString& text) {
  m_note->setText(text);
  m_note->setVisible(!text.isEmpty());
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

void RunnerPage::addContent(QWidget* widget, const QString& objectName, int stretch) {
  widget->setObjectName(objectName);
  m_body->addWidget(widget, stretch);
}

QLabel* RunnerPage::addStateLine(const QString& objectName) {
  QLabel* line = addParagraph();
  line->setObjectName(objectName);
  line->setStyleSheet("font-size: 12pt;");
  return line;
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
  // in the order of Refusal; kNone has no words
  static constexpr const char* kTexts[] = {
      nullptr,
      QT_TR_NOOP("Not at this step."),
      QT_TR_NOOP("This is the first step."),
      QT_TR_NOOP("Choose a study first, or create one."),
      QT_TR_NOOP("Enrol a participant, or choose one from the list, first."),
      QT_TR_NOOP("This participant has withdrawn."),
      QT_TR_NOOP("No valid consent for this study's form: show the consent form first."),
      QT_TR_NOOP("The EMG source is not ready: connect and calibrate the Myo in the main "
                 "window's EMG source panel."),
      QT_TR_NOOP("A run is live: wait for it to end, or stop it in the main window."),
      QT_TR_NOOP("No run is live."),
      QT_TR_NOOP("Show this part's instructions to the participant first."),
      QT_TR_NOOP("The part before is recorded: it cannot be run again from here."),
      QT_TR_NOOP("This participant's session is complete."),
  };
  static_assert(std::size(kTexts) == static_cast<std::size_t>(Refusal::kSessionComplete) + 1);
  const auto i = static_cast<std::size_t>(refusal);
  return i < std::size(kTexts) && kTexts[i] ? tr(kTexts[i]) : QString();
}

}  // namespace ui
}  // namespace acrl

#include "ui/review/replay_pane.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>

#include "core/robot/arm_model.h"
#include "core/session/agent_intent.h"
#include "core/study/metrics.h"
#include "ui/arm_view/arm_view.h"
#include "ui/live_plots/live_plots.h"
#include "ui/review/run_browser.h"
#include "ui/review/timeline_slider.h"
#include "ui/theme/theme_colours.h"

namespace acrl {
namespace ui {
namespace {

constexpr int kTickMs = 30;  // one logged step per tick at 1x: the run's own pace

QString qs(const std::string& s) { return QString::fromStdString(s); }

// mm:ss, as the main window's clock showed the run's time
QString minutes(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  return QString("%1:%2").arg(s / 60, 2, 10, QChar('0')).arg(s % 60, 2, 10, QChar('0'));
}

constexpr int kNoteStepRole = Qt::UserRole;  // a note row's step; -1: a note on the whole run

}  // namespace

ReplayPane::ReplayPane(QWidget* parent)
    : QWidget(parent),
      m_armView(new ArmView(ArmModel::nao(), this)),
      m_plots(new LivePlots(this)),
      m_slider(new TimelineSlider(this)),
      m_play(new QPushButton(tr("Play"), this)),
      m_speedBox(new QComboBox(this)),
      m_stepLabel(new QLabel(this)),
      m_metrics(new QLabel(this)),
      m_notes(new QTreeWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  auto* views = new QSplitter(Qt::Horizontal, this);
  views->addWidget(m_armView);
  views->addWidget(m_plots);
  views->setStretchFactor(0, 2);
  views->setStretchFactor(1, 3);
  layout->addWidget(views, 1);
  layout->addLayout(buildTransport());
  m_metrics->setWordWrap(true);
  auto* below = new QHBoxLayout;
  below->addWidget(m_metrics, 3);
  below->addWidget(m_notes, 2);
  layout->addLayout(below);
  m_notes->setObjectName("replayNotes");
  m_notes->setHeaderLabels({tr("Step"), tr("Time"), tr("Note")});
  m_notes->setRootIsDecorated(false);
  m_notes->setToolTip(tr("The run's notes; click one to go to its step"));
  m_notes->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_notes->header()->setStretchLastSection(true);
  m_notes->setMaximumHeight(140);
  m_notes->hide();
  const auto seek = [this](QTreeWidgetItem* item) {
    const qlonglong step = item ? item->data(0, kNoteStepRole).toLongLong() : -1;
    if (step >= 0) scrubTo(step);
  };
  connect(m_notes, &QTreeWidget::itemClicked, this, seek);
  connect(m_notes, &QTreeWidget::itemActivated, this, seek);
  m_timer.setInterval(kTickMs);
  connect(&m_timer, &QTimer::timeout, this, &ReplayPane::tick);
}

QLayout* ReplayPane::buildTransport() {
  m_slider->setRange(0, 0);
  connect(m_slider, &QSlider::valueChanged, this, [this](int v) {
    if (v != m_cursor) scrubTo(v);
  });
  m_play->setCheckable(true);
  m_play->setShortcut(Qt::Key_Space);
  connect(m_play, &QPushButton::toggled, this, &ReplayPane::setPlaying);
  for (int f : {1, 4, 16}) m_speedBox->addItem(tr("%1×").arg(f), f);
  m_speedBox->setAccessibleName(tr("Replay speed"));
  m_speedBox->setAccessibleDescription(tr("How many times faster than the run the replay plays"));
  m_slider->setAccessibleName(tr("Replay position"));
  m_slider->setAccessibleDescription(tr("The step the replay shows; the arrow keys step"));
  connect(m_speedBox, &QComboBox::currentIndexChanged, this,
          [this] { setSpeed(m_speedBox->currentData().toInt()); });
  auto* transport = new QHBoxLayout;
  transport->addWidget(m_play);
  transport->addWidget(m_speedBox);
  transport->addWidget(m_slider, 1);
  transport->addWidget(m_stepLabel);
  return transport;
}

void ReplayPane::clear(const QString& text) {
  setPlaying(false);
  m_records.clear();
  m_presses.clear();
  m_metrics->setText(text);
  showNotes({});
  const QSignalBlocker block(m_slider);
  m_slider->setRange(0, 0);
}

bool ReplayPane::setRun(const store::RunRow& run, std::vector<StepRecord> records,
                        std::vector<PressEvent> presses, std::vector<store::RunNote> notes) {
  setPlaying(false);
  m_records = std::move(records);
  m_presses = std::move(presses);
  m_params = store::runParameters(run.info);
  m_plots->setTask(m_params.task);
  const QString status = RunBrowser::statusText(run.status);
  if (m_records.empty()) {
    clear(tr("Run %1 has no logged steps (%2).").arg(run.id).arg(status));
    showNotes(notes);
    return false;
  }
  const RunMetrics m = computeMetrics(m_records, m_params);
  QString flag;
  if (store::endedEarly(run.status))
    flag = tr("  <b style='color:#b71c1c'>%1: %2</b>")
               .replace(QStringLiteral("#b71c1c"), theme::alert(palette()).name())  // dark too
               .arg(status, RunBrowser::reasonText(run.statusReason));
  m_metrics->setText(
      tr("Run %1, %2, %3 steps on the %8 arm. MAE over the last %9 steps %4 rad; EMG error "
         "%5; feedback %6; converged at %7.")
          .arg(run.id)
          .arg(qs(run.info.condition))
          .arg(m_records.size())
          .arg(m.mae, 0, 'f', 4)
          .arg(m.emgError, 0, 'f', 3)
          .arg(m.feedbackCount)
          .arg(m.convergenceStep < 0 ? tr("never") : tr("step %1").arg(m.convergenceStep))
          .arg(run.info.arm.empty() ? tr("unrecorded") : qs(run.info.arm))
          .arg(m_params.maeTailSteps) +
      flag +
      // a simulated run had nobody watching; older runs recorded the defaults, as they showed
      (run.info.kind == store::RunKind::kSimulated ? QString()
                                                   : "<br>" + displayText(m_params.display)));
  {
    const QSignalBlocker block(m_slider);
    m_slider->setRange(0, static_cast<int>(m_records.size()) - 1);
  }
  showNotes(notes);
  m_cursor = -1;
  scrubTo(0);
  return true;
}

void ReplayPane::scrubTo(std::int64_t step) {
  if (m_records.empty()) return;
  m_cursor = std::clamp<std::int64_t>(step, 0, static_cast<std::int64_t>(m_records.size()) - 1);
  {
    const QSignalBlocker block(m_slider);
    m_slider->setValue(static_cast<int>(m_cursor));
  }
  showCursor();
}

void ReplayPane::showCursor() {
  const StepRecord& r = m_records[static_cast<std::size_t>(m_cursor)];
  ArmScene scene;
  scene.leftFlexionRad = r.learnerRad;
  scene.rightFlexionRad = r.targetRad;
  scene.targetFlexionRad = r.targetRad;
  scene.thresholdRad = m_params.task.reward.thresholdRad;
  m_armView->setScene(scene);
  // the experimenter sees the agent's intent whatever the participant saw
  const double before = m_cursor > 0 ? m_records[static_cast<std::size_t>(m_cursor) - 1].learnerRad
                                     : m_params.task.initialAngleRad;
  const AgentIntent a = agentIntent(m_params.task, before, r.mu, r.sigma);
  m_armView->setIntent(ArmIntent{true, a.meanRad, a.lowRad, a.highRad});
  ArmOverlay overlay;
  overlay.step = r.step;
  overlay.totalSteps = static_cast<qint64>(m_records.size());
  m_armView->setOverlay(overlay);

  // the plots show the window that ends at the cursor, with the presses in it
  const std::int64_t first = std::max<std::int64_t>(0, m_cursor - m_plots->windowSteps() + 1);
  const std::vector<StepRecord> window(m_records.begin() + first, m_records.begin() + m_cursor + 1);
  std::vector<PressEvent> presses;
  for (const PressEvent& p : m_presses)
    if (p.appliedStep >= first && p.appliedStep <= m_cursor) presses.push_back(p);
  if (m_presses.empty())  // simulated runs log presses per step only
    for (const StepRecord& s : window)
      if (s.pressCount > 0)
        presses.push_back(PressEvent{s.presses, s.timeS, s.step, true, s.timeS});
  m_plots->clear();
  if (first > 0)
    m_plots->setLearnerBefore(m_records[static_cast<std::size_t>(first) - 1].learnerRad);
  m_plots->append(window, presses);
  m_stepLabel->setText(
      tr("step %1 / %2, %3 s").arg(r.step).arg(m_records.size()).arg(r.timeS, 0, 'f', 2));
}

void ReplayPane::showNotes(const std::vector<store::RunNote>& notes) {
  m_notes->clear();
  std::vector<TimelineSlider::Marker> markers;
  const double stepS = m_params.stepMs / 1000.0;
  const auto last = static_cast<std::int64_t>(m_records.size()) - 1;
  for (const store::RunNote& n : notes) {
    const QString text = qs(n.note);
    auto* item = new QTreeWidgetItem(m_notes);
    item->setData(0, kNoteStepRole, QVariant::fromValue<qlonglong>(n.step));
    item->setToolTip(2, text);
    item->setText(2, text);
    if (n.step < 0) {                            // a note on the whole run: no step to go to
      item->setText(0, QString(QChar(0x2013)));  // an en dash: none
      item->setText(1, QString(QChar(0x2013)));
      continue;
    }
    // the run's time at the step, as the main window's clock showed it during the run
    item->setText(0, QString::number(n.step));
    item->setText(1, minutes(static_cast<double>(n.step) * stepS));
    // the steps taken when the note was made: the step that came next, the last if the run ended
    if (last >= 0)
      markers.push_back({static_cast<int>(std::min<std::int64_t>(n.step, last)),
                         tr("Step %1: %2").arg(n.step).arg(text)});
  }
  m_slider->setMarkers(std::move(markers));
  m_notes->setVisible(!notes.empty());
}

QString ReplayPane::displayText(const DisplayConfig& display) {
  QStringList seen;
  if (display.showTarget) seen << tr("target");
  if (display.showBand) seen << tr("band");
  if (display.showIntent) seen << tr("the agent's intent");
  if (display.showPlots) seen << tr("plots");
  return seen.isEmpty() ? tr("Participant saw: the arms only.")
                        : tr("Participant saw: the arms, %1.").arg(seen.join(tr(", ")));
}

void ReplayPane::setPlaying(bool playing) {
  if (playing && m_records.empty()) playing = false;
  {
    const QSignalBlocker block(m_play);
    m_play->setChecked(playing);
  }
  m_play->setText(playing ? tr("Pause") : tr("Play"));
  if (playing)
    m_timer.start();
  else
    m_timer.stop();
}

void ReplayPane::setSpeed(int factor) {
  m_speed = std::max(1, factor);
  const int index = m_speedBox->findData(m_speed);
  if (index >= 0 && index != m_speedBox->currentIndex()) {
    const QSignalBlocker block(m_speedBox);
    m_speedBox->setCurrentIndex(index);
  }
}

void ReplayPane::tick() {
  if (m_cursor + 1 >= static_cast<std::int64_t>(m_records.size())) {
    setPlaying(false);
    return;
  }
  scrubTo(m_cursor + m_speed);
}

}  // namespace ui
}  // namespace acrl

#include "ui/review/run_browser.h"

#include <QHeaderView>
#include <QRegularExpression>
#include <QVBoxLayout>
#include "ui/theme/theme_colours.h"

namespace acrl {
namespace ui {
namespace {

// the run list's columns
enum Column { kRun, kCondition, kStatus, kSteps, kMae, kEmgError, kFeedback, kConverged, kArm };

QString qs(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

RunBrowser::RunBrowser(QWidget* parent) : QWidget(parent), m_tree(new QTreeWidget(this)) {
  m_tree->setAccessibleName(tr("Runs"));
  m_tree->setAccessibleDescription(
      tr("The database's runs by study and participant: choose one "
         "to replay it"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_tree);
  m_tree->setHeaderLabels({tr("Run"), tr("Condition"), tr("Status"), tr("Steps"), tr("MAE (rad)"),
                           tr("EMG error"), tr("Feedback"), tr("Converged at"), tr("Arm")});
  m_tree->headerItem()->setToolTip(kArm, tr("The arm the run really ran: simbody (the "
                                            "simulated Nao) or kinematic (the ideal servo)"));
  // sized to their contents once per change of the list, not at every cell's change
  m_tree->header()->setSectionResizeMode(QHeaderView::Interactive);
  m_tree->setUniformRowHeights(true);
  // a dozen rows at least: the list is what a reviewer opens the file for
  m_tree->setMinimumHeight(m_tree->fontMetrics().height() * 14);
  m_showArrived.setSingleShot(true);
  m_showArrived.setInterval(100);
  connect(&m_showArrived, &QTimer::timeout, this, &RunBrowser::showArrivedMetrics);
  connect(m_tree, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (item && item->data(kRun, Qt::UserRole).isValid())
      emit runChosen(item->data(kRun, Qt::UserRole).toLongLong());
  });
}

QString RunBrowser::statusText(store::RunStatus status) {
  switch (status) {
    case store::RunStatus::kPlanned:
      return tr("planned");
    case store::RunStatus::kRunning:
      return tr("running");
    case store::RunStatus::kComplete:
      return tr("complete");
    case store::RunStatus::kAborted:
      return tr("aborted");
    case store::RunStatus::kInterrupted:
      return tr("interrupted");
    case store::RunStatus::kDiverged:
      return tr("diverged");
  }
  return {};
}

QString RunBrowser::reasonText(const std::string& reason) {
  // the reasons core/store and the session controller write, word for word
  const QString r = qs(reason);
  if (r == "the application ended during the run")
    return tr("the application ended during the run");
  static const QRegularExpression stopped("^stopped by the experimenter at step (\\d+)$");
  if (const auto m = stopped.match(r); m.hasMatch())
    return tr("stopped by the experimenter at step %1").arg(m.captured(1));
  // core/study/run.cc, RunDivergence::text()
  static const QRegularExpression diverged("^diverged at step (\\d+) \\((.+) is not finite\\)$");
  if (const auto m = diverged.match(r); m.hasMatch())
    return tr("diverged at step %1 (%2 is not finite)").arg(m.captured(1), m.captured(2));
  return r;
}

QTreeWidgetItem* RunBrowser::groupFor(const store::RunRow& r,
                                      std::map<QString, QTreeWidgetItem*>& groups) {
  const bool simulated = r.info.kind == store::RunKind::kSimulated;
  const QString key = !r.participantCode.empty() ? qs(r.participantCode)
                      : simulated                ? QString("~simulated")
                                                 : QString("~other");
  QTreeWidgetItem*& item = groups[key];
  if (!item) {
    item = new QTreeWidgetItem(m_tree);
    item->setText(kRun, !r.participantCode.empty() ? tr("Participant %1").arg(key)
                        : simulated                ? tr("Simulated runs")
                                                   : tr("Sessions outside a study"));
    item->setExpanded(true);
  }
  return item;
}

void RunBrowser::setRuns(const std::vector<store::RunRow>& runs) {
  m_tree->clear();
  m_items.clear();
  m_arrived.clear();
  std::map<QString, QTreeWidgetItem*> groups;
  for (const store::RunRow& r : runs) {
    auto* item = new QTreeWidgetItem(groupFor(r, groups));
    m_items[r.id] = item;
    item->setData(kRun, Qt::UserRole, QVariant::fromValue<qlonglong>(r.id));
    item->setText(kRun, r.info.orderPosition >= 0
                            ? tr("#%1 (part %2)").arg(r.id).arg(r.info.orderPosition + 1)
                            : tr("#%1").arg(r.id));
    item->setText(kCondition,
                  qs(r.info.condition) +
                      (r.info.kind == store::RunKind::kPractice ? tr(" (practice)") : QString()));
    item->setText(kStatus,
                  statusText(r.status) +
                      (r.statusReason.empty() ? QString() : ": " + reasonText(r.statusReason)));
    item->setText(kSteps, r.stepsLogged < 0 ? tr("counting…") : QString::number(r.stepsLogged));
    item->setText(kArm, qs(r.info.arm));
    if (store::endedEarly(r.status)) {
      for (int c = 0; c < m_tree->columnCount(); ++c)
        item->setForeground(c, theme::alert(palette()));
      item->setToolTip(kStatus, tr("This run did not finish; what was logged is shown."));
    }
    if (r.metrics)
      showMetrics(item, r.metrics, {});
    else if (r.stepsLogged != 0)
      item->setText(kMae, tr("computing…"));
  }
  m_tree->header()->resizeSections(QHeaderView::ResizeToContents);
}

void RunBrowser::setMetrics(std::int64_t runId, std::int64_t steps,
                            const std::optional<store::StoredMetrics>& m, const QString& error) {
  m_arrived.push_back({runId, steps, m, error});
  if (!m_showArrived.isActive()) m_showArrived.start();
}

void RunBrowser::showArrivedMetrics() {
  for (const Arrived& a : m_arrived)
    if (QTreeWidgetItem* item = itemOf(a.runId)) {
      if (a.steps >= 0) item->setText(kSteps, QString::number(a.steps));
      showMetrics(item, a.metrics, a.error);
    }
  m_arrived.clear();
  m_tree->header()->resizeSections(QHeaderView::ResizeToContents);
}

void RunBrowser::showMetrics(QTreeWidgetItem* item, const std::optional<store::StoredMetrics>& m,
                             const QString& error) {
  if (!m) {
    item->setText(kMae, error.isEmpty() ? QString() : tr("unreadable"));
    item->setToolTip(kMae, error);
    return;
  }
  item->setText(kMae, QString::number(m->mae, 'f', 4));
  item->setText(kEmgError, QString::number(m->emgError, 'f', 3));
  item->setText(kFeedback, QString::number(m->feedbackCount));
  item->setText(kConverged,
                m->convergenceStep < 0 ? tr("never") : QString::number(m->convergenceStep));
}

QTreeWidgetItem* RunBrowser::itemOf(std::int64_t runId) const {
  const auto it = m_items.find(runId);
  return it == m_items.end() ? nullptr : it->second;
}

}  // namespace ui
}  // namespace acrl

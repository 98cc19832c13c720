#include "ui/review/review_window.h"

#include <qcustomplot.h>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "core/analysis/figure_data.h"
#include "core/analysis/report_files.h"
#include "core/analysis/study_loader.h"
#include "core/analysis/study_statistics.h"
#include "core/io/json.h"
#include "core/robot/arm_model.h"
#include "core/store/run_results.h"
#include "core/store/study_export.h"
#include "ui/arm_view/arm_view.h"
#include "ui/figures/study_figures.h"
#include "ui/live_plots/live_plots.h"
#include "ui/preferences/studio_settings.h"

namespace acrl {
namespace ui {
namespace {

constexpr int kTickMs = 30;  // one logged step per tick at 1x: the run's own pace
constexpr int kMaxRecent = 8;
constexpr int kArmColumn = 8;  // the last column of the run list

QString qs(const std::string& s) { return QString::fromStdString(s); }

// A warning that does not block: the window stays usable, and the rest of the file is shown.
void warn(QWidget* parent, const QString& text) {
  auto* box = new QMessageBox(QMessageBox::Warning, ReviewWindow::tr("Review"), text,
                              QMessageBox::Ok, parent);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

Parameters parametersOf(const store::RunRow& run) {
  try {
    return Parameters::fromJson(parseJson(run.info.parametersJson));
  } catch (const std::exception&) {
    return Parameters{};  // a planned run outside a study, or an unreadable record: the defaults
  }
}

}  // namespace

ReviewWindow::ReviewWindow(QWidget* parent)
    : QMainWindow(parent),
      m_runs(new QTreeWidget(this)),
      m_armView(new ArmView(ArmModel::nao(), this)),
      m_plots(new LivePlots(this)),
      m_slider(new QSlider(Qt::Horizontal, this)),
      m_play(new QPushButton(tr("Play"), this)),
      m_speedBox(new QComboBox(this)),
      m_stepLabel(new QLabel(this)),
      m_metrics(new QLabel(this)),
      m_studyBox(new QComboBox(this)),
      m_statistics(new QTextBrowser(this)) {
  setWindowTitle(tr("Review"));
  buildUi();
  m_timer.setInterval(kTickMs);
  connect(&m_timer, &QTimer::timeout, this, &ReviewWindow::tick);
  resize(1400, 860);
}

ReviewWindow::~ReviewWindow() = default;

void ReviewWindow::buildUi() {
  buildMenu();
  buildControls();
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(m_runs);
  split->addWidget(buildReplay());
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 3);

  QWidget* analyses = buildAnalyses();
  auto* tabs = new QTabWidget(this);
  tabs->addTab(split, tr("Runs and replay"));
  tabs->addTab(analyses, tr("Figures"));
  tabs->addTab(m_statistics, tr("Statistics"));
  setCentralWidget(tabs);
}

void ReviewWindow::buildMenu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open database…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Study database"), {}, tr("Study databases (*.sqlite *.db);;All files (*)"));
    if (!path.isEmpty()) openDatabase(path);
  });
  QMenu* recent = file->addMenu(tr("Open &recent"));
  connect(recent, &QMenu::aboutToShow, this, [this, recent] {
    recent->clear();
    for (const QString& path : recentDatabases())
      recent->addAction(path, this, [this, path] { openDatabase(path); });
    if (recent->isEmpty()) recent->addAction(tr("(none)"))->setEnabled(false);
  });
  file->addSeparator();
  file->addAction(tr("&Close"), this, &QWidget::close);
}

// the run list and the replay's transport
void ReviewWindow::buildControls() {
  m_runs->setHeaderLabels({tr("Run"), tr("Condition"), tr("Status"), tr("Steps"), tr("MAE (rad)"),
                           tr("EMG error"), tr("Feedback"), tr("Converged at"), tr("Arm")});
  m_runs->headerItem()->setToolTip(kArmColumn, tr("The arm the run really ran: simbody (the "
                                                  "simulated Nao) or kinematic (the ideal servo)"));
  m_runs->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  connect(m_runs, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (item && item->data(0, Qt::UserRole).isValid())
      openRun(item->data(0, Qt::UserRole).toLongLong());
  });

  m_slider->setRange(0, 0);
  connect(m_slider, &QSlider::valueChanged, this, [this](int v) {
    if (v != m_cursor) scrubTo(v);
  });
  m_play->setCheckable(true);
  m_play->setShortcut(Qt::Key_Space);
  connect(m_play, &QPushButton::toggled, this, &ReviewWindow::setPlaying);
  for (int f : {1, 4, 16}) m_speedBox->addItem(tr("%1×").arg(f), f);
  connect(m_speedBox, &QComboBox::currentIndexChanged, this,
          [this] { setSpeed(m_speedBox->currentData().toInt()); });
}

QWidget* ReviewWindow::buildReplay() {
  auto* replay = new QWidget(this);
  auto* rl = new QVBoxLayout(replay);
  auto* views = new QSplitter(Qt::Horizontal, replay);
  views->addWidget(m_armView);
  views->addWidget(m_plots);
  views->setStretchFactor(0, 2);
  views->setStretchFactor(1, 3);
  rl->addWidget(views, 1);
  auto* transport = new QHBoxLayout;
  transport->addWidget(m_play);
  transport->addWidget(m_speedBox);
  transport->addWidget(m_slider, 1);
  transport->addWidget(m_stepLabel);
  rl->addLayout(transport);
  m_metrics->setWordWrap(true);
  rl->addWidget(m_metrics);
  return replay;
}

QWidget* ReviewWindow::buildAnalyses() {
  // the analyses: the paper's six figures and the statistics, for one study of the file
  auto* analyses = new QWidget(this);
  auto* al = new QVBoxLayout(analyses);
  auto* chooser = new QHBoxLayout;
  chooser->addWidget(new QLabel(tr("Study:"), analyses));
  chooser->addWidget(m_studyBox, 1);
  al->addLayout(chooser);
  auto* grid = new QWidget(analyses);
  auto* gl = new QGridLayout(grid);
  for (int i = 0; i < 6; ++i) {
    auto* plot = new QCustomPlot(grid);
    plot->setMinimumSize(320, 220);
    gl->addWidget(plot, i / 3, i % 3);
    m_figures.push_back(plot);
  }
  al->addWidget(grid, 1);
  connect(m_studyBox, &QComboBox::activated, this, [this] {
    if (m_studyBox->currentIndex() >= 0) showAnalyses(m_studyBox->currentData().toLongLong());
  });
  return analyses;
}

QStringList ReviewWindow::recentDatabases() { return StudioSettings().recentReviews(); }

void ReviewWindow::rememberRecent(const QString& path) {
  QStringList recent = recentDatabases();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kMaxRecent) recent.removeLast();
  StudioSettings().setRecentReviews(recent);
}

bool ReviewWindow::openDatabase(const QString& path) {
  m_timing.start();
  setPlaying(false);
  m_problems.clear();
  m_runRows.clear();
  m_records.clear();
  m_db.reset();
  if (!QFileInfo::exists(path)) {
    m_problems << tr("%1 does not exist.").arg(path);
    warn(this, m_problems.back());
    return false;
  }
  try {
    // read-only: never a consent file or a new one, never migrated; a read-only medium will do
    m_db = std::make_unique<store::StudyDatabase>(path.toStdString(),
                                                  store::StudyDatabase::OpenFor::kReading);
    m_runRows = m_db->runs();
  } catch (const std::exception& e) {
    m_problems << tr("Cannot read %1: %2").arg(path, qs(e.what()));
    warn(this, tr("%1\n\nThe file may be damaged or not a study database.").arg(m_problems.back()));
    fillRuns();
    return false;
  }
  setWindowTitle(tr("Review: %1").arg(QFileInfo(path).fileName()));
  rememberRecent(path);
  fillRuns();
  m_studyBox->clear();
  try {
    for (const store::StudyRow& study : m_db->studies())
      m_studyBox->addItem(qs(study.name), QVariant::fromValue<qlonglong>(study.id));
  } catch (const std::exception& e) {
    m_problems << tr("Studies: %1").arg(qs(e.what()));
  }
  if (m_studyBox->count() > 0) showAnalyses(m_studyBox->itemData(0).toLongLong());
  m_timing.runListFilled();  // drawn only now: fillRuns() and the analyses run on this thread
  m_timing.analysesDrawn();
  if (!m_problems.isEmpty())
    warn(this, tr("Parts of %1 cannot be read; the rest is shown.\n\n%2")
                   .arg(path, m_problems.join("\n")));
  return true;
}

void ReviewWindow::fillRuns() {
  m_runs->clear();
  std::map<std::string, QTreeWidgetItem*> groups;
  const auto groupFor = [&](const store::RunRow& r) {
    const std::string key = !r.participantCode.empty()   ? r.participantCode
                            : r.info.kind == "simulated" ? std::string("~simulated")
                                                         : std::string("~other");
    auto& item = groups[key];
    if (!item) {
      item = new QTreeWidgetItem(m_runs);
      item->setText(0, key == "~simulated" ? tr("Simulated runs")
                       : key == "~other"   ? tr("Sessions outside a study")
                                           : tr("Participant %1").arg(qs(key)));
      item->setExpanded(true);
    }
    return item;
  };
  for (const store::RunRow& r : m_runRows) {
    auto* item = new QTreeWidgetItem(groupFor(r));
    item->setData(0, Qt::UserRole, QVariant::fromValue<qlonglong>(r.id));
    item->setText(0, r.info.orderPosition >= 0
                         ? tr("#%1 (part %2)").arg(r.id).arg(r.info.orderPosition + 1)
                         : tr("#%1").arg(r.id));
    item->setText(
        1, qs(r.info.condition) + (r.info.kind == "practice" ? tr(" (practice)") : QString()));
    item->setText(2,
                  qs(r.status) + (r.statusReason.empty() ? QString() : ": " + qs(r.statusReason)));
    item->setText(3, QString::number(r.stepsLogged));
    item->setText(kArmColumn, qs(r.info.arm));
    if (r.status == "interrupted" || r.status == "aborted") {
      for (int c = 0; c < m_runs->columnCount(); ++c) item->setForeground(c, QColor("#b71c1c"));
      item->setToolTip(2, tr("This run did not finish; what was logged is shown."));
    }
    if (r.stepsLogged == 0) continue;
    try {
      const RunMetrics m = computeMetrics(m_db->steps(r.id), parametersOf(r));
      item->setText(4, QString::number(m.mae, 'f', 4));
      item->setText(5, QString::number(m.emgError, 'f', 3));
      item->setText(6, QString::number(m.feedbackCount));
      item->setText(7, m.convergenceStep < 0 ? tr("never") : QString::number(m.convergenceStep));
    } catch (const std::exception& e) {
      item->setText(4, tr("unreadable"));
      m_problems << tr("Run %1: %2").arg(r.id).arg(qs(e.what()));
    }
  }
  statusBar()->showMessage(
      m_problems.isEmpty()
          ? tr("%n run(s).", nullptr, static_cast<int>(m_runRows.size()))
          : tr("%n problem(s) while reading.", nullptr, static_cast<int>(m_problems.size())));
}

bool ReviewWindow::openRun(std::int64_t runId) {
  setPlaying(false);
  const auto run = std::find_if(m_runRows.begin(), m_runRows.end(),
                                [&](const store::RunRow& r) { return r.id == runId; });
  if (!m_db || run == m_runRows.end()) return false;
  try {
    m_records = m_db->steps(runId);
    m_presses = m_db->presses(runId);
  } catch (const std::exception& e) {
    m_records.clear();
    m_presses.clear();
    m_metrics->setText(tr("Run %1 cannot be read: %2").arg(runId).arg(qs(e.what())));
    return false;
  }
  m_params = parametersOf(*run);
  m_plots->setThreshold(m_params.task.reward.thresholdRad);
  m_plots->setAngleRange(m_params.task.joint.minRad, m_params.task.joint.maxRad);
  if (m_records.empty()) {
    m_metrics->setText(tr("Run %1 has no logged steps (%2).").arg(runId).arg(qs(run->status)));
    m_slider->setRange(0, 0);
    return false;
  }
  const RunMetrics m = computeMetrics(m_records, m_params);
  QString flag;
  if (run->status == "interrupted" || run->status == "aborted")
    flag = tr("  <b style='color:#b71c1c'>%1: %2</b>").arg(qs(run->status), qs(run->statusReason));
  m_metrics->setText(
      tr("Run %1, %2, %3 steps on the %8 arm. MAE over the last 5000 steps %4 rad; EMG error "
         "%5; feedback %6; converged at %7.")
          .arg(runId)
          .arg(qs(run->info.condition))
          .arg(m_records.size())
          .arg(m.mae, 0, 'f', 4)
          .arg(m.emgError, 0, 'f', 3)
          .arg(m.feedbackCount)
          .arg(m.convergenceStep < 0 ? tr("never") : tr("step %1").arg(m.convergenceStep))
          .arg(run->info.arm.empty() ? tr("unrecorded") : qs(run->info.arm)) +
      flag);
  {
    const QSignalBlocker block(m_slider);
    m_slider->setRange(0, static_cast<int>(m_records.size()) - 1);
  }
  m_cursor = -1;
  scrubTo(0);
  return true;
}

void ReviewWindow::scrubTo(std::int64_t step) {
  if (m_records.empty()) return;
  m_cursor = std::clamp<std::int64_t>(step, 0, static_cast<std::int64_t>(m_records.size()) - 1);
  {
    const QSignalBlocker block(m_slider);
    m_slider->setValue(static_cast<int>(m_cursor));
  }
  showCursor();
}

void ReviewWindow::showCursor() {
  const StepRecord& r = m_records[static_cast<std::size_t>(m_cursor)];
  ArmScene scene;
  scene.leftFlexionRad = r.learnerRad;
  scene.rightFlexionRad = r.targetRad;
  scene.targetFlexionRad = r.targetRad;
  scene.thresholdRad = m_params.task.reward.thresholdRad;
  m_armView->setScene(scene);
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
  m_plots->append(window, presses);
  m_stepLabel->setText(
      tr("step %1 / %2, %3 s").arg(r.step).arg(m_records.size()).arg(r.timeS, 0, 'f', 2));
}

void ReviewWindow::setPlaying(bool playing) {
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

void ReviewWindow::setSpeed(int factor) {
  m_speed = std::max(1, factor);
  const int index = m_speedBox->findData(m_speed);
  if (index >= 0 && index != m_speedBox->currentIndex()) {
    const QSignalBlocker block(m_speedBox);
    m_speedBox->setCurrentIndex(index);
  }
}

bool ReviewWindow::showAnalyses(std::int64_t studyId) {
  for (QCustomPlot* plot : m_figures) {
    plot->clearPlottables();
    plot->clearItems();
    plot->replot();
  }
  if (!m_db) return false;
  try {
    const analysis::StudyData study = analysis::loadStudy(*m_db, studyId);
    StudyFigures::maeOverTime(*m_figures[0], analysis::maeOverTime(study));
    StudyFigures::emgWindow(*m_figures[1], analysis::emgWindow(study));
    StudyFigures::feedbackTiming(*m_figures[2], analysis::feedbackTiming(study));
    StudyFigures::maeByCondition(*m_figures[3],
                                 analysis::measureByCondition(study, analysis::Measure::kMae));
    StudyFigures::emgErrorByCondition(
        *m_figures[4], analysis::measureByCondition(study, analysis::Measure::kEmgError));
    StudyFigures::feedbackCountByCondition(
        *m_figures[5], analysis::measureByCondition(study, analysis::Measure::kFeedbackCount));
    for (QCustomPlot* plot : m_figures) {
      // the report's figures are drawn for a page; on screen, six share the window
      for (int i = 0; i < plot->plotLayout()->elementCount(); ++i)
        if (auto* title = qobject_cast<QCPTextElement*>(plot->plotLayout()->elementAt(i))) {
          QFont font = title->font();
          font.setPointSizeF(std::min(font.pointSizeF(), 10.0));
          title->setFont(font);
        }
      plot->replot();
    }
    m_statistics->setMarkdown(
        qs(analysis::summaryMarkdown(study, analysis::studyStatistics(study), {})));
    return true;
  } catch (const std::exception& e) {
    m_statistics->setPlainText(tr("This study cannot be analysed: %1").arg(qs(e.what())));
    return false;
  }
}

QString ReviewWindow::analysesText() const { return m_statistics->toPlainText(); }

void ReviewWindow::tick() {
  if (m_cursor + 1 >= static_cast<std::int64_t>(m_records.size())) {
    setPlaying(false);
    return;
  }
  scrubTo(m_cursor + m_speed);
}

}  // namespace ui
}  // namespace acrl

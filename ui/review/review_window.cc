#include "ui/review/review_window.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <algorithm>

#include "ui/preferences/studio_settings.h"
#include "ui/review/analyses_pane.h"
#include "ui/review/replay_pane.h"
#include "ui/review/review_loader.h"
#include "ui/review/run_browser.h"

namespace acrl {
namespace ui {
namespace {

constexpr int kMaxRecent = 8;

QString qs(const std::string& s) { return QString::fromStdString(s); }

// A warning that does not block: the window stays usable, and the rest of the file is shown.
void warn(QWidget* parent, const QString& text) {
  auto* box = new QMessageBox(QMessageBox::Warning, ReviewWindow::tr("Review"), text,
                              QMessageBox::Ok, parent);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

}  // namespace

ReviewWindow::ReviewWindow(QWidget* parent)
    : QMainWindow(parent),
      m_browser(new RunBrowser(this)),
      m_replay(new ReplayPane(this)),
      m_analyses(new AnalysesPane(this)),
      m_loader(new ReviewLoader(this)) {
  setWindowTitle(tr("Review"));
  buildUi();
  connect(m_browser, &RunBrowser::runChosen, this, [this](qint64 id) { openRun(id); });
  connect(m_analyses, &AnalysesPane::studyChosen, this, &ReviewWindow::showAnalyses);
  connect(m_analyses, &AnalysesPane::drawn, this, [this] {
    m_timing.analysesDrawn();
    emit analysesShown();
  });
  resize(1400, 860);
}

// The loader's jobs end (and close their connections) before the panes they report to go.
ReviewWindow::~ReviewWindow() { delete m_loader; }

void ReviewWindow::buildUi() {
  buildMenu();
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(m_browser);
  split->addWidget(m_replay);
  split->setChildrenCollapsible(false);
  // the run list gets most of the height; the handle is wide enough to see and to grab
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  split->setHandleWidth(8);
  split->setStyleSheet(
      "QSplitter::handle:vertical { background: palette(mid); margin: 2px 40%; "
      "border-radius: 2px; }");
  auto* tabs = new QTabWidget(this);
  tabs->addTab(split, tr("Runs and replay"));
  tabs->addTab(m_analyses, tr("Analyses"));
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
  m_loader->cancel();
  m_replay->clear();
  m_problems.clear();
  m_runRows.clear();
  m_metricsPending = 0;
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
    // the counts a run stored when it ended: counting the others' steps is the background's
    m_runRows = m_db->runs(0, store::StudyDatabase::StepCounts::kStored);
  } catch (const std::exception& e) {
    m_problems << tr("Cannot read %1: %2").arg(path, qs(e.what()));
    warn(this, tr("%1\n\nThe file may be damaged or not a study database.").arg(m_problems.back()));
    showRuns();
    return false;
  }
  setWindowTitle(tr("Review: %1").arg(QFileInfo(path).fileName()));
  rememberRecent(path);
  showRuns();
  computeMissingMetrics();
  std::vector<std::pair<std::int64_t, QString>> studies;
  try {
    for (const store::StudyRow& study : m_db->studies())
      studies.emplace_back(study.id, qs(study.name));
  } catch (const std::exception& e) {
    m_problems << tr("Studies: %1").arg(qs(e.what()));
  }
  m_analyses->setStudies(studies);
  if (!studies.empty())
    showAnalyses(studies.front().first);
  else
    m_timing.analysesDrawn();
  if (!m_problems.isEmpty())
    warn(this, tr("Parts of %1 cannot be read; the rest is shown.\n\n%2")
                   .arg(path, m_problems.join("\n")));
  return true;
}

void ReviewWindow::showRuns() {
  m_browser->setRuns(m_runRows);
  showStatus();
  m_timing.runListFilled();
}

void ReviewWindow::computeMissingMetrics() {
  std::vector<std::int64_t> missing;
  for (const store::RunRow& r : m_runRows)
    if (!r.metrics && r.stepsLogged != 0) missing.push_back(r.id);  // -1: not yet counted
  m_metricsPending = static_cast<int>(missing.size());
  if (missing.empty()) return;
  // the worker reads the file this window's connection reads (an older file's migrated copy)
  m_loader->computeMetrics(
      m_db->sqliteFile(), std::move(missing),
      [this](std::int64_t id, std::int64_t steps, std::optional<store::StoredMetrics> m,
             const QString& error) { metricsArrived(id, steps, m, error); });
}

void ReviewWindow::metricsArrived(std::int64_t runId, std::int64_t steps,
                                  const std::optional<store::StoredMetrics>& metrics,
                                  const QString& error) {
  --m_metricsPending;
  m_browser->setMetrics(runId, steps, metrics, error);
  if (!error.isEmpty()) m_problems << tr("Run %1: %2").arg(runId).arg(error);
  const auto run = std::find_if(m_runRows.begin(), m_runRows.end(),
                                [&](const store::RunRow& r) { return r.id == runId; });
  if (run != m_runRows.end()) {
    run->metrics = metrics;
    if (steps >= 0) run->stepsLogged = steps;
  }
  // Written back only to a file opened for writing, so that the next opening reads them. The
  // review opens every file read-only, so here they are kept in memory, for this opening.
  if (metrics && !m_db->readOnly()) m_db->setRunMetrics(runId, *metrics);
  showStatus();
}

void ReviewWindow::showStatus() {
  const int runs = static_cast<int>(m_runRows.size());
  QString text = m_problems.isEmpty() ? tr("%n run(s).", nullptr, runs)
                                      : tr("%n problem(s) while reading.", nullptr,
                                           static_cast<int>(m_problems.size()));
  if (m_metricsPending > 0)
    text += " " + tr("Computing the metrics of %n run(s)…", nullptr, m_metricsPending);
  statusBar()->showMessage(text);
}

bool ReviewWindow::openRun(std::int64_t runId) {
  const auto run = std::find_if(m_runRows.begin(), m_runRows.end(),
                                [&](const store::RunRow& r) { return r.id == runId; });
  if (!m_db || run == m_runRows.end()) return false;
  try {
    // one run's steps: a few milliseconds for the paper's 10,400
    return m_replay->setRun(*run, m_db->steps(runId), m_db->presses(runId), m_db->notes(runId));
  } catch (const std::exception& e) {
    m_replay->clear(tr("Run %1 cannot be read: %2").arg(runId).arg(qs(e.what())));
    return false;
  }
}

bool ReviewWindow::showAnalyses(std::int64_t studyId) {
  if (!m_db) return false;
  m_analyses->showComputing();
  m_loader->analyse(m_db->sqliteFile(), studyId,
                    [this](std::shared_ptr<const StudyAnalyses> analyses, const QString& error) {
                      if (analyses)
                        m_analyses->present(std::move(analyses));
                      else
                        m_analyses->showError(error);
                    });
  return true;
}

bool ReviewWindow::analysesReady() const { return m_analyses->ready(); }
void ReviewWindow::scrubTo(std::int64_t step) { m_replay->scrubTo(step); }
void ReviewWindow::setPlaying(bool playing) { m_replay->setPlaying(playing); }
void ReviewWindow::setSpeed(int factor) { m_replay->setSpeed(factor); }
std::int64_t ReviewWindow::cursor() const { return m_replay->cursor(); }
const std::vector<StepRecord>& ReviewWindow::records() const { return m_replay->records(); }
ArmView* ReviewWindow::armView() const { return m_replay->armView(); }
LivePlots* ReviewWindow::plots() const { return m_replay->plots(); }
QTreeWidget* ReviewWindow::runList() const { return m_browser->tree(); }
QLabel* ReviewWindow::metricsLabel() const { return m_replay->metricsLabel(); }
std::vector<QCustomPlot*> ReviewWindow::figures() const { return m_analyses->figures(); }
QString ReviewWindow::analysesText() const { return m_analyses->statisticsText(); }

}  // namespace ui
}  // namespace acrl

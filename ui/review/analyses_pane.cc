#include "ui/review/analyses_pane.h"

#include <qcustomplot.h>
#include <QDesktopServices>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/figures/study_figures.h"
#include "ui/review/review_loader.h"

namespace acrl {
namespace ui {
namespace {

constexpr int kFigures = 6;

// The report's figures are drawn for a page; on screen, six share the window.
void fitTitles(QCustomPlot& plot) {
  for (int i = 0; i < plot.plotLayout()->elementCount(); ++i)
    if (auto* title = qobject_cast<QCPTextElement*>(plot.plotLayout()->elementAt(i))) {
      QFont font = title->font();
      font.setPointSizeF(std::min(font.pointSizeF(), 10.0));
      title->setFont(font);
    }
}

// The summary without its "Files" section: the review writes no files, so its links would lead
// nowhere (acrl-cli report writes them).
QString withoutFiles(const std::string& markdown) {
  QString md = QString::fromStdString(markdown);
  const int files = md.indexOf("\n## Files\n");
  if (files >= 0) md.truncate(files + 1);
  return md;
}

}  // namespace

QCustomPlot* makeFigureWidget(QWidget* parent) {
  auto* plot = new QCustomPlot(parent);
  plot->setMinimumSize(320, 220);
  return plot;
}

AnalysesPane::AnalysesPane(QWidget* parent)
    : QWidget(parent),
      m_studyBox(new QComboBox(this)),
      m_state(new QLabel(this)),
      m_tabs(new QTabWidget(this)),
      m_statistics(new QTextBrowser(this)) {
  auto* layout = new QVBoxLayout(this);
  auto* chooser = new QHBoxLayout;
  chooser->addWidget(new QLabel(tr("Study:"), this));
  chooser->addWidget(m_studyBox, 1);
  chooser->addWidget(m_state);
  layout->addLayout(chooser);
  m_tabs->addTab(buildFigures(), tr("Figures"));
  m_tabs->addTab(m_statistics, tr("Statistics"));
  layout->addWidget(m_tabs, 1);
  // a link is opened outside (a web page), never followed in place: that would blank the tab
  m_statistics->setOpenLinks(false);
  connect(m_statistics, &QTextBrowser::anchorClicked, this, &AnalysesPane::openLink);
  connect(m_studyBox, &QComboBox::activated, this, [this] {
    if (m_studyBox->currentIndex() >= 0) emit studyChosen(currentStudy());
  });
}

QWidget* AnalysesPane::buildFigures() {
  auto* grid = new QWidget(this);
  auto* gl = new QGridLayout(grid);
  for (int i = 0; i < kFigures; ++i) {
    m_figures.push_back(makeFigureWidget(grid));
    gl->addWidget(m_figures.back(), i / 3, i % 3);
  }
  return grid;
}

void AnalysesPane::openLink(const QUrl& url) {
  if (!url.isRelative()) QDesktopServices::openUrl(url);
}

void AnalysesPane::setStudies(const std::vector<std::pair<std::int64_t, QString>>& studies) {
  m_studyBox->clear();
  for (const auto& [id, name] : studies)
    m_studyBox->addItem(name, QVariant::fromValue<qlonglong>(id));
  if (studies.empty()) {
    clearFigures();
    m_statistics->setPlainText(tr("The file holds no study to analyse."));
    m_state->clear();
  }
}

std::int64_t AnalysesPane::currentStudy() const {
  return m_studyBox->currentIndex() >= 0 ? m_studyBox->currentData().toLongLong() : 0;
}

void AnalysesPane::clearFigures() {
  ++m_drawing;
  for (QCustomPlot* plot : m_figures) {
    plot->clearPlottables();
    plot->clearItems();
    plot->replot();
  }
}

void AnalysesPane::showComputing() {
  clearFigures();
  m_ready = false;
  m_state->setText(tr("Computing…"));
  m_statistics->setPlainText(tr("Computing the analyses…"));
}

void AnalysesPane::showError(const QString& why) {
  clearFigures();
  m_statistics->setPlainText(tr("This study cannot be analysed: %1").arg(why));
  m_state->setText(tr("Cannot be analysed"));
  m_ready = true;
  emit drawn();
}

void AnalysesPane::present(std::shared_ptr<const StudyAnalyses> analyses) {
  clearFigures();
  m_analyses = std::move(analyses);
  m_statistics->setMarkdown(withoutFiles(m_analyses->statisticsMarkdown));
  m_state->setText(tr("Drawing…"));
  drawFigure(0);
}

void AnalysesPane::drawFigure(std::size_t index) {
  const StudyAnalyses& a = *m_analyses;
  QCustomPlot& plot = *m_figures[index];
  switch (index) {
    case 0:
      StudyFigures::maeOverTime(plot, a.maeOverTime);
      break;
    case 1:
      StudyFigures::emgWindow(plot, a.emgWindow);
      break;
    case 2:
      StudyFigures::feedbackTiming(plot, a.feedbackTiming);
      break;
    case 3:
      StudyFigures::maeByCondition(plot, a.byCondition[0]);
      break;
    case 4:
      StudyFigures::emgErrorByCondition(plot, a.byCondition[1]);
      break;
    default:
      StudyFigures::feedbackCountByCondition(plot, a.byCondition[2]);
      break;
  }
  fitTitles(plot);
  plot.replot();
  if (index + 1 < m_figures.size()) {
    // the next one at the next turn of the event loop: one figure is well within a frame
    QTimer::singleShot(0, this, [this, index, drawing = m_drawing] {
      if (drawing == m_drawing) drawFigure(index + 1);
    });
    return;
  }
  m_state->clear();
  m_ready = true;
  emit drawn();
}

}  // namespace ui
}  // namespace acrl

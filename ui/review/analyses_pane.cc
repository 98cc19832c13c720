#include "ui/review/analyses_pane.h"

#include <qcustomplot.h>
#include <QDesktopServices>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QScrollArea>
#include <QScrollBar>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/figures/figure_card.h"
#include "ui/figures/figure_list.h"
#include "ui/review/review_loader.h"

namespace acrl {
namespace ui {
namespace {

constexpr int kFigures = static_cast<int>(kStudyFigureCount);
constexpr int kColumns = 3;
constexpr int kRows = (kFigures + kColumns - 1) / kColumns;
constexpr int kRowsInView = 2;  // the paper's six fill the view; the scatter is a scroll below

}  // namespace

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
  m_scroll = new QScrollArea(this);
  m_scroll->setWidgetResizable(true);
  m_scroll->setFrameShape(QFrame::NoFrame);
  m_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  m_grid = new QWidget(m_scroll);
  auto* gl = new QGridLayout(m_grid);
  for (int i = 0; i < kFigures; ++i) {
    m_cards.push_back(new FigureCard(m_grid));
    gl->addWidget(m_cards.back(), i / kColumns, i % kColumns);
  }
  m_scroll->setWidget(m_grid);
  m_scroll->viewport()->installEventFilter(this);
  return m_scroll;
}

bool AnalysesPane::eventFilter(QObject* watched, QEvent* event) {
  // kRowsInView rows of figures to the view's height, the rest below it
  if (watched == m_scroll->viewport() && event->type() == QEvent::Resize)
    m_grid->setMinimumHeight(m_scroll->viewport()->height() * kRows / kRowsInView);
  return QWidget::eventFilter(watched, event);
}

std::vector<QCustomPlot*> AnalysesPane::figures() const {
  std::vector<QCustomPlot*> plots;
  for (FigureCard* card : m_cards) plots.push_back(card->plot());
  return plots;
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
  for (FigureCard* card : m_cards) card->setFigure({});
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
  m_statistics->setMarkdown(QString::fromStdString(m_analyses->statisticsMarkdown));
  m_state->setText(tr("Drawing…"));
  drawFigure(0);
}

void AnalysesPane::drawFigure(std::size_t index) {
  const StudyFigure& figure = m_analyses->figures.at(index);
  m_cards[index]->setFigure(figure.draw, QString::fromLatin1(figure.stem));
  if (index + 1 < m_cards.size()) {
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

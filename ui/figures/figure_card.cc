#include "ui/figures/figure_card.h"

#include <qcustomplot.h>

#include <QDialog>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QMenu>
#include <QMessageBox>
#include <QToolButton>
#include <QVBoxLayout>
#include <stdexcept>

#include "ui/figures/figure_export.h"
#include "ui/figures/figure_style.h"

namespace acrl::ui {
namespace {

// The figure's whole title, however it was fitted.
QString titleOf(const QCustomPlot& plot) {
  auto* title = qobject_cast<QCPTextElement*>(plot.plotLayout()->element(0, 0));
  if (!title) return QString();
  const QVariant full = title->property(figure_style::kFullTextProperty);
  return full.isValid() ? full.toString() : title->text();
}

// The title, then the whole wording of every axis label and legend entry that was shortened
// to fit: the card's tooltip.
QString fullTexts(QCustomPlot& plot) {
  QStringList lines{titleOf(plot)};
  QList<const QObject*> shortened;
  for (const QCPAxisRect* rect : plot.axisRects())
    for (const QCPAxis* axis : rect->axes()) shortened << axis;
  for (int i = 0; i < plot.plottableCount(); ++i) shortened << plot.plottable(i);
  for (const QObject* o : shortened)
    if (const QVariant full = o->property(figure_style::kFullTextProperty); full.isValid())
      lines << full.toString();
  return lines.join(QLatin1Char('\n'));
}

}  // namespace

FigureCard::FigureCard(QWidget* parent, bool canOpenLarge)
    : QWidget(parent), m_plot(new QCustomPlot(this)), m_button(new QToolButton(this)) {
  m_large = new QAction(tr("Open large"), this);
  m_save = new QAction(tr("Save as…"), this);
  connect(m_large, &QAction::triggered, this, &FigureCard::openLarge);
  connect(m_save, &QAction::triggered, this, &FigureCard::chooseFile);
  if (canOpenLarge) addAction(m_large);
  addAction(m_save);
  setContextMenuPolicy(Qt::ActionsContextMenu);
  m_plot->setContextMenuPolicy(Qt::NoContextMenu);  // the card's menu serves the plot too
  m_plot->setMinimumSize(kMinimumWidth, kMinimumHeight);
  m_plot->installEventFilter(this);

  auto* menu = new QMenu(m_button);
  menu->addActions(actions());
  m_button->setMenu(menu);
  m_button->setPopupMode(QToolButton::InstantPopup);
  m_button->setText(QStringLiteral("⋯"));
  m_button->setAutoRaise(true);
  m_button->setAccessibleName(tr("Figure actions"));
  m_button->setToolTip(tr("Open the figure large or save it as PNG, PDF or SVG"));
  // the button over the plot's top-right corner, where the title leaves room
  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_plot, 0, 0);
  layout->addWidget(m_button, 0, 0, Qt::AlignTop | Qt::AlignRight);
}

void FigureCard::setFigure(Draw draw, const QString& fileStem) {
  m_draw = std::move(draw);
  m_stem = fileStem;
  redraw();
}

void FigureCard::redraw() {
  if (!m_draw) {  // no figure (yet): an empty plot, nothing to open or save
    m_plot->clearPlottables();
    m_plot->clearItems();
    m_plot->replot();
    m_button->setEnabled(false);
    return;
  }
  m_draw(*m_plot);
  setAccessibleName(titleOf(*m_plot));
  setToolTip(fullTexts(*m_plot));
  m_button->setEnabled(true);
}

bool FigureCard::eventFilter(QObject* watched, QEvent* event) {
  if (watched == m_plot && event->type() == QEvent::Resize) redraw();
  return QWidget::eventFilter(watched, event);
}

void FigureCard::openLarge() {
  if (!m_draw) return;
  auto* dialog = new QDialog(this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowTitle(titleOf(*m_plot));
  dialog->setSizeGripEnabled(true);
  auto* layout = new QVBoxLayout(dialog);
  auto* large = new FigureCard(dialog, false);
  large->setFigure(m_draw, m_stem);
  layout->addWidget(large);
  dialog->resize(kLargeWidth, kLargeHeight);
  dialog->show();
}

bool FigureCard::saveAs(const QString& path) {
  m_error.clear();
  if (!m_draw) {
    m_error = tr("There is no figure to save.");
    return false;
  }
  try {
    QCustomPlot page;  // drawn at the report's size, whatever the card's
    page.resize(kFigureWidth, kFigureHeight);
    m_draw(page);
    saveFigure(page, path.toStdString());
    return true;
  } catch (const std::exception& e) {
    m_error = QString::fromStdString(e.what());
    return false;
  }
}

void FigureCard::chooseFile() {
  const QString png = tr("PNG image (*.png)"), pdf = tr("PDF document (*.pdf)"),
                svg = tr("SVG drawing (*.svg)");
  QString filter = png;
  const QString stem = m_stem.isEmpty() ? QStringLiteral("figure") : m_stem;
  QString path = QFileDialog::getSaveFileName(this, tr("Save figure"), stem + ".png",
                                              png + ";;" + pdf + ";;" + svg, &filter);
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty())
    path += filter == pdf ? ".pdf" : filter == svg ? ".svg" : ".png";
  if (!saveAs(path)) QMessageBox::warning(this, tr("Figure not saved"), m_error);
}

}  // namespace acrl::ui

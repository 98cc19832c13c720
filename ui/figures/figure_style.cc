#include "ui/figures/figure_style.h"

#include <qcustomplot.h>

#include <array>

#include "ui/plot_style/axis_style.h"

namespace acrl::ui::figure_style {
namespace {

const QColor kAxisColour(110, 110, 110);
const QColor kGridColour(228, 228, 228);

// Tableau 10, then hues spaced by the golden angle for studies with more participants.
const std::array<QColor, 10> kParticipantPalette = {
    QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),   QColor(214, 39, 40),
    QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194), QColor(127, 127, 127),
    QColor(188, 189, 34),  QColor(23, 190, 207)};

}  // namespace

QFont font(double pointSize, bool bold) {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setStyleHint(QFont::SansSerif);
  f.setPointSizeF(pointSize);
  f.setBold(bold);
  return f;
}

QColor conditionColour(const std::string& code) {
  if (code == "C") return QColor(0, 114, 178);
  if (code == "CF") return QColor(213, 94, 0);
  if (code == "F") return QColor(0, 158, 115);
  if (code == "simCF") return QColor(204, 121, 167);
  if (code == "simC") return QColor(86, 86, 86);
  return QColor(150, 150, 150);
}

QColor participantColour(int index) {
  if (index < 0) return QColor(150, 150, 150);
  if (index < static_cast<int>(kParticipantPalette.size()))
    return kParticipantPalette[static_cast<std::size_t>(index)];
  return QColor::fromHsv((index * 137) % 360, 190, 200);
}

QCPAxisRect* setUpPlot(QCustomPlot& plot, const QString& title) {
  plot.clearPlottables();
  plot.clearItems();
  plot.plotLayout()->clear();
  plot.setBackground(Qt::white);
  plot.setAutoAddPlottableToLegend(false);  // each figure fills its own legend
  plot.plotLayout()->setMargins(QMargins(6, 4, 10, 6));
  plot.plotLayout()->addElement(0, 0, new QCPTextElement(&plot, title, font(kTitlePt, true)));
  auto* rect = new QCPAxisRect(&plot);
  plot.plotLayout()->addElement(1, 0, rect);
  plot.plotLayout()->setRowStretchFactor(0, 0.01);
  return rect;
}

void styleAxis(QCPAxis* axis, const QString& label) {
  AxisStyle style;
  style.tickFont = font(kTickPt);
  style.labelFont = font(kLabelPt);
  style.axisColour = kAxisColour;
  style.gridColour = style.zeroLineColour = kGridColour;
  style.tickLengthPx = 5;
  ui::styleAxis(axis, style);
  axis->setLabel(label);
}

QCPGraph* addLine(QCPAxisRect* rect, const QString& name, const QColor& colour, double widthPx,
                  Qt::PenStyle style) {
  QCPGraph* graph =
      rect->parentPlot()->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  graph->setName(name);
  QPen pen(colour, widthPx, style);
  pen.setCapStyle(Qt::FlatCap);
  graph->setPen(pen);
  return graph;
}

namespace {

QCPLegend* styledLegend() {
  auto* legend = new QCPLegend;
  legend->setFont(font(kTickPt));
  legend->setBrush(QColor(255, 255, 255, 220));
  legend->setBorderPen(QPen(kGridColour));
  legend->setIconSize(22, 10);
  legend->setMargins(QMargins(5, 3, 5, 3));
  legend->setRowSpacing(0);
  return legend;
}

}  // namespace

QCPLegend* addInsetLegend(QCPAxisRect* rect, Qt::Alignment corner) {
  QCPLegend* legend = styledLegend();
  rect->insetLayout()->addElement(legend, corner);
  legend->setLayer(QStringLiteral("legend"));
  return legend;
}

QCPLegend* addSideLegend(QCustomPlot& plot) {
  // the legend on top of an empty stretch, so that its entries stay together
  auto* side = new QCPLayoutGrid;
  plot.plotLayout()->addElement(1, 1, side);
  plot.plotLayout()->setColumnStretchFactor(1, 0.001);
  QCPLegend* legend = styledLegend();
  side->addElement(0, 0, legend);
  side->addElement(1, 0, new QCPLayoutElement(&plot));
  side->setRowStretchFactor(0, 0.001);
  side->setRowSpacing(0);
  legend->setLayer(QStringLiteral("legend"));
  return legend;
}

}  // namespace acrl::ui::figure_style

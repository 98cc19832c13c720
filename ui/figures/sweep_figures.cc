#include "ui/figures/sweep_figures.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

#include "core/analysis/study_data.h"
#include "ui/figures/figure_style.h"

namespace acrl::ui {
namespace {

namespace style = figure_style;

QStringList labels(const std::vector<std::string>& values) {
  QStringList out;
  for (const std::string& v : values) out << QString::fromStdString(v);
  return out;
}

QColor translucent(QColor colour, int alpha) {
  colour.setAlpha(alpha);
  return colour;
}

QString conditionName(const std::string& code) {
  return QString::fromStdString(analysis::conditionLabel(code));
}

}  // namespace

void SweepFigures::maeAgainstKey(QCustomPlot& plot, const std::vector<SweepCurve>& curves) {
  const QString key = curves.empty() ? QString() : QString::fromStdString(curves.front().key);
  QCPAxisRect* rect = style::setUpPlot(plot, tr("MAE against %1").arg(key));
  style::styleAxis(rect->axis(QCPAxis::atBottom), key);
  style::styleAxis(rect->axis(QCPAxis::atLeft), tr("MAE (rad), median and IQR over runs"));
  QCPLegend* legend = style::legendOf(plot);
  double top = 0.0;
  std::size_t count = 0;
  for (const SweepCurve& c : curves) {
    const QColor colour = style::conditionColour(c.condition);
    QVector<double> x, median, low, high;
    for (std::size_t i = 0; i < c.values.size(); ++i) {
      if (std::isnan(c.median[i])) continue;
      x << static_cast<double>(i + 1);
      median << c.median[i];
      low << c.q1[i];
      high << c.q3[i];
      top = std::max(top, c.q3[i]);
    }
    QCPGraph* bandLow = style::addLine(rect, QString(), translucent(colour, 0), 0.0);
    QCPGraph* bandHigh = style::addLine(rect, QString(), translucent(colour, 0), 0.0);
    bandLow->setData(x, low, true);
    bandHigh->setData(x, high, true);
    bandHigh->setBrush(translucent(colour, 45));
    bandHigh->setChannelFillGraph(bandLow);
    QCPGraph* line = style::addLine(rect, conditionName(c.condition), colour, 2.0);
    line->setData(x, median, true);
    line->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, colour, colour, 6));
    legend->addItem(new QCPPlottableLegendItem(legend, line));
    count = std::max(count, c.values.size());
  }
  if (!curves.empty())
    style::setCategoryTicks(rect->axis(QCPAxis::atBottom), labels(curves.front().values));
  rect->axis(QCPAxis::atBottom)->setRange(0.5, static_cast<double>(count) + 0.5);
  rect->axis(QCPAxis::atLeft)->setRange(0.0, top > 0 ? top * 1.15 : 1.0);
  style::finish(plot);
}

void SweepFigures::heatMap(QCustomPlot& plot, const SweepHeatMap& data) {
  QCPAxisRect* rect =
      style::setUpPlot(plot, tr("Median MAE (rad), %1").arg(conditionName(data.condition)));
  QCPAxis* xAxis = rect->axis(QCPAxis::atBottom);
  QCPAxis* yAxis = rect->axis(QCPAxis::atLeft);
  style::styleAxis(xAxis, QString::fromStdString(data.keyX));
  style::styleAxis(yAxis, QString::fromStdString(data.keyY));
  xAxis->grid()->setVisible(false);
  yAxis->grid()->setVisible(false);
  const int nx = static_cast<int>(data.xValues.size()), ny = static_cast<int>(data.yValues.size());
  double low = INFINITY, high = -INFINITY;
  for (const std::vector<double>& column : data.median)
    for (double v : column)
      if (!std::isnan(v)) low = std::min(low, v), high = std::max(high, v);
  auto* map = new QCPColorMap(xAxis, yAxis);
  map->data()->setSize(nx, ny);
  map->data()->setRange(QCPRange(1, std::max(nx, 2)), QCPRange(1, std::max(ny, 2)));
  QCPColorGradient gradient;
  gradient.setColorStopAt(0.0, QColor(255, 247, 236));
  gradient.setColorStopAt(1.0, QColor(179, 0, 0));
  gradient.setNanHandling(QCPColorGradient::nhTransparent);
  map->setGradient(gradient);
  map->setInterpolate(false);
  const QFont cellFont = style::font(plot, style::kTickPt);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double v = data.median[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
      map->data()->setCell(i, j, v);
      if (std::isnan(v)) continue;
      auto* text = new QCPItemText(&plot);
      text->setClipAxisRect(rect);
      text->position->setAxes(xAxis, yAxis);
      text->position->setCoords(i + 1, j + 1);
      text->setFont(cellFont);
      const double shade = high > low ? (v - low) / (high - low) : 0.0;
      text->setColor(shade > 0.6 ? Qt::white : Qt::black);
      text->setText(QString::number(v, 'g', 3));
    }
  map->setDataRange(QCPRange(low, high > low ? high : low + 1e-9));
  style::setCategoryTicks(xAxis, labels(data.xValues));
  style::setCategoryTicks(yAxis, labels(data.yValues));
  xAxis->setRange(0.5, nx + 0.5);
  yAxis->setRange(0.5, ny + 0.5);
  style::finish(plot);
}

}  // namespace acrl::ui

#include "ui/figures/power_figure.h"

#include <qcustomplot.h>

#include <algorithm>

#include "ui/figures/figure_style.h"

namespace acrl::ui {
namespace {

namespace style = figure_style;

// the power a study is conventionally planned for (Cohen 1988)
constexpr double kTargetPower = 0.8;

QString conditionName(const std::string& code) {
  return code == "CF" ? QStringLiteral("C+F") : QString::fromStdString(code);
}

QString measureName(power::PowerMeasure measure) {
  switch (measure) {
    case power::PowerMeasure::kMae:
      return PowerFigure::tr("MAE");
    case power::PowerMeasure::kEmgError:
      return PowerFigure::tr("EMG error");
    case power::PowerMeasure::kFeedbackCount:
      return PowerFigure::tr("feedback count");
    case power::PowerMeasure::kRewards:
      return PowerFigure::tr("rewards");
  }
  return QString();
}

void addToLegend(QCPLegend* legend, QCPAbstractPlottable* plottable) {
  legend->addItem(new QCPPlottableLegendItem(legend, plottable));
}

}  // namespace

QString PowerFigure::title(const power::PowerDesign& design) {
  const QString test = design.test == power::PowerTest::kFriedman
                           ? tr("Friedman C, C+F, F")
                           : tr("Wilcoxon %1 vs %2")
                                 .arg(conditionName(design.pair[0]), conditionName(design.pair[1]));
  QString t =
      tr("Power of %1 on %2, α = %3").arg(test, measureName(design.measure)).arg(design.alpha);
  return design.null ? tr("%1 (null check)").arg(t) : t;
}

void PowerFigure::draw(QCustomPlot& plot, const power::PowerDesign& design,
                       const std::vector<power::PowerPoint>& points) {
  QCPAxisRect* rect = style::setUpPlot(plot, title(design));
  style::styleAxis(rect->axis(QCPAxis::atBottom), tr("participants"));
  style::styleAxis(rect->axis(QCPAxis::atLeft), tr("power (fraction of studies that reject)"));
  QCPLegend* legend = style::legendOf(plot);
  const QColor colour = style::conditionColour(design.pair[0]);
  QVector<double> x, power, low, high;
  for (const power::PowerPoint& p : points) {
    x.push_back(p.participants);
    power.push_back(p.power);
    low.push_back(p.wilsonLow);
    high.push_back(p.wilsonHigh);
  }
  // the band in a grey of its own, so that its legend entry reads apart from the curve's
  QColor clear(170, 170, 170, 0), fill(170, 170, 170, 110);
  QCPGraph* bandLow = style::addLine(rect, QString(), clear, 0.0);
  QCPGraph* bandHigh = style::addLine(rect, tr("95 % Wilson interval"), clear, 0.0);
  bandLow->setData(x, low, true);
  bandHigh->setData(x, high, true);
  bandHigh->setBrush(fill);
  bandHigh->setChannelFillGraph(bandLow);
  QCPGraph* curve = style::addLine(rect, tr("power"), colour, 2.0);
  curve->setData(x, power, true);
  curve->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, colour, colour, 6));
  addToLegend(legend, curve);
  addToLegend(legend, bandHigh);

  const double left = x.isEmpty() ? 0.0 : x.front() - 1.0;
  const double right = x.isEmpty() ? 1.0 : x.back() + 1.0;
  QCPGraph* target =
      style::addLine(rect, tr("power %1").arg(kTargetPower), Qt::black, 1.5, Qt::DashLine);
  target->setData({left, right}, {kTargetPower, kTargetPower}, true);
  addToLegend(legend, target);
  QCPGraph* alpha =
      style::addLine(rect, tr("α = %1").arg(design.alpha), Qt::darkGray, 1.0, Qt::DotLine);
  alpha->setData({left, right}, {design.alpha, design.alpha}, true);
  addToLegend(legend, alpha);
  rect->axis(QCPAxis::atBottom)->setRange(left, right);
  rect->axis(QCPAxis::atLeft)->setRange(0.0, 1.05);
  style::finish(plot);
}

}  // namespace acrl::ui

// The sweep's figures read at the report's size: the layout check finds no cut, elided or
// overlapping text, no legend over the data and no two legend entries of one colour.
#include <qcustomplot.h>

#include <gtest/gtest.h>
#include <QApplication>

#include <cmath>

#include "ui/figures/figure_export.h"
#include "ui/figures/figure_layout.h"
#include "ui/figures/sweep_figures.h"

namespace acrl {
namespace {

QApplication& application() {
  static int argc = 1;
  static char name[] = "test_sweep_figures";
  static char* argv[] = {name, nullptr};
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  static QApplication app(argc, argv);
  return app;
}

std::string problemsOf(QCustomPlot& plot) {
  return ui::figureLayoutProblems(plot).join("\n").toStdString();
}

TEST(SweepFigures, MaeAgainstAKeyReadsWithBothConditions) {
  application();
  QCustomPlot plot;
  plot.resize(ui::kFigureWidth, ui::kFigureHeight);
  std::vector<SweepCurve> curves;
  for (const char* condition : {"simC", "simCF"}) {
    SweepCurve c;
    c.key = "thresholdRad";
    c.condition = condition;
    c.values = {"0.03", "0.05", "0.08", "0.1", "0.12"};
    c.median = {0.09, 0.086, 0.082, 0.081, 0.08};
    c.q1 = {0.085, 0.082, 0.078, 0.077, 0.076};
    c.q3 = {0.097, 0.09, 0.089, 0.086, 0.087};
    c.n = {50, 50, 50, 50, 50};
    curves.push_back(c);
  }
  ui::SweepFigures::maeAgainstKey(plot, curves);
  EXPECT_EQ(problemsOf(plot), "");
  EXPECT_EQ(plot.graphCount(), 6);  // band edges and median of each condition
}

TEST(SweepFigures, AHeatMapReadsWithAnEmptyCell) {
  application();
  QCustomPlot plot;
  plot.resize(ui::kFigureWidth, ui::kFigureHeight);
  SweepHeatMap h;
  h.keyX = "thresholdRad";
  h.keyY = "smear";
  h.condition = "simCF";
  h.xValues = {"0.03", "0.05", "0.08", "0.1", "0.12"};
  h.yValues = {"0.01", "0.1", "0.5", "0.9"};
  for (std::size_t x = 0; x < h.xValues.size(); ++x) {
    std::vector<double> column;
    for (std::size_t y = 0; y < h.yValues.size(); ++y) column.push_back(0.08 + 0.002 * (x + y));
    h.median.push_back(column);
  }
  h.median[2][1] = std::nan("");  // no complete run there
  ui::SweepFigures::heatMap(plot, h);
  EXPECT_EQ(problemsOf(plot), "");
  EXPECT_EQ(plot.itemCount(), 19);  // a value in each cell but the empty one
}

}  // namespace
}  // namespace acrl

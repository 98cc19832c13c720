#include "app/cli/power_output.h"

#include <cstdio>
#include <sstream>

#include <qcustomplot.h>

#include "ui/figures/figure_export.h"
#include "ui/figures/figure_layout.h"
#include "ui/figures/power_figure.h"

namespace acrl::cli {
namespace {

// settings.txt: what the analysis ran, to read beside power.csv and to run it again
std::string settingsText(const PowerRequest& o) {
  const power::PowerDesign& d = o.design;
  std::string list;
  for (int n : o.participants) list += (list.empty() ? "" : ",") + std::to_string(n);
  std::ostringstream s;
  s << "population=" << d.population.name << "\nparticipants=" << list
    << "\nreplications=" << o.replications << "\nmeasure=" << power::powerMeasureKey(d.measure)
    << "\ntest=" << power::powerTestKey(d.test) << "\n";
  if (d.test == power::PowerTest::kWilcoxon) s << "pair=" << d.pair[0] << "," << d.pair[1] << "\n";
  s << "alpha=" << d.alpha << "\nnull=" << (d.null ? "yes" : "no") << "\nseed=" << o.seed
    << "\n\n# run parameters\n"
    << d.params.toKeyValue();
  return s.str();
}

}  // namespace

void writePowerResults(const PowerRequest& request, const power::PowerAnalysis& analysis,
                       const OutputFolder& out, const std::string& command) {
  out.writeFile("power.csv", power::powerCsv(analysis.points));
  out.writeFile("replications.csv", power::replicationsCsv(analysis.replications));
  out.writeFile("settings.txt", settingsText(request));
  QCustomPlot plot;
  plot.resize(ui::kFigureWidth, ui::kFigureHeight);
  ui::PowerFigure::draw(plot, request.design, analysis.points);
  for (const QString& problem : ui::figureLayoutProblems(plot))
    std::fprintf(stderr, "acrl-cli %s: figure: %s\n", command.c_str(),
                 problem.toStdString().c_str());
  ui::savePng(plot, out.dir() / "power_curve.png");
  ui::savePdf(plot, out.dir() / "power_curve.pdf");
}

void printPowerSummary(const power::PowerAnalysis& analysis) {
  for (const power::PowerPoint& p : analysis.points)
    std::printf("n = %3d: power %.3f [%.3f, %.3f] (%d of %d)\n", p.participants, p.power,
                p.wilsonLow, p.wilsonHigh, p.rejections, p.replications);
  const int enough = power::participantsForPower(analysis.points, 0.8);
  std::printf("power 0.8 %s\n", enough ? ("reached at n = " + std::to_string(enough)).c_str()
                                       : "reached at none of these sizes");
}

}  // namespace acrl::cli

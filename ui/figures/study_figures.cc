#include "ui/figures/study_figures.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

#include "core/analysis/study_data.h"
#include "ui/figures/figure_style.h"

namespace acrl::ui {
namespace {

namespace style = figure_style;
using analysis::ConditionBox;

QString label(const std::string& code) {
  return QString::fromStdString(analysis::conditionLabel(code));
}

QVector<double> toVector(const std::vector<double>& values) {
  return QVector<double>(values.begin(), values.end());
}

QVector<double> positions(std::size_t n, double first = 0.0, double step = 1.0) {
  QVector<double> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(first + step * static_cast<double>(i));
  return out;
}

QColor translucent(QColor colour, int alpha) {
  colour.setAlpha(alpha);
  return colour;
}

void addToLegend(QCPLegend* legend, QCPAbstractPlottable* plottable) {
  legend->addItem(new QCPPlottableLegendItem(legend, plottable));
}

// Scatter points only, no line.
QCPGraph* addPoints(QCPAxisRect* rect, const QString& name, const QColor& colour,
                    QCPScatterStyle::ScatterShape shape, double size) {
  QCPGraph* graph = style::addLine(rect, name, colour, 1.0);
  graph->setLineStyle(QCPGraph::lsNone);
  graph->setScatterStyle(QCPScatterStyle(shape, colour.darker(120), colour, size));
  return graph;
}

// Each participant's entry, or one for all of them where there are too many to list.
void addParticipantEntries(QCPLegend* legend, const QVector<QCPGraph*>& graphs) {
  if (graphs.size() <= style::kMaxParticipantEntries) {
    for (QCPGraph* g : graphs) addToLegend(legend, g);
    return;
  }
  // an empty graph drawn like the first participant's, to stand for them all
  QCPGraph* all = style::addLine(
      graphs.front()->keyAxis()->axisRect(),
      StudyFigures::tr("%n participants, a colour each", "", static_cast<int>(graphs.size())),
      graphs.front()->pen().color(), graphs.front()->pen().widthF());
  all->setScatterStyle(graphs.front()->scatterStyle());
  addToLegend(legend, all);
}

}  // namespace

void StudyFigures::maeOverTime(QCustomPlot& plot, const analysis::MaeOverTime& data) {
  QCPAxisRect* rect = style::setUpPlot(plot, tr("MAE over time"));
  style::styleAxis(rect->axis(QCPAxis::atBottom),
                   tr("window (%1 steps each)").arg(data.windowSteps));
  style::styleAxis(rect->axis(QCPAxis::atLeft), tr("MAE per window (rad), mean ± SD"));
  QCPLegend* legend = style::legendOf(plot);
  std::size_t windows = 0;
  double top = data.thresholdRad;
  for (const analysis::MaeSeries& s : data.series) {
    const QColor colour = style::conditionColour(s.condition);
    const QVector<double> x = positions(s.mean.size(), 1.0);
    QVector<double> low, high;
    for (std::size_t w = 0; w < s.mean.size(); ++w) {
      low.push_back(s.mean[w] - s.sd[w]);
      high.push_back(s.mean[w] + s.sd[w]);
      top = std::max(top, high.back());
    }
    QCPGraph* bandLow = style::addLine(rect, QString(), translucent(colour, 0), 0.0);
    QCPGraph* bandHigh = style::addLine(rect, QString(), translucent(colour, 0), 0.0);
    bandLow->setData(x, low, true);
    bandHigh->setData(x, high, true);
    bandHigh->setBrush(translucent(colour, 45));
    bandHigh->setChannelFillGraph(bandLow);
    QCPGraph* mean = style::addLine(rect, label(s.condition), colour, 2.0);
    mean->setData(x, toVector(s.mean), true);
    mean->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, colour, colour, 5));
    addToLegend(legend, mean);
    windows = std::max(windows, s.mean.size());
  }
  const double right = static_cast<double>(std::max<std::size_t>(windows, 1)) + 0.5;
  QCPGraph* threshold = style::addLine(rect, tr("threshold %1 rad").arg(data.thresholdRad),
                                       Qt::black, 1.5, Qt::DashLine);
  threshold->setData({0.5, right}, {data.thresholdRad, data.thresholdRad}, true);
  addToLegend(legend, threshold);
  QSharedPointer<QCPAxisTickerFixed> whole(new QCPAxisTickerFixed);
  whole->setTickStep(1.0);
  whole->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
  rect->axis(QCPAxis::atBottom)->setTicker(whole);
  rect->axis(QCPAxis::atBottom)->setRange(0.5, right);
  rect->axis(QCPAxis::atLeft)->setRange(0.0, top * 1.1);
  style::finish(plot);
}

void StudyFigures::emgWindow(QCustomPlot& plot, const analysis::EmgWindow& data) {
  QCPAxisRect* rect = style::setUpPlot(plot, tr("EMG over one window"));
  style::styleAxis(rect->axis(QCPAxis::atBottom), tr("position k in the window (steps)"));
  style::styleAxis(rect->axis(QCPAxis::atLeft), tr("EMG (0–1), mean over the run's windows"));
  QCPLegend* legend = style::legendOf(plot);
  QVector<QCPGraph*> curves;
  const bool manyCurves = data.curves.size() > 8;
  for (std::size_t i = 0; i < data.curves.size(); ++i) {
    const analysis::EmgCurve& c = data.curves[i];
    // simulated curves (no participant) take the palette by their place, so none share one
    const int index = c.participant >= 0 ? c.participant : static_cast<int>(i);
    // many curves: hairlines, which the raster engine draws several times faster than wider
    // antialiased ones (100 participants: a frame, instead of a third of a second)
    QCPGraph* g = style::addLine(rect, QString::fromStdString(c.label),
                                 style::participantColour(index), manyCurves ? 1.0 : 1.5);
    g->setData(positions(c.emg.size()), toVector(c.emg), true);
    curves.push_back(g);
  }
  addParticipantEntries(legend, curves);
  QCPGraph* ideal = style::addLine(rect, tr("ideal EMG"), Qt::black, 2.5, Qt::DashLine);
  ideal->setData(positions(data.ideal.size()), toVector(data.ideal), true);
  addToLegend(legend, ideal);
  rect->axis(QCPAxis::atBottom)->setRange(0.0, static_cast<double>(data.ideal.size()));
  rect->axis(QCPAxis::atLeft)->setRange(-0.05, 1.1);
  style::finish(plot);
}

void StudyFigures::feedbackTiming(QCustomPlot& plot, const analysis::FeedbackTiming& data) {
  QCPAxisRect* rect = style::setUpPlot(plot, tr("Feedback timing over the window"));
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  QCPAxis* angle = rect->axis(QCPAxis::atRight);
  angle->setVisible(true);
  style::styleAxis(x, tr("position k in the window (steps)"));
  style::styleAxis(y, tr("presses per run per %1-step bin").arg(data.binSteps));
  style::styleAxis(angle, tr("target angle (rad)"));
  angle->grid()->setVisible(false);
  QCPLegend* legend = style::legendOf(plot);
  double top = 1.0;

  if (!data.exampleCounts.empty()) {
    auto* bars = new QCPBars(x, y);
    bars->setName(tr("example: %1 %2, %3 presses")
                      .arg(label(data.exampleCondition), QString::fromStdString(data.exampleLabel))
                      .arg(data.exampleTotal));
    const QColor colour = style::kExampleColour;
    bars->setPen(QPen(colour.darker(130)));
    bars->setBrush(translucent(colour, 110));
    bars->setWidth(data.binSteps * 0.9);
    QVector<double> counts;
    for (int c : data.exampleCounts) counts.push_back(c);
    bars->setData(positions(counts.size(), data.binSteps / 2.0, data.binSteps), counts, true);
    addToLegend(legend, bars);
    top = std::max(top, *std::max_element(counts.begin(), counts.end()));
  }
  for (const analysis::TimingSeries& s : data.series) {
    QVector<double> perRun;
    for (int c : s.counts) perRun.push_back(s.runs ? static_cast<double>(c) / s.runs : 0.0);
    // a step curve over the bins, closed at the window's end
    QVector<double> keys = positions(perRun.size(), 0.0, data.binSteps);
    keys.push_back(data.windowSteps);
    perRun.push_back(perRun.isEmpty() ? 0.0 : perRun.back());
    QCPGraph* g = style::addLine(rect, tr("%1, all %2 runs").arg(label(s.condition)).arg(s.runs),
                                 style::conditionColour(s.condition), 2.0);
    g->setLineStyle(QCPGraph::lsStepLeft);
    g->setData(keys, perRun, true);
    addToLegend(legend, g);
    top = std::max(top, *std::max_element(perRun.begin(), perRun.end()));
  }
  QCPGraph* target = plot.addGraph(x, angle);
  target->setName(tr("target angle"));
  target->setPen(QPen(QColor(60, 60, 60), 1.5, Qt::DashLine));
  target->setData(positions(data.targetRad.size()), toVector(data.targetRad), true);
  addToLegend(legend, target);

  x->setRange(0.0, data.windowSteps);
  y->setRange(0.0, top * 1.08);
  angle->setRange(0.0, 1.6);
  style::finish(plot);
}

void StudyFigures::maeByCondition(QCustomPlot& plot, const analysis::MeasureByCondition& data) {
  boxFigure(plot, data, tr("MAE over the last %1 steps of a run").arg(data.maeTailSteps),
            tr("MAE (rad)"));
}

void StudyFigures::emgErrorByCondition(QCustomPlot& plot,
                                       const analysis::MeasureByCondition& data) {
  boxFigure(plot, data, tr("EMG error by condition"), tr("EMG error, mean |EMG − ideal| (0–1)"));
}

void StudyFigures::feedbackCountByCondition(QCustomPlot& plot,
                                            const analysis::MeasureByCondition& data) {
  boxFigure(plot, data, tr("Feedback count by condition"), tr("presses per run"));
}

void StudyFigures::boxFigure(QCustomPlot& plot, const analysis::MeasureByCondition& data,
                             const QString& title, const QString& yLabel) {
  QCPAxisRect* rect = style::setUpPlot(plot, title);
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  style::styleAxis(x, tr("condition"));
  style::styleAxis(y, yLabel);
  x->grid()->setVisible(false);
  QStringList categories;
  for (const ConditionBox& c : data.conditions) categories << label(c.condition);
  style::setCategoryTicks(x, categories);
  QCPLegend* legend = style::legendOf(plot);

  double low = 0.0, high = 0.0;
  bool first = true;
  const auto extend = [&](double v) {
    low = first ? v : std::min(low, v);
    high = first ? v : std::max(high, v);
    first = false;
  };
  auto* boxes = new QCPStatisticalBox(x, y);
  boxes->setName(tr("median, quartiles, 1.5 IQR"));
  boxes->setWidth(0.5);
  boxes->setWhiskerWidth(0.25);
  boxes->setPen(QPen(QColor(70, 70, 70), 1.5));
  boxes->setMedianPen(QPen(Qt::black, 2.5));
  boxes->setBrush(QColor(235, 235, 235));
  boxes->setOutlierStyle(QCPScatterStyle(QCPScatterStyle::ssCross, QColor(70, 70, 70), 7));
  addToLegend(legend, boxes);

  // per participant: key of each human condition and the value there, for the joining lines
  std::vector<QVector<double>> keys(data.participants.size()), values(data.participants.size());
  QVector<double> simKeys, simValues;
  for (std::size_t i = 0; i < data.conditions.size(); ++i) {
    const ConditionBox& c = data.conditions[i];
    const double key = static_cast<double>(i + 1);
    const analysis::BoxStats& b = c.box;
    boxes->addData(key, b.lowerWhisker, b.q1, b.median, b.q3, b.upperWhisker, toVector(b.outliers));
    for (double v : {b.lowerWhisker, b.upperWhisker}) extend(v);
    for (std::size_t j = 0; j < c.points.size(); ++j) {
      const analysis::BoxPoint& p = c.points[j];
      extend(p.value);
      if (p.participant >= 0 && p.participant < static_cast<int>(keys.size())) {
        keys[static_cast<std::size_t>(p.participant)].push_back(key);
        values[static_cast<std::size_t>(p.participant)].push_back(p.value);
        continue;
      }
      // simulated runs: spread sideways by a fixed low-discrepancy jitter
      const double jitter = std::fmod(0.618034 * static_cast<double>(j), 1.0) - 0.5;
      simKeys.push_back(key + 0.32 * jitter);
      simValues.push_back(p.value);
    }
  }
  QVector<QCPGraph*> lines;
  const double dot = 8.0 * style::textScale(plot);
  for (std::size_t p = 0; p < data.participants.size(); ++p) {
    if (keys[p].isEmpty()) continue;
    const QColor colour = style::participantColour(static_cast<int>(p));
    QCPGraph* g = style::addLine(rect, QString::fromStdString(data.participants[p]), colour, 1.5);
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, colour.darker(115), colour, dot));
    g->setData(keys[p], values[p], true);
    lines.push_back(g);
  }
  addParticipantEntries(legend, lines);
  if (!simKeys.isEmpty()) {
    QCPGraph* sim = addPoints(rect, tr("simulated run"), QColor(120, 120, 120, 170),
                              QCPScatterStyle::ssDisc, 5);
    sim->setData(simKeys, simValues, false);
    addToLegend(legend, sim);
  }
  x->setRange(0.4, static_cast<double>(data.conditions.size()) + 0.6);
  const double margin = std::max(1e-3, 0.08 * (high - low));
  y->setRange(std::min(0.0, low - margin), high + margin);
  style::finish(plot);
}

}  // namespace acrl::ui

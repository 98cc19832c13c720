#include "ui/figures/study_figures.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <tuple>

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
  const bool simulated = std::any_of(data.bands.begin(), data.bands.end(), [](const auto& b) {
    return !analysis::isHumanCondition(b.condition);
  });
  style::styleAxis(rect->axis(QCPAxis::atBottom), tr("position k in the window (steps)"));
  style::styleAxis(rect->axis(QCPAxis::atLeft),
                   simulated ? tr("EMG (0–1), median and IQR over runs")
                             : tr("EMG (0–1), median and IQR over participants"));
  QCPLegend* legend = style::legendOf(plot);
  for (const analysis::EmgBand& b : data.bands) {
    const QColor colour = style::conditionColour(b.condition);
    const QVector<double> x = positions(b.median.size());
    QCPGraph* low = style::addLine(rect, QString(), translucent(colour, 0), 0.0);
    QCPGraph* high = style::addLine(rect, QString(), translucent(colour, 0), 0.0);
    low->setData(x, toVector(b.q1), true);
    high->setData(x, toVector(b.q3), true);
    high->setBrush(translucent(colour, 50));
    high->setChannelFillGraph(low);
    QCPGraph* median =
        style::addLine(rect,
                       simulated ? tr("%1, %n runs", "", b.curves).arg(label(b.condition))
                                 : tr("%1, %n participants", "", b.curves).arg(label(b.condition)),
                       colour, 2.0);
    median->setData(x, toVector(b.median), true);
    addToLegend(legend, median);
  }
  QCPGraph* ideal = style::addLine(rect, tr("ideal EMG"), Qt::black, 2.0, Qt::DashLine);
  ideal->setData(positions(data.ideal.size()), toVector(data.ideal), true);
  addToLegend(legend, ideal);
  rect->axis(QCPAxis::atBottom)->setRange(0.0, static_cast<double>(data.ideal.size()));
  rect->axis(QCPAxis::atLeft)->setRange(-0.05, 1.1);
  style::finish(plot);
}

void StudyFigures::feedbackTiming(QCustomPlot& plot, const analysis::FeedbackTiming& data) {
  const QString who = QString::fromStdString(data.exampleLabel);
  QCPAxisRect* rect =
      style::setUpPlot(plot, data.exampleCondition.empty()
                                 ? tr("Feedback timing over the window")
                                 : tr("Feedback timing: window %1 of %2 of the %3 run of %4")
                                       .arg(data.exampleWindow)
                                       .arg(data.exampleWindows)
                                       .arg(label(data.exampleCondition), who));
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  QCPAxis* angle = rect->axis(QCPAxis::atRight);
  angle->setVisible(true);
  style::styleAxis(x, tr("position k in the window (steps)"));
  style::styleAxis(y, tr("presses per %1-step bin in a window").arg(data.binSteps));
  style::styleAxis(angle, tr("target angle (rad)"));
  angle->grid()->setVisible(false);
  QCPLegend* legend = style::legendOf(plot);
  double top = 1.0;

  if (!data.exampleCondition.empty()) {
    // the one window: rewards below, punishments stacked on them
    const QVector<double> keys =
        positions(data.exampleRewardCounts.size(), data.binSteps / 2.0, data.binSteps);
    QVector<double> rewards, punishments;
    for (std::size_t i = 0; i < data.exampleRewardCounts.size(); ++i) {
      rewards.push_back(data.exampleRewardCounts[i]);
      punishments.push_back(data.examplePunishCounts[i]);
      top = std::max(top, rewards.back() + punishments.back());
    }
    QCPBars* below = nullptr;
    for (const auto& [name, colour, counts] :
         {std::tuple{tr("rewards in this window: %1").arg(data.exampleRewards),
                     style::kRewardColour, &rewards},
          std::tuple{tr("punishments: %1").arg(data.examplePunishments), style::kPunishColour,
                     &punishments}}) {
      auto* bars = new QCPBars(x, y);
      bars->setName(name);
      bars->setPen(QPen(colour.darker(130)));
      bars->setBrush(translucent(colour, 170));
      bars->setWidth(data.binSteps * 0.9);
      bars->setData(keys, *counts, true);
      if (below) bars->moveAbove(below);
      below = bars;
      addToLegend(legend, bars);
    }
  }
  for (const analysis::TimingSeries& s : data.series) {
    QVector<double> perWindow;
    for (int c : s.counts) perWindow.push_back(s.windows > 0 ? c / s.windows : 0.0);
    // a step curve over the bins, closed at the window's end
    QVector<double> keys = positions(perWindow.size(), 0.0, data.binSteps);
    keys.push_back(data.windowSteps);
    perWindow.push_back(perWindow.isEmpty() ? 0.0 : perWindow.back());
    QCPGraph* g =
        style::addLine(rect, tr("%1, mean of %n runs", "", s.runs).arg(label(s.condition)),
                       style::conditionColour(s.condition), 2.0);
    g->setLineStyle(QCPGraph::lsStepLeft);
    g->setData(keys, perWindow, true);
    addToLegend(legend, g);
    top = std::max(top, *std::max_element(perWindow.begin(), perWindow.end()));
  }
  QCPGraph* target = plot.addGraph(x, angle);
  target->setName(tr("target angle"));
  target->setPen(QPen(QColor(60, 60, 60), 1.5, Qt::DashLine));
  target->setData(positions(data.targetRad.size()), toVector(data.targetRad), true);
  addToLegend(legend, target);

  x->setRange(0.0, data.windowSteps);
  y->setRange(0.0, top * 1.08);
  double highest = 1.5;
  for (double a : data.targetRad) highest = std::max(highest, a);
  angle->setRange(0.0, highest + 0.1);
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

void StudyFigures::feedbackByCondition(QCustomPlot& plot,
                                       const analysis::FeedbackByCondition& data) {
  QCPAxisRect* rect = style::setUpPlot(plot, tr("Feedback by condition: rewards, punishments"));
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  style::styleAxis(x, tr("condition"));
  style::styleAxis(rect->axis(QCPAxis::atLeft), tr("presses per run"));
  x->grid()->setVisible(false);
  QStringList categories;
  for (const ConditionBox& c : data.rewards.conditions) categories << label(c.condition);
  style::setCategoryTicks(x, categories);
  double low = 0.0, high = 0.0;
  const BoxPlottables rewards =
      addBoxes(plot,
               {&data.rewards, tr("rewards"), style::kRewardColour,
                translucent(style::kRewardColour, 60), -0.2, 0.34, Qt::SolidLine},
               low, high);
  const BoxPlottables punishments =
      addBoxes(plot,
               {&data.punishments, tr("punishments"), style::kPunishColour,
                translucent(style::kPunishColour, 60), 0.2, 0.34, Qt::DotLine},
               low, high);
  // the two boxes first; each participant's (and the simulated runs') entry stands for both
  QCPLegend* legend = style::legendOf(plot);
  addToLegend(legend, rewards.boxes);
  addToLegend(legend, punishments.boxes);
  addParticipantEntries(legend, rewards.participants);
  if (rewards.simulated) addToLegend(legend, rewards.simulated);
  x->setRange(0.4, static_cast<double>(data.rewards.conditions.size()) + 0.6);
  const double margin = std::max(1e-3, 0.08 * (high - low));
  rect->axis(QCPAxis::atLeft)->setRange(std::min(0.0, low - margin), high + margin);
  style::finish(plot);
}

void StudyFigures::feedbackAndPerformance(QCustomPlot& plot,
                                          const analysis::FeedbackAndPerformance& data) {
  const bool acrossRuns = data.participants.empty();
  QCPAxisRect* rect =
      style::setUpPlot(plot, acrossRuns ? tr("Feedback and MAE across runs")
                                        : tr("Feedback and MAE across participants"));
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  style::styleAxis(x, tr("presses per run"));
  style::styleAxis(y, tr("MAE over the last %1 steps (rad)").arg(data.maeTailSteps));
  QCPLegend* legend = style::legendOf(plot);
  double left = 0.0, right = 1.0, bottom = 0.0, top = 0.0;
  bool first = true;
  const double dot = 8.0 * style::textScale(plot);
  const QCPScatterStyle::ScatterShape shapes[] = {
      QCPScatterStyle::ssCircle, QCPScatterStyle::ssSquare, QCPScatterStyle::ssTriangle};
  int index = 0;
  for (const analysis::FeedbackMaeCorrelation& c : data.conditions) {
    QVector<double> keys, values;
    for (const analysis::CorrelationPoint& p : c.points) {
      keys.push_back(p.feedback);
      values.push_back(p.mae);
      left = first ? p.feedback : std::min(left, p.feedback);
      right = first ? p.feedback : std::max(right, p.feedback);
      bottom = first ? p.mae : std::min(bottom, p.mae);
      top = first ? p.mae : std::max(top, p.mae);
      first = false;
    }
    const QString n = tr("n = %1").arg(c.points.size());
    const QString name =
        c.tested
            ? tr("%1 (%2): ρ = %3, p = %4")
                  .arg(label(c.condition), n)
                  .arg(c.spearman.rho, 0, 'f', 2)
                  .arg(c.spearman.p < 0.001 ? tr("< 0.001") : QString::number(c.spearman.p, 'f', 3))
            : tr("%1 (%2): not tested").arg(label(c.condition), n);
    QCPGraph* g =
        addPoints(rect, name, style::conditionColour(c.condition), shapes[index++ % 3], dot);
    g->setData(keys, values, false);
    addToLegend(legend, g);
  }
  const double xMargin = std::max(1.0, 0.06 * (right - left));
  const double yMargin = std::max(1e-3, 0.08 * (top - bottom));
  x->setRange(left - xMargin, right + xMargin);
  y->setRange(std::max(0.0, bottom - yMargin), top + yMargin);
  style::finish(plot);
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
  double low = 0.0, high = 0.0;
  const BoxPlottables drawn = addBoxes(plot,
                                       {&data, tr("median, quartiles, 1.5 IQR"), QColor(70, 70, 70),
                                        QColor(235, 235, 235), 0.0, 0.5, Qt::SolidLine},
                                       low, high);
  QCPLegend* legend = style::legendOf(plot);
  addToLegend(legend, drawn.boxes);
  addParticipantEntries(legend, drawn.participants);
  if (drawn.simulated) addToLegend(legend, drawn.simulated);
  x->setRange(0.4, static_cast<double>(data.conditions.size()) + 0.6);
  const double margin = std::max(1e-3, 0.08 * (high - low));
  y->setRange(std::min(0.0, low - margin), high + margin);
  style::finish(plot);
}

StudyFigures::BoxPlottables StudyFigures::addBoxes(QCustomPlot& plot, const BoxSeries& series,
                                                   double& low, double& high) {
  const analysis::MeasureByCondition& data = *series.data;
  QCPAxisRect* rect = plot.axisRect();
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  BoxPlottables out;
  const auto extend = [&](double v) {
    low = std::min(low, v);
    high = std::max(high, v);
  };
  auto* boxes = new QCPStatisticalBox(x, y);
  boxes->setName(series.name);
  boxes->setWidth(series.width);
  boxes->setWhiskerWidth(series.width / 2);
  boxes->setPen(QPen(series.boxColour, 1.5));
  boxes->setMedianPen(QPen(series.boxColour.darker(200), 2.5));
  boxes->setBrush(series.fill);
  boxes->setOutlierStyle(QCPScatterStyle(QCPScatterStyle::ssCross, series.boxColour, 7));
  out.boxes = boxes;

  // per participant: key of each human condition and the value there, for the joining lines
  std::vector<QVector<double>> keys(data.participants.size()), values(data.participants.size());
  QVector<double> simKeys, simValues;
  for (std::size_t i = 0; i < data.conditions.size(); ++i) {
    const ConditionBox& c = data.conditions[i];
    const double key = static_cast<double>(i + 1) + series.offset;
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
      simKeys.push_back(key + 0.64 * series.width * jitter);
      simValues.push_back(p.value);
    }
  }
  const double dot = 8.0 * style::textScale(plot);
  for (std::size_t p = 0; p < data.participants.size(); ++p) {
    if (keys[p].isEmpty()) continue;
    const QColor colour = style::participantColour(static_cast<int>(p));
    QCPGraph* g = style::addLine(rect, QString::fromStdString(data.participants[p]), colour, 1.5,
                                 series.lineStyle);
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, colour.darker(115), colour, dot));
    g->setData(keys[p], values[p], true);
    out.participants.push_back(g);
  }
  if (!simKeys.isEmpty()) {
    out.simulated = addPoints(rect, tr("simulated run"), QColor(120, 120, 120, 170),
                              QCPScatterStyle::ssDisc, 5);
    out.simulated->setData(simKeys, simValues, false);
  }
  return out;
}

}  // namespace acrl::ui

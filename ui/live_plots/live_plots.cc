#include "ui/live_plots/live_plots.h"

#include <algorithm>
#include <cmath>

#include <qcustomplot.h>
#include <QVBoxLayout>

#include "core/session/agent_intent.h"
#include "ui/plot_style/axis_style.h"

namespace acrl {
namespace ui {
namespace {

// The arm view's colours (core/render/arm_renderer.h), so that a curve and its arm match:
// kTrainerColour for the target (right) arm, kLearnerColour for the learner (left) arm and
// kBandColour for the ±threshold band.
const QColor kTargetColour = QColor::fromRgbF(0.42f, 0.52f, 0.66f);
const QColor kLearnerColour = QColor::fromRgbF(1.0f, 0.55f, 0.1f);
const QColor kBandFillColour = QColor::fromRgbF(0.45f, 0.92f, 0.40f, 0.35f);
const QColor kBandEdgeColour = QColor::fromRgbF(0.15f, 0.75f, 0.25f, 0.6f);
// the agent's intent, as on the arm (ui/arm_view/intent_arc.h, kIntentColour)
const QColor kIntentColour = QColor(80, 60, 200);
const QColor kIntentFillColour = QColor(80, 60, 200, 45);
const QColor kIntentEdgeColour = QColor(80, 60, 200, 90);
const QColor kIdealEmgColour = QColor(90, 90, 90);
const QColor kEmgColour = QColor(120, 70, 170);
const QColor kEnvelopeColour = QColor(0, 150, 160);
const QColor kMdpColour = QColor(60, 75, 95);
const QColor kHumanColour = QColor(200, 60, 150);
const QColor kPlusColour = QColor(20, 160, 60);
const QColor kMinusColour = QColor(215, 40, 40);
const QColor kGridColour = QColor(225, 225, 225);
const QColor kAxisColour = QColor(120, 120, 120);

// y ranges: EMG is in [0, 1]; rewards are about -1..+1.5 (r_MDP is +1 inside the band and
// -|error| outside, presses are +1 / -0.5; docs/design.md section 3.5, Reward and human
// feedback), so the reward plot shows at least [-1, 1] and grows in steps of 0.5 when the window
// holds more.
constexpr double kAngleMarginFraction = 0.05;
constexpr double kEmgMargin = 0.05;
constexpr double kRewardMin = -1.0;
constexpr double kRewardMax = 1.0;
constexpr double kRewardStep = 0.5;
constexpr double kRewardMargin = 0.15;

QCPRange paddedRange(double low, double high, double margin) {
  return QCPRange(low - margin, high + margin);
}

AxisStyle axisStyle(const QFont& font) {
  AxisStyle style;
  style.tickFont = style.labelFont = font;
  style.axisColour = kAxisColour;
  style.gridColour = kGridColour;
  style.zeroLineColour = kGridColour.darker(115);
  style.tickLengthPx = 4;
  style.compact = true;
  return style;
}

// Pen widths, px. Qt's raster engine draws a line of at most one pixel on a fast path; a wider
// one goes through its stroker, which for the learner's jittery 800 points costs about four
// times the rest of the frame (benchmarks/bench_plots.cc). Only the smooth target gets it.
constexpr int kThinPx = 1;
constexpr int kBoldPx = 2;

QCPGraph* addLine(QCPAxisRect* rect, const QString& name, const QColor& colour,
                  int widthPx = kThinPx, Qt::PenStyle style = Qt::SolidLine) {
  QCPGraph* graph =
      rect->parentPlot()->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  graph->setName(name);
  QPen pen(colour, widthPx, style);
  pen.setCosmetic(true);
  pen.setCapStyle(Qt::FlatCap);
  graph->setPen(pen);
  graph->setAdaptiveSampling(true);
  return graph;
}

QCPGraph* addMarkers(QCPAxisRect* rect, const QString& name, const QColor& colour,
                     QCPScatterStyle::ScatterShape shape) {
  QCPGraph* graph = addLine(rect, name, colour);
  graph->setLineStyle(QCPGraph::lsNone);
  graph->setScatterStyle(QCPScatterStyle(shape, colour.darker(130), colour, 7));
  return graph;
}

// One row of entries in the rect's top left corner, over a translucent white.
// The most columns of the legend's entries that fit in `width` px, the rest wrapped to further
// rows, so that a narrow window (the participant's, with its plots) cuts no entry off.
void wrapLegendTo(QCPLegend& legend, int width) {
  const QFontMetrics metrics(legend.font());
  std::vector<int> entry;  // as QCPPlottableLegendItem lays an entry out
  for (int i = 0; i < legend.elementCount(); ++i) {
    auto* item = qobject_cast<QCPPlottableLegendItem*>(legend.elementAt(i));
    if (!item) continue;  // an empty cell of the grid
    const QMargins m = item->margins();
    entry.push_back(legend.iconSize().width() + legend.iconTextPadding() +
                    metrics.horizontalAdvance(item->plottable()->name()) + m.left() + m.right());
  }
  const int n = static_cast<int>(entry.size());
  if (n == 0) return;
  int columns = n;
  for (; columns > 1; --columns) {
    int total =
        legend.margins().left() + legend.margins().right() + (columns - 1) * legend.columnSpacing();
    for (int c = 0; c < columns; ++c) {
      int widest = 0;
      for (int i = c; i < n; i += columns) widest = std::max(widest, entry[i]);
      total += widest;
    }
    if (total <= width) break;
  }
  if (legend.wrap() != columns) {
    legend.setWrap(columns);
    legend.setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
  }
}

QCPLegend* addLegend(QCPAxisRect* rect, const QFont& font) {
  auto* legend = new QCPLegend;
  rect->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignLeft);
  legend->setLayer(QStringLiteral("legend"));
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  legend->setFont(font);
  legend->setBrush(QColor(255, 255, 255, 210));
  legend->setBorderPen(Qt::NoPen);
  legend->setIconSize(18, 9);
  legend->setColumnSpacing(10);
  legend->setMargins(QMargins(4, 1, 4, 1));
  return legend;
}

// Drops the graph's points left of firstKey, then its oldest ones beyond maxPoints (several
// presses can share a step).
void trim(QCPGraph* graph, double firstKey, int maxPoints) {
  QSharedPointer<QCPGraphDataContainer> data = graph->data();
  data->removeBefore(firstKey);
  const int excess = data->size() - maxPoints;
  if (excess > 0) data->removeBefore((data->constBegin() + excess)->key);
}

}  // namespace

LivePlots::LivePlots(QWidget* parent) : QWidget(parent), m_plot(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_plot);
  setUpAxes();
  setUpGraphs();
  setAngleRange(kDefaultAngleMinRad, kDefaultAngleMaxRad);
  scrollAndTrim();
  fitRewardRange();
}

LivePlots::~LivePlots() = default;

void LivePlots::setUpAxes() {
  QFont font = this->font();
  font.setPointSizeF(9.0);
  m_plot->setBackground(Qt::white);
  m_plot->plotLayout()->clear();  // the default axis rect and legend
  m_plot->plotLayout()->setRowSpacing(4);
  m_plot->plotLayout()->setMargins(QMargins(2, 4, 8, 2));
  m_plot->setNoAntialiasingOnDrag(true);

  auto* edges = new QCPMarginGroup(m_plot);
  const QString yLabels[] = {tr("angle (rad)"), tr("EMG (0–1)"), tr("reward")};
  QCPAxisRect* rects[3] = {};
  for (int row = 0; row < 3; ++row) {
    auto* rect = new QCPAxisRect(m_plot);
    m_plot->plotLayout()->addElement(row, 0, rect);
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, edges);
    rect->setAutoMargins(QCP::msLeft | QCP::msBottom);
    rect->setMargins(QMargins(0, 2, 2, 0));
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    QCPAxis* y = rect->axis(QCPAxis::atLeft);
    styleAxis(x, axisStyle(font));
    styleAxis(y, axisStyle(font));
    y->setLabel(yLabels[row]);
    y->ticker()->setTickCount(4);
    // a shared step axis: only the bottom plot labels it
    x->setTickLabels(row == 2);
    x->ticker()->setTickCount(8);
    rects[row] = rect;
  }
  m_angleRect = rects[0];
  m_emgRect = rects[1];
  m_rewardRect = rects[2];
  m_rewardRect->axis(QCPAxis::atBottom)->setLabel(tr("step"));
  m_emgRect->axis(QCPAxis::atLeft)->setRange(paddedRange(0.0, 1.0, kEmgMargin));

  // whoever moves one x axis (a zoom, a caller) moves all three
  for (QCPAxisRect* from : rects)
    for (QCPAxisRect* to : rects)
      if (from != to)
        connect(from->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
                to->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::setRange));
}

void LivePlots::setUpGraphs() {
  QFont font = this->font();
  font.setPointSizeF(8.5);

  // the band first, so that the curves draw over it
  m_bandLow = addLine(m_angleRect, QString(), kBandEdgeColour);
  m_bandHigh = addLine(m_angleRect, tr("target ± threshold"), kBandEdgeColour);
  m_bandHigh->setBrush(kBandFillColour);
  m_bandHigh->setChannelFillGraph(m_bandLow);
  // the agent's intent under the two arms' curves (a+, the paper's display channel D)
  m_intentLow = addLine(m_angleRect, QString(), kIntentEdgeColour);
  m_intentHigh = addLine(m_angleRect, tr("intent μ ± σ"), kIntentEdgeColour);
  m_intentHigh->setBrush(kIntentFillColour);
  m_intentHigh->setChannelFillGraph(m_intentLow);
  m_intentMean = addLine(m_angleRect, tr("intent μ"), kIntentColour, kThinPx, Qt::DashLine);
  m_target = addLine(m_angleRect, tr("target (right elbow)"), kTargetColour, kBoldPx);
  m_learner = addLine(m_angleRect, tr("learner (left elbow)"), kLearnerColour);

  // the ideal signal over the one in use: the noise clips at its levels
  m_emg = addLine(m_emgRect, tr("in use"), kEmgColour);
  m_idealEmg = addLine(m_emgRect, tr("ideal"), kIdealEmgColour, kThinPx, Qt::DashLine);
  m_envelope = addLine(m_emgRect, tr("Myo envelope"), kEnvelopeColour);
  m_envelope->setVisible(false);  // until the first value arrives

  m_rewardMdp = addLine(m_rewardRect, tr("MDP reward"), kMdpColour);
  m_rewardHuman = addLine(m_rewardRect, tr("human reward (smeared)"), kHumanColour);
  m_pressPlus = addMarkers(m_rewardRect, tr("+ press"), kPlusColour, QCPScatterStyle::ssTriangle);
  m_pressMinus =
      addMarkers(m_rewardRect, tr("− press"), kMinusColour, QCPScatterStyle::ssTriangleInverted);

  m_graphs = {m_bandLow,   m_bandHigh,    m_intentLow, m_intentHigh, m_intentMean,
              m_target,    m_learner,     m_emg,       m_idealEmg,   m_envelope,
              m_rewardMdp, m_rewardHuman, m_pressPlus, m_pressMinus};
  for (QCPAxisRect* rect : {m_angleRect, m_emgRect, m_rewardRect}) {
    QCPLegend* legend = addLegend(rect, font);
    m_legends.push_back(legend);
    if (rect == m_emgRect) m_emgLegend = legend;
    for (QCPGraph* graph : m_graphs)
      if (graph->keyAxis()->axisRect() == rect && graph != m_bandLow && graph != m_intentLow &&
          graph != m_envelope)
        graph->addToLegend(legend);
  }
}

void LivePlots::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  wrapLegends();
}

void LivePlots::wrapLegends() {
  // the plot's own width less the axes' room (the rects are laid out only at the next replot)
  const int width = std::max(80, m_plot->width() - 90);
  for (QCPLegend* legend : m_legends) wrapLegendTo(*legend, width);
  m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void LivePlots::append(const std::vector<StepRecord>& records,
                       const std::vector<PressEvent>& presses) {
  if (records.empty() && presses.empty()) return;
  for (const StepRecord& r : records) m_latestStep = std::max(m_latestStep, r.step);
  for (const PressEvent& p : presses) m_latestStep = std::max(m_latestStep, p.appliedStep);
  // a long batch (a reader catching up) adds only what will stay
  const double firstKept = double(m_latestStep - m_windowSteps + 1 - kLeadInSteps);

  for (const StepRecord& r : records) {
    const double key = double(r.step);
    const AgentIntent intent = agentIntent(m_task, m_learnerBeforeRad, r.mu, r.sigma);
    m_learnerBeforeRad = r.learnerRad;  // the next record's intent starts here
    if (key < firstKept) continue;
    m_intentLow->addData(key, intent.lowRad);
    m_intentHigh->addData(key, intent.highRad);
    m_intentMean->addData(key, intent.meanRad);
    m_bandLow->addData(key, r.targetRad - m_thresholdRad);
    m_bandHigh->addData(key, r.targetRad + m_thresholdRad);
    m_target->addData(key, r.targetRad);
    m_learner->addData(key, r.learnerRad);
    m_idealEmg->addData(key, r.idealEmg);
    m_emg->addData(key, r.emg);
    m_rewardMdp->addData(key, r.rewardMdp);
    m_rewardHuman->addData(key, r.rewardHuman);
  }
  for (const PressEvent& p : presses) {
    const double key = double(p.appliedStep);
    if (p.appliedStep < 0 || key < firstKept || p.value == 0.0) continue;
    (p.value > 0.0 ? m_pressPlus : m_pressMinus)->addData(key, p.value);
  }
  scrollAndTrim();
  fitRewardRange();
  m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void LivePlots::appendEnvelope(std::int64_t step, double value) {
  QSharedPointer<QCPGraphDataContainer> points = m_envelope->data();
  if (!points->isEmpty() && (points->constEnd() - 1)->key == double(step))
    (points->end() - 1)->value = value;
  else
    m_envelope->addData(double(step), value);
  if (!m_envelope->visible()) {
    m_envelope->setVisible(true);
    m_envelope->addToLegend(m_emgLegend);
    wrapLegends();
  }
  m_latestStep = std::max(m_latestStep, step);
  scrollAndTrim();
  m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void LivePlots::setThreshold(double rad) {
  m_thresholdRad = rad;
  redrawBand();
  m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void LivePlots::setWindowSteps(int steps) {
  m_windowSteps = std::max(2, steps);
  scrollAndTrim();
  fitRewardRange();
  m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void LivePlots::setAngleRange(double minRad, double maxRad) {
  const auto [low, high] = std::minmax(minRad, maxRad);
  m_angleRect->axis(QCPAxis::atLeft)
      ->setRange(paddedRange(low, high, kAngleMarginFraction * (high - low)));
  m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void LivePlots::setTask(const MirrorTaskConfig& task) {
  m_task = task;
  if (m_latestStep < 0) m_learnerBeforeRad = task.initialAngleRad;
  setAngleRange(task.joint.minRad, task.joint.maxRad);
  setThreshold(task.reward.thresholdRad);
}

void LivePlots::clear() {
  for (QCPGraph* graph : m_graphs) graph->data()->clear();
  m_learnerBeforeRad = m_task.initialAngleRad;
  m_envelope->setVisible(false);
  m_envelope->removeFromLegend();
  m_latestStep = -1;
  scrollAndTrim();
  fitRewardRange();
  m_plot->replot(QCustomPlot::rpQueuedReplot);
}

int LivePlots::pointCount() const {
  int most = 0;
  for (const QCPGraph* graph : m_graphs) most = std::max(most, graph->data()->size());
  return most;
}

void LivePlots::scrollAndTrim() {
  // [latest - window + 1, latest] once the window is full; before that it fills from step 0
  const double last = double(std::max<std::int64_t>(m_latestStep, m_windowSteps - 1));
  const double first = last - m_windowSteps + 1;
  for (QCPAxisRect* rect : {m_angleRect, m_emgRect, m_rewardRect})
    rect->axis(QCPAxis::atBottom)->setRange(first, last);
  for (QCPGraph* graph : m_graphs) trim(graph, first - kLeadInSteps, maxPointsPerGraph());
}

void LivePlots::fitRewardRange() {
  double low = kRewardMin, high = kRewardMax;
  const QCPRange shown = m_rewardRect->axis(QCPAxis::atBottom)->range();
  for (const QCPGraph* graph : {m_rewardMdp, m_rewardHuman, m_pressPlus, m_pressMinus}) {
    bool found = false;
    const QCPRange values = graph->getValueRange(found, QCP::sdBoth, shown);
    if (!found) continue;
    low = std::min(low, std::floor(values.lower / kRewardStep) * kRewardStep);
    high = std::max(high, std::ceil(values.upper / kRewardStep) * kRewardStep);
  }
  m_rewardRect->axis(QCPAxis::atLeft)->setRange(paddedRange(low, high, kRewardMargin));
}

void LivePlots::redrawBand() {
  m_bandLow->data()->clear();
  m_bandHigh->data()->clear();
  for (const QCPGraphData& point : *m_target->data()) {
    m_bandLow->addData(point.key, point.value - m_thresholdRad);
    m_bandHigh->addData(point.key, point.value + m_thresholdRad);
  }
}

}  // namespace ui
}  // namespace acrl

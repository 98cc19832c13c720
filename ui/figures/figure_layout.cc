#include "ui/figures/figure_layout.h"

#include <qcustomplot.h>

#include <cmath>

#include "ui/figures/figure_style.h"

namespace acrl::ui {
namespace {

using figure_style::textSize;

const QChar kEllipsis(0x2026);

// A text's place; boxes of one non-zero group may overlap (a turned axis's labels, whose
// upright bounds always do, are checked by their spacing instead).
struct TextBox {
  QString what;
  QRectF box;
  int group = 0;
};

QString quoted(QString text) {
  return QLatin1Char('"') + text.replace(QLatin1Char('\n'), QLatin1Char(' ')) + QLatin1Char('"');
}

QString axisName(const QCPAxis* axis) {
  switch (axis->axisType()) {
    case QCPAxis::atLeft:
      return QStringLiteral("left axis");
    case QCPAxis::atRight:
      return QStringLiteral("right axis");
    case QCPAxis::atTop:
      return QStringLiteral("top axis");
    default:
      return QStringLiteral("bottom axis");
  }
}

// Whether the segment a-b passes through `rect`.
bool crosses(const QPointF& a, const QPointF& b, const QRectF& rect) {
  if (rect.contains(a) || rect.contains(b)) return true;
  const QLineF line(a, b);
  const QLineF edges[] = {{rect.topLeft(), rect.topRight()},
                          {rect.topRight(), rect.bottomRight()},
                          {rect.bottomRight(), rect.bottomLeft()},
                          {rect.bottomLeft(), rect.topLeft()}};
  for (const QLineF& edge : edges)
    if (line.intersects(edge, nullptr) == QLineF::BoundedIntersection) return true;
  return false;
}

// The colour a legend entry shows.
QColor entryColour(QCPAbstractPlottable* p) {
  if (auto* g = qobject_cast<QCPGraph*>(p))
    if (g->lineStyle() == QCPGraph::lsNone || g->pen().style() == Qt::NoPen)
      return g->scatterStyle().brush().color();
  if (qobject_cast<QCPBars*>(p) || p->pen().style() == Qt::NoPen) return p->brush().color();
  return p->pen().color();
}

double distance(const QColor& a, const QColor& b) {
  return std::hypot(a.red() - b.red(), a.green() - b.green(), a.blue() - b.blue());
}

class LayoutCheck {
 public:
  explicit LayoutCheck(QCustomPlot& plot) : m_plot(plot), m_view(plot.viewport()) {}

  QStringList run() {
    QVector<QCPLegend*> legends;
    for (QCPLayoutElement* e : m_plot.plotLayout()->elements(true)) {
      if (auto* title = qobject_cast<QCPTextElement*>(e)) addTitle(title);
      if (auto* legend = qobject_cast<QCPLegend*>(e); legend && legend->visible()) {
        addLegend(legend);
        legendOverData(legend);
        legends.push_back(legend);
      }
    }
    legendColours(legends);
    for (QCPAxisRect* rect : m_plot.axisRects())
      for (QCPAxis* axis : rect->axes())
        if (axis->visible()) {
          addAxisLabel(axis);
          addTickLabels(axis);
        }
    overlaps();
    return m_problems;
  }

 private:
  // One text: cut where it needs more than it has, and where it lies.
  void addText(const QString& what, const QString& shown, const QObject* owner, QSizeF needs,
               QSizeF has, const QRectF& box, int group = 0) {
    if (needs.width() > has.width() + 1.0 || needs.height() > has.height() + 1.0)
      m_problems << QStringLiteral("%1 is cut: it needs %2×%3 px and has %4×%5")
                        .arg(what)
                        .arg(std::ceil(needs.width()))
                        .arg(std::ceil(needs.height()))
                        .arg(std::floor(has.width()))
                        .arg(std::floor(has.height()));
    if (shown.contains(kEllipsis) && !owner->property(figure_style::kFullTextProperty).isValid())
      m_problems << QStringLiteral("%1 is elided and its whole text is kept nowhere").arg(what);
    if (!QRectF(m_view).adjusted(-0.5, -0.5, 0.5, 0.5).contains(box))
      m_problems << QStringLiteral("%1 lies outside the plot").arg(what);
    m_boxes.push_back({what, box, group});
  }

  void addTitle(QCPTextElement* title) {
    const QSizeF needs = textSize(title->font(), title->text());
    const QRectF room = title->rect();
    QRectF box(QPointF(), needs);
    box.moveCenter(room.center());
    addText(QStringLiteral("title %1").arg(quoted(title->text())), title->text(), title, needs,
            room.size(), box.intersected(room.adjusted(-1, -1, 1, 1)));
  }

  void addLegend(QCPLegend* legend) {
    for (int i = 0; i < legend->itemCount(); ++i) {
      auto* item = qobject_cast<QCPPlottableLegendItem*>(legend->item(i));
      if (!item) continue;
      const QString name = item->plottable()->name();
      const QSize text = textSize(item->font(), name);
      const QSizeF needs(legend->iconSize().width() + legend->iconTextPadding() + text.width(),
                         std::max(text.height(), legend->iconSize().height()));
      const QRectF room = item->rect();
      addText(QStringLiteral("legend entry %1").arg(quoted(name)), name, item->plottable(), needs,
              room.size(), QRectF(room.topLeft(), needs).intersected(room));
    }
  }

  void addAxisLabel(QCPAxis* axis) {
    if (axis->label().isEmpty()) return;
    const QSizeF text = textSize(axis->labelFont(), axis->label());
    const QRect rect = axis->axisRect()->rect(), outer = axis->axisRect()->outerRect();
    const bool across = axis->orientation() == Qt::Horizontal;
    const double length = across ? rect.width() : rect.height();
    const double pad = axis->padding();
    QRectF box;
    switch (axis->axisType()) {
      case QCPAxis::atBottom:
        box = QRectF(0, outer.bottom() - pad - text.height(), text.width(), text.height());
        break;
      case QCPAxis::atTop:
        box = QRectF(0, outer.top() + pad, text.width(), text.height());
        break;
      case QCPAxis::atLeft:
        box = QRectF(outer.left() + pad, 0, text.height(), text.width());
        break;
      default:
        box = QRectF(outer.right() - pad - text.height(), 0, text.height(), text.width());
    }
    if (across) box.moveLeft(rect.center().x() - text.width() / 2);
    if (!across) box.moveTop(rect.center().y() - text.width() / 2);
    addText(QStringLiteral("%1 label %2").arg(axisName(axis), quoted(axis->label())), axis->label(),
            axis, text, QSizeF(length, text.height()), box);
  }

  void addTickLabels(QCPAxis* axis);
  void legendOverData(QCPLegend* legend);
  void legendColours(const QVector<QCPLegend*>& legends);
  void overlaps();

  QCustomPlot& m_plot;
  const QRect m_view;
  QVector<TextBox> m_boxes;
  QStringList m_problems;
  int m_groups = 0;
};

void LayoutCheck::addTickLabels(QCPAxis* axis) {
  if (!axis->tickLabels()) return;
  const QVector<double> ticks = axis->tickVector();
  const QVector<QString> labels = axis->tickVectorLabels();
  const QRect rect = axis->axisRect()->rect();
  const double turn = std::abs(axis->tickLabelRotation()) * M_PI / 180.0;
  const double gap = axis->offset() + axis->tickLengthOut() + axis->tickLabelPadding();
  const int group = turn > 0.0 ? ++m_groups : 0;
  double previous = std::nan("");
  for (int i = 0; i < ticks.size() && i < labels.size(); ++i) {
    const double span = 1e-9 * std::max(1.0, axis->range().size());
    if (ticks[i] < axis->range().lower - span || ticks[i] > axis->range().upper + span) continue;
    const QSizeF text = textSize(axis->tickLabelFont(), labels[i]);
    const double at = axis->coordToPixel(ticks[i]);
    const QString what = QStringLiteral("%1 tick label %2").arg(axisName(axis), quoted(labels[i]));
    // a turned label's upright bounds; turned labels are apart when their spacing across the
    // slant exceeds a line
    const QSizeF bounds(text.width() * std::cos(turn) + text.height() * std::sin(turn),
                        text.width() * std::sin(turn) + text.height() * std::cos(turn));
    if (turn > 0.0 && !std::isnan(previous) &&
        std::abs(at - previous) * std::sin(turn) < text.height())
      m_problems << QStringLiteral("%1 collides with the label before it (turned)").arg(what);
    previous = at;
    QRectF box(QPointF(), bounds);
    switch (axis->axisType()) {
      case QCPAxis::atBottom:
        box.moveTopLeft({at - bounds.width() / 2, rect.bottom() + gap});
        break;
      case QCPAxis::atTop:
        box.moveBottomLeft({at - bounds.width() / 2, rect.top() - gap});
        break;
      case QCPAxis::atLeft:
        box.moveTopRight({rect.left() - gap, at - bounds.height() / 2});
        break;
      default:
        box.moveTopLeft({rect.right() + gap, at - bounds.height() / 2});
    }
    if (turn > 0.0 && axis->axisType() == QCPAxis::atBottom)
      box.moveRight(at + text.height() / 2);  // a label turned back ends at its tick
    addText(what, labels[i], axis, text, text, box, group);
  }
}

void LayoutCheck::legendOverData(QCPLegend* legend) {
  const QRectF area = legend->outerRect();
  for (int i = 0; i < m_plot.plottableCount(); ++i) {
    QCPAbstractPlottable* p = m_plot.plottable(i);
    const QRectF data = p->keyAxis()->axisRect()->rect();
    int covered = 0;
    if (auto* g = qobject_cast<QCPGraph*>(p)) {
      QPointF last(std::nan(""), 0);
      for (const QCPGraphData& d : *g->data()) {
        if (std::isnan(d.value)) continue;
        const QPointF at = g->coordsToPixels(d.key, d.value);
        const bool line = g->lineStyle() != QCPGraph::lsNone && !std::isnan(last.x());
        if (data.contains(at) && (area.contains(at) || (line && crosses(last, at, area))))
          ++covered;
        last = at;
      }
    } else if (auto* bars = qobject_cast<QCPBars*>(p)) {
      for (const QCPBarsData& d : *bars->data()) {
        const QRectF bar(bars->coordsToPixels(d.key - bars->width() / 2, 0.0),
                         bars->coordsToPixels(d.key + bars->width() / 2, d.value));
        if (bar.normalized().intersects(area)) ++covered;
      }
    } else if (auto* boxes = qobject_cast<QCPStatisticalBox*>(p)) {
      for (const QCPStatisticalBoxData& d : *boxes->data()) {
        const QRectF box(boxes->coordsToPixels(d.key - boxes->width() / 2, d.minimum),
                         boxes->coordsToPixels(d.key + boxes->width() / 2, d.maximum));
        if (box.normalized().intersects(area)) ++covered;
      }
    }
    if (covered > 0)
      m_problems << QStringLiteral("the legend covers %1 data points of %2")
                        .arg(covered)
                        .arg(p->name().isEmpty() ? QStringLiteral("an unnamed series")
                                                 : quoted(p->name()));
  }
}

// Entries of every legend row of the plot: no two of one colour.
void LayoutCheck::legendColours(const QVector<QCPLegend*>& legends) {
  QVector<QCPAbstractPlottable*> entries;
  for (QCPLegend* legend : legends)
    for (int i = 0; i < legend->itemCount(); ++i)
      if (auto* item = qobject_cast<QCPPlottableLegendItem*>(legend->item(i)))
        entries.push_back(item->plottable());
  for (int i = 0; i < entries.size(); ++i)
    for (int j = i + 1; j < entries.size(); ++j)
      if (distance(entryColour(entries[i]), entryColour(entries[j])) < 24.0)
        m_problems << QStringLiteral("legend entries %1 and %2 share one colour")
                          .arg(quoted(entries[i]->name()), quoted(entries[j]->name()));
}

void LayoutCheck::overlaps() {
  for (int i = 0; i < m_boxes.size(); ++i)
    for (int j = i + 1; j < m_boxes.size(); ++j) {
      const TextBox &a = m_boxes[i], &b = m_boxes[j];
      if (a.group != 0 && a.group == b.group) continue;
      const QRectF common = a.box.intersected(b.box);
      if (common.width() > 1.0 && common.height() > 1.0)
        m_problems << QStringLiteral("%1 overlaps %2").arg(a.what, b.what);
    }
}

}  // namespace

QStringList figureLayoutProblems(QCustomPlot& plot) { return LayoutCheck(plot).run(); }

}  // namespace acrl::ui

#include "ui/figures/figure_style.h"

#include <qcustomplot.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "ui/figures/figure_export.h"
#include "ui/plot_style/axis_style.h"

namespace acrl::ui::figure_style {
namespace {

const QColor kAxisColour(110, 110, 110);
const QColor kGridColour(228, 228, 228);
// the property of a category axis holding its labels' whole wording
constexpr const char* kCategoriesProperty = "acrlCategories";

// Tableau 10 without its grey, then hues spaced by the golden angle for more participants.
const std::array<QColor, 9> kParticipantPalette = {
    QColor(31, 119, 180),  QColor(255, 127, 14),  QColor(44, 160, 44),
    QColor(214, 39, 40),   QColor(148, 103, 189), QColor(140, 86, 75),
    QColor(227, 119, 194), QColor(188, 189, 34),  QColor(23, 190, 207)};

// Shortens `target`'s text to `fitted`, keeping the whole wording where the two differ.
void keepFullText(QObject* target, const QString& full, const QString& fitted) {
  target->setProperty(kFullTextProperty, fitted == full ? QVariant() : QVariant(full));
}

QString fullText(const QObject* target, const QString& shown) {
  const QVariant full = target->property(kFullTextProperty);
  return full.isValid() ? full.toString() : shown;
}

}  // namespace

double textScale(const QCustomPlot& plot) {
  const double size = std::min(plot.width() / static_cast<double>(kFigureWidth),
                               plot.height() / static_cast<double>(kFigureHeight));
  return std::clamp(std::sqrt(std::max(size, 0.0)), 0.75, 1.0);
}

QFont font(const QCustomPlot& plot, double pointSize, bool bold) {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setStyleHint(QFont::SansSerif);
  f.setPointSizeF(pointSize * textScale(plot));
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

QSize textSize(const QFont& font, const QString& text) {
  return QFontMetrics(font).boundingRect(QRect(0, 0, 100000, 100000), Qt::AlignLeft, text).size();
}

QString fitText(const QString& text, const QFont& font, int width, int maxLines) {
  const QFontMetrics metrics(font);
  if (metrics.horizontalAdvance(text) <= width) return text;
  QStringList lines;
  QString line;
  for (const QString& word : text.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
    const QString longer = line.isEmpty() ? word : line + QLatin1Char(' ') + word;
    if (!line.isEmpty() && metrics.horizontalAdvance(longer) > width &&
        lines.size() + 1 < maxLines) {
      lines << line;
      line = word;
    } else {
      line = longer;
    }
  }
  lines << line;
  for (QString& l : lines) l = metrics.elidedText(l, Qt::ElideRight, width);
  return lines.join(QLatin1Char('\n'));
}

namespace {

// A legend row under the plot, between two stretches that keep it at its entries' width,
// styled like `like` (the first row) where given.
QCPLegend* addLegendRow(QCustomPlot& plot, const QCPLegend* like) {
  auto* rows = qobject_cast<QCPLayoutGrid*>(plot.plotLayout()->element(2, 0));
  auto* row = new QCPLayoutGrid;
  rows->addElement(rows->rowCount(), 0, row);
  auto* legend = new QCPLegend;
  row->addElement(0, 0, new QCPLayoutElement(&plot));
  row->addElement(0, 1, legend);
  row->addElement(0, 2, new QCPLayoutElement(&plot));
  row->setColumnStretchFactors({1.0, 0.001, 1.0});
  row->setColumnSpacing(0);
  legend->setLayer(QStringLiteral("legend"));
  legend->setBrush(Qt::NoBrush);
  legend->setBorderPen(Qt::NoPen);
  legend->setMargins(QMargins(2, 1, 2, 1));
  legend->setRowSpacing(0);
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, false);  // one row
  if (like) {
    legend->setFont(like->font());
    legend->setIconSize(like->iconSize());
    legend->setColumnSpacing(like->columnSpacing());
  }
  return legend;
}

}  // namespace

QCPAxisRect* setUpPlot(QCustomPlot& plot, const QString& title) {
  plot.clearPlottables();
  plot.clearItems();
  plot.plotLayout()->clear();
  plot.plotLayout()->simplify();
  plot.setBackground(Qt::white);
  plot.setAutoAddPlottableToLegend(false);  // each figure fills its own legend
  plot.plotLayout()->setMargins(QMargins(6, 4, 10, 8));
  auto* heading = new QCPTextElement(&plot, title, font(plot, kTitlePt, true));
  plot.plotLayout()->addElement(0, 0, heading);
  auto* rect = new QCPAxisRect(&plot);
  plot.plotLayout()->addElement(1, 0, rect);
  // the legend's rows under the plot; finish() adds rows as the entries need
  auto* rows = new QCPLayoutGrid;
  plot.plotLayout()->addElement(2, 0, rows);
  rows->setRowSpacing(0);
  QCPLegend* legend = addLegendRow(plot, nullptr);
  legend->setFont(font(plot, kTickPt));
  const double scale = textScale(plot);
  legend->setIconSize(static_cast<int>(22 * scale), static_cast<int>(10 * scale));
  legend->setColumnSpacing(static_cast<int>(12 * scale));
  plot.plotLayout()->setRowStretchFactors({0.001, 1.0, 0.001});
  return rect;
}

QCPLegend* legendOf(QCustomPlot& plot) {
  for (QCPLayoutElement* e : plot.plotLayout()->elements(true))
    if (auto* legend = qobject_cast<QCPLegend*>(e)) return legend;
  return nullptr;
}

void styleAxis(QCPAxis* axis, const QString& label) {
  const QCustomPlot& plot = *axis->parentPlot();
  AxisStyle style;
  style.tickFont = font(plot, kTickPt);
  style.labelFont = font(plot, kLabelPt);
  style.axisColour = kAxisColour;
  style.gridColour = style.zeroLineColour = kGridColour;
  style.tickLengthPx = 5;
  ui::styleAxis(axis, style);
  axis->setLabel(label);
}

void setCategoryTicks(QCPAxis* axis, const QStringList& labels) {
  axis->setProperty(kCategoriesProperty, labels);
  QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
  for (int i = 0; i < labels.size(); ++i) ticker->addTick(i + 1, labels[i]);
  axis->setTicker(ticker);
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

// The title on at most two lines of the plot's width.
void fitTitle(QCustomPlot& plot) {
  auto* title = qobject_cast<QCPTextElement*>(plot.plotLayout()->element(0, 0));
  if (!title) return;
  const QString full = fullText(title, title->text());
  const int room = plot.width() - 24;
  const QString fitted = fitText(full, title->font(), room, 2);
  title->setText(fitted);
  keepFullText(title, full, fitted);
}

// The width a legend entry takes, as QCPPlottableLegendItem lays it out.
int entryWidth(const QCPLegend& legend, const QCPAbstractLegendItem& item, const QString& name) {
  return legend.iconSize().width() + legend.iconTextPadding() +
         textSize(item.font(), name).width() + item.margins().left() + item.margins().right();
}

// The entries in rows as wide as the plot, each row centred; an entry wider than a whole
// row is elided.
void fitLegend(QCustomPlot& plot) {
  QCPLegend* first = legendOf(plot);
  if (!first) return;
  first->setVisible(first->itemCount() > 0);
  const QMargins m = first->margins();
  const int room = plot.width() - 24 - m.left() - m.right();
  QVector<QCPAbstractPlottable*> entries;
  QVector<int> widths;
  for (int i = 0; i < first->itemCount(); ++i) {
    auto* item = qobject_cast<QCPPlottableLegendItem*>(first->item(i));
    if (!item) continue;
    QCPAbstractPlottable* p = item->plottable();
    const QString full = fullText(p, p->name());
    const int extra = entryWidth(*first, *item, QString());
    p->setName(QFontMetrics(item->font()).elidedText(full, Qt::ElideRight, room - extra - 2));
    keepFullText(p, full, p->name());
    entries.push_back(p);
    widths.push_back(entryWidth(*first, *item, p->name()));
  }
  first->clearItems();
  QCPLegend* legend = first;
  int used = 0;
  for (int i = 0; i < entries.size(); ++i) {
    if (used > 0 && used + first->columnSpacing() + widths[i] > room) {
      legend = addLegendRow(plot, first);
      used = 0;
    }
    legend->addItem(new QCPPlottableLegendItem(legend, entries[i]));
    used += (used > 0 ? first->columnSpacing() : 0) + widths[i];
  }
}

// Category labels: wrapped at spaces to their slot, else turned 45° so that none collide.
void fitCategories(QCPAxis* axis) {
  const QStringList labels = axis->property(kCategoriesProperty).toStringList();
  auto ticker = axis->ticker().dynamicCast<QCPAxisTickerText>();
  if (labels.isEmpty() || !ticker) return;
  const int slot = static_cast<int>(std::abs(axis->coordToPixel(2.0) - axis->coordToPixel(1.0)));
  const QFont& f = axis->tickLabelFont();
  QStringList fitted;
  bool fits = true;
  for (const QString& label : labels) {
    fitted << fitText(label, f, slot - 8, 2);
    fits = fits && !fitted.back().contains(QChar(0x2026)) &&
           textSize(f, fitted.back()).width() <= slot - 8;
  }
  ticker->clear();
  for (int i = 0; i < labels.size(); ++i) ticker->addTick(i + 1, fits ? fitted[i] : labels[i]);
  axis->setTickLabelRotation(fits ? 0.0 : -45.0);
}

// Axis labels on at most two lines of their axis's length (three up the side).
void fitAxes(QCustomPlot& plot) {
  for (QCPAxisRect* rect : plot.axisRects())
    for (QCPAxis* axis : rect->axes()) {
      if (!axis->visible()) continue;
      fitCategories(axis);
      const bool across = axis->orientation() == Qt::Horizontal;
      // fewer ticks on a short axis, so that their labels keep a line apart
      const double line = QFontMetrics(axis->tickLabelFont()).height();
      const double length = across ? rect->width() : rect->height();
      if (!axis->ticker().dynamicCast<QCPAxisTickerText>())
        axis->ticker()->setTickCount(
            std::clamp(static_cast<int>(length / ((across ? 4.0 : 2.2) * line)), 2, 5));
      const QString full = fullText(axis, axis->label());
      if (full.isEmpty()) continue;
      const int room = (across ? rect->width() : rect->height()) - 6;
      const QString fitted = fitText(full, axis->labelFont(), room, across ? 2 : 3);
      axis->setLabel(fitted);
      keepFullText(axis, full, fitted);
    }
}

}  // namespace

void finish(QCustomPlot& plot) {
  plot.setViewport(plot.rect());  // a hidden plot has had no resize event to set it
  fitTitle(plot);
  fitLegend(plot);
  // each fit changes the margins the others measure against: twice settles them
  for (int pass = 0; pass < 2; ++pass) {
    plot.replot();
    fitAxes(plot);
  }
  plot.replot();
}

}  // namespace acrl::ui::figure_style

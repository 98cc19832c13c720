#include "ui/review/timeline_slider.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QToolTip>
#include <cstdlib>

namespace acrl {
namespace ui {
namespace {

constexpr int kMarkerHalfWidth = 4;  // px each side: the marker's triangle, and its tooltip's reach

}  // namespace

TimelineSlider::TimelineSlider(QWidget* parent) : QSlider(Qt::Horizontal, parent) {}

TimelineSlider::Track TimelineSlider::track() const {
  QStyleOptionSlider option;
  initStyleOption(&option);
  const QRect groove =
      style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, this);
  const QRect handle =
      style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
  // the handle's centre travels from the groove's start + half a handle to its end - half
  return {groove.x() + handle.width() / 2, groove.width() - handle.width(), option.upsideDown};
}

int TimelineSlider::valueAt(int x) const {
  const Track t = track();
  return QStyle::sliderValueFromPosition(minimum(), maximum(), x - t.start, t.span, t.upsideDown);
}

int TimelineSlider::xOf(int value) const {
  const Track t = track();
  return t.start +
         QStyle::sliderPositionFromValue(minimum(), maximum(), value, t.span, t.upsideDown);
}

void TimelineSlider::setMarkers(std::vector<Marker> markers) {
  m_markers = std::move(markers);
  update();
}

QString TimelineSlider::markerTextAt(int x) const {
  QStringList texts;
  for (const Marker& m : m_markers)
    if (std::abs(xOf(m.value) - x) <= kMarkerHalfWidth) texts << m.text;
  return texts.join('\n');
}

void TimelineSlider::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    QStyleOptionSlider option;
    initStyleOption(&option);
    const QRect handle =
        style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
    // then the press lands on the handle, and a drag goes on from the clicked step
    if (!handle.contains(event->position().toPoint()))
      setValue(valueAt(event->position().toPoint().x()));
  }
  QSlider::mousePressEvent(event);
}

void TimelineSlider::paintEvent(QPaintEvent* event) {
  QSlider::paintEvent(event);
  if (m_markers.empty()) return;
  // a small triangle above the groove at each marker, in the palette's highlight (a dark theme
  // keeps it readable)
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(Qt::NoPen);
  p.setBrush(
      palette().color(isEnabled() ? QPalette::Active : QPalette::Disabled, QPalette::Highlight));
  const int h = kMarkerHalfWidth + 2;
  for (const Marker& m : m_markers) {
    const int x = xOf(m.value);
    const QPointF triangle[3] = {QPointF(x - kMarkerHalfWidth, 0), QPointF(x + kMarkerHalfWidth, 0),
                                 QPointF(x, h)};
    p.drawPolygon(triangle, 3);
  }
}

bool TimelineSlider::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    const auto* help = static_cast<QHelpEvent*>(event);
    const QString text = markerTextAt(help->pos().x());
    if (text.isEmpty()) return QSlider::event(event);  // the slider's own tooltip, if any
    QToolTip::showText(help->globalPos(), text, this);
    return true;
  }
  return QSlider::event(event);
}

}  // namespace ui
}  // namespace acrl

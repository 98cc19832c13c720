#include "ui/review/timeline_slider.h"

#include <QMouseEvent>
#include <QStyle>
#include <QStyleOptionSlider>

namespace acrl {
namespace ui {

TimelineSlider::TimelineSlider(QWidget* parent) : QSlider(Qt::Horizontal, parent) {}

int TimelineSlider::valueAt(int x) const {
  QStyleOptionSlider option;
  initStyleOption(&option);
  const QRect groove =
      style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, this);
  const QRect handle =
      style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
  // the handle's centre travels from the groove's start + half a handle to its end - half
  const int span = groove.width() - handle.width();
  const int position = x - groove.x() - handle.width() / 2;
  return QStyle::sliderValueFromPosition(minimum(), maximum(), position, span, option.upsideDown);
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

}  // namespace ui
}  // namespace acrl

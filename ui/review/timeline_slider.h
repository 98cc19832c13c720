#pragma once

#include <QSlider>

namespace acrl {
namespace ui {

/// The replay's timeline: a click anywhere on the groove moves the cursor to the step under the
/// pointer (a plain QSlider pages by a fixed step instead), and the handle can be dragged on
/// from there.
class TimelineSlider : public QSlider {
  Q_OBJECT

 public:
  explicit TimelineSlider(QWidget* parent = nullptr);

  /// The value at widget x-coordinate `x`, as a click there sets it.
  int valueAt(int x) const;

 protected:
  void mousePressEvent(QMouseEvent* event) override;
};

}  // namespace ui
}  // namespace acrl

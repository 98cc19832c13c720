#pragma once

#include <QSlider>
#include <QString>
#include <vector>

namespace acrl {
namespace ui {

/// The replay's timeline: a click anywhere on the groove moves the cursor to the step under the
/// pointer (a plain QSlider pages by a fixed step instead), and the handle can be dragged on
/// from there. Markers (the run's notes) are drawn on the groove at their value, their text the
/// tooltip there.
class TimelineSlider : public QSlider {
  Q_OBJECT

 public:
  struct Marker {
    int value = 0;
    QString text;
  };

  explicit TimelineSlider(QWidget* parent = nullptr);

  /// The value at widget x-coordinate `x`, as a click there sets it.
  int valueAt(int x) const;
  /// The widget x-coordinate of `value`: where the handle's centre is at that value.
  int xOf(int value) const;

  void setMarkers(std::vector<Marker> markers);
  const std::vector<Marker>& markers() const { return m_markers; }
  /// The texts of the markers drawn within a few pixels of `x`, one a line; empty for none.
  QString markerTextAt(int x) const;

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* event) override;

 private:
  /// Where the handle's centre travels: from `start` over `span` px, as the style lays it out.
  struct Track {
    int start = 0;
    int span = 0;
    bool upsideDown = false;
  };
  Track track() const;
  std::vector<Marker> m_markers;
};

}  // namespace ui
}  // namespace acrl

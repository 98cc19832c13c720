#pragma once

#include <QImage>
#include <QString>

namespace acrl {
namespace ui {

/// What the arm view writes over a frame; empty fields are left out.
struct ArmOverlay {
  qint64 step = -1;       ///< current step, or -1 for none
  qint64 totalSteps = 0;  ///< run length, shown as "step n / N" when > 0
  QString condition;      ///< the condition's name, e.g. "sim(C+F)"
};

/// Draws the overlay text into the image's top corners, scaled to its height.
void drawArmOverlay(QImage& image, const ArmOverlay& overlay);

/// Wraps a renderer frame (RGBA8, top-down rows) in a QImage that owns a copy.
QImage imageFromRgba(const unsigned char* rgba, int width, int height);

}  // namespace ui
}  // namespace acrl

#include "ui/arm_view/intent_arc.h"

#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

#include "core/robot/arm_kinematics.h"

namespace acrl {
namespace ui {
namespace {

constexpr int kSegments = 24;         // along the arc, as the renderer's band
constexpr double kInnerScale = 0.75;  // of the forearm-and-hand length, from the elbow
constexpr double kOuterScale = 1.45;  // past the hand, which ends at 1.0
constexpr int kFillAlpha = 95;
constexpr int kEdgeAlpha = 200;

}  // namespace

void drawIntentArc(QImage& image, const ArmModel& model, const ArmViewBox& box, bool mirror,
                   const ArmIntent& intent) {
  if (!intent.shown || image.isNull() || box.halfWidthM <= 0 || box.halfHeightM <= 0) return;
  const ArmSideModel& l = model.left;
  // the renderer's band: about the elbow-roll joint, in the forearm's plane
  const Eigen::Isometry3d elbowJoint = shoulderFrame(l) * elbowJointFrame(l);
  const Eigen::Vector3d centre = elbowJoint.translation();
  const double length = l.lowerArmLengthM + std::hypot(l.handOffsetXM, l.handOffsetZM);
  const double w = image.width(), h = image.height();
  // ArmViewBox: column c's centre at Y = centreY + halfWidth (2 (c + 0.5) / width - 1), so
  // Y maps to x = (1 + (Y - centreY) / halfWidth) width / 2 (mirrored: width - x); Z likewise
  auto project = [&](double flexionRad, double scale) {
    const double roll = l.rollFromFlexion(flexionRad);
    const Eigen::Vector3d p =
        centre + scale * length *
                     (elbowJoint.linear() * Eigen::Vector3d(std::cos(roll), std::sin(roll), 0.0));
    const double x = (1.0 + (p.y() - box.centreYM) / box.halfWidthM) * 0.5 * w;
    const double y = (1.0 - (p.z() - box.centreZM) / box.halfHeightM) * 0.5 * h;
    return QPointF(mirror ? w - x : x, y);
  };
  const double low = std::min(intent.lowRad, intent.highRad);
  const double high = std::max(intent.lowRad, intent.highRad);
  QPolygonF ring;
  for (int i = 0; i <= kSegments; ++i)
    ring << project(low + (high - low) * i / kSegments, kOuterScale);
  for (int i = kSegments; i >= 0; --i)
    ring << project(low + (high - low) * i / kSegments, kInnerScale);

  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  const double penPx = std::max(1.5, h / 300.0);
  QColor fill = kIntentColour, edge = kIntentColour;
  fill.setAlpha(kFillAlpha);
  edge.setAlpha(kEdgeAlpha);
  painter.setPen(QPen(edge, penPx));
  painter.setBrush(fill);
  painter.drawPolygon(ring);
  painter.setPen(QPen(kIntentColour, 2.0 * penPx, Qt::SolidLine, Qt::RoundCap));
  painter.drawLine(project(intent.meanRad, kInnerScale), project(intent.meanRad, kOuterScale));
}

}  // namespace ui
}  // namespace acrl

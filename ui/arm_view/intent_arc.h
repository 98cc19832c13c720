#pragma once

#include <QColor>
#include <QImage>

#include "core/render/arm_renderer.h"
#include "core/robot/arm_model.h"

namespace acrl {
namespace ui {

/// The agent's meta-action a+ on the learner's (left) arm: its intent, the flexion its mean
/// action mu aims at, and its uncertainty, the flexions mu ± sigma span (AgentIntent,
/// core/session/agent_intent.h; the paper's display channel D, docs/design.md section 3.7,
/// What the participant sees). Not shown unless `shown`.
struct ArmIntent {
  bool shown = false;
  double meanRad = 0.0;
  double lowRad = 0.0;
  double highRad = 0.0;
};

/// The intent's colour, as on the angle plot (ui/live_plots/live_plots.cc): a blue violet that
/// is neither arm's nor the band's.
inline const QColor kIntentColour{80, 60, 200};

/// Draws `intent` over a frame of the arm view: a translucent ring sector in the left forearm's
/// plane, about the elbow, from lowRad to highRad, reaching past the hand so that the arm never
/// hides it, and a line at meanRad. `box` and `mirror` are those the frame was rendered with
/// (ArmRenderer::viewBox(), ArmViewOptions::mirror); the view is orthographic along -X, so each
/// point of the arc is drawn where the renderer would draw it. Nothing when !intent.shown.
void drawIntentArc(QImage& image, const ArmModel& model, const ArmViewBox& box, bool mirror,
                   const ArmIntent& intent);

}  // namespace ui
}  // namespace acrl

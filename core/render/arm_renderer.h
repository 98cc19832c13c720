#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/robot/arm_kinematics.h"
#include "core/robot/arm_model.h"

namespace acrl {

/// Colour components in [0, 1], written to the image as round(255 c); a is opacity.
struct Rgb {
  float r = 0, g = 0, b = 0;
};
struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

/// The learner's (left) forearm and hand, opaque. Tests look for these pixels.
inline constexpr Rgb kLearnerColour{1.0f, 0.55f, 0.1f};
/// The preprogrammed (right) forearm and hand.
inline constexpr Rgb kTrainerColour{0.42f, 0.52f, 0.66f};
/// Torso, neck and head.
inline constexpr Rgb kBodyColour{0.62f, 0.63f, 0.65f};
/// Both upper arms.
inline constexpr Rgb kUpperArmColour{0.80f, 0.81f, 0.83f};
/// The target pose of the learner's forearm and hand (translucent).
inline constexpr Rgba kGhostColour{0.15f, 0.75f, 0.25f, 0.45f};
/// The ±threshold wedge around the target (translucent; its outline is darker).
inline constexpr Rgba kBandColour{0.45f, 0.92f, 0.40f, 0.50f};
inline constexpr Rgb kDefaultBackground{0.95f, 0.95f, 0.93f};

/// What one frame shows. Angles are positive elbow flexions (ArmSideModel::rollFromFlexion).
struct ArmScene {
  double leftFlexionRad = 0.0;    ///< the learner's arm
  double rightFlexionRad = 0.0;   ///< the preprogrammed arm
  double targetFlexionRad = 0.0;  ///< where the learner's arm should be (the ghost)
  double thresholdRad = 0.05;     ///< half-width of the band around the target
  /// Link frames in the torso frame (e.g. the physics bodies' transforms); when set, they are
  /// drawn instead of armFrames() of the angle. The ghost and band always use the kinematics.
  std::optional<ArmFrames> leftFrames, rightFrames;
};

/// How a frame is drawn.
struct ArmViewOptions {
  bool mirror = false;   ///< flip left-right, so the robot moves like the participant's mirror
  bool ghost = true;     ///< the translucent learner forearm and hand at the target
  bool band = true;      ///< the ±threshold wedge around the target in the forearm's plane
  bool lighting = true;  ///< false: flat, unshaded colours (exact pixel values, for tests)
  Rgb background = kDefaultBackground;
};

/// The rectangle of the torso frame's Y-Z plane that the image shows (an orthographic view
/// along -X, from in front). Column c's centre is at Y = centreYM + halfWidthM *
/// (2 (c + 0.5) / width - 1), so the robot's left (+Y) is on the viewer's right; row r's
/// centre is at Z = centreZM - halfHeightM * (2 (r + 0.5) / height - 1), row 0 at the top.
/// With ArmViewOptions::mirror, column c shows what column width - 1 - c shows without.
struct ArmViewBox {
  double centreYM = 0, centreZM = 0;
  double halfWidthM = 0, halfHeightM = 0;
};

/// Draws the arm view offscreen with legacy OpenGL (through OsMesaContext): torso, head and
/// both arms, the learner's target as a ghost and its tolerance band. No Qt; overlays (text)
/// are the caller's. The view box frames the torso, the head and both arms over their whole
/// flexion range, fitted to the image's aspect ratio.
///
/// Thread contract: as OsMesaContext. Construct, render and destroy on one thread.
class ArmRenderer {
 public:
  /// Throws OsMesaError if the GL context cannot be created (see OsMesaContext).
  ArmRenderer(const ArmModel& model, int width, int height);
  ~ArmRenderer();
  ArmRenderer(const ArmRenderer&) = delete;
  ArmRenderer& operator=(const ArmRenderer&) = delete;

  /// Draws one frame and returns it: RGBA8, width*height*4 bytes, row 0 at the top, alpha
  /// 255 everywhere. The buffer is owned by the renderer, is overwritten by the next call and
  /// lives as long as the renderer. This code allocates nothing after the first call; Mesa
  /// itself allocates (JIT-compiles) the first time it meets a new combination of options.
  const std::vector<std::uint8_t>& render(const ArmScene& scene,
                                          const ArmViewOptions& options = {});

  int width() const;
  int height() const;
  const ArmViewBox& viewBox() const;
  /// The GL renderer's name (GL_RENDERER), for logs.
  const std::string& glRenderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace acrl

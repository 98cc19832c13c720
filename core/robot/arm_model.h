#pragma once

#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace acrl {

using Vec3 = std::array<double, 3>;

/// Mass properties of one rigid link: mass, centre of mass in the link's frame, and the
/// inertia about the centre of mass in that frame's axes.
struct LinkInertial {
  double massKg = 0.0;
  Vec3 comM{};
  double ixx = 0, iyy = 0, izz = 0, ixy = 0, ixz = 0, iyz = 0;  ///< kg·m²
};

/// One arm of the Nao as the task uses it: the shoulder and the elbow's yaw hold still in
/// `posture`, only the elbow roll moves. Frames follow the Nao URDF: X forward, Y to the robot's
/// left, Z up; the zero posture has the arms pointing forwards.
struct ArmSideModel {
  Vec3 shoulderOffsetM{};        ///< torso origin -> shoulder joints
  double upperArmLengthM = 0.0;  ///< shoulder -> elbow, along the upper arm's X
  double elbowOffsetYM = 0.0;    ///< shoulder -> elbow, along Y (signed: left +, right -)
  double lowerArmLengthM = 0.0;  ///< elbow -> wrist, along X
  double handOffsetXM = 0.0;     ///< wrist -> hand point
  double handOffsetZM = 0.0;
  LinkInertial forearm;        ///< in the elbow-roll frame
  LinkInertial hand;           ///< in the wrist frame
  double elbowLowerRad = 0.0;  ///< elbow-roll limits in the robot's own convention
  double elbowUpperRad = 0.0;  ///<   (the left arm's are negative: LElbowRoll)
  double torqueLimitNm = 0.0;
  double speedLimitRadPerS = 0.0;
  double shoulderPitchRad = 0.0;  ///< held posture
  double shoulderRollRad = 0.0;
  double elbowYawRad = 0.0;
  double upperArmRadiusM = 0.02;  ///< drawing sizes
  double forearmRadiusM = 0.02;
  double handRadiusM = 0.02;

  /// +1 if positive roll flexes this elbow (the right), -1 if negative roll does (the left).
  double flexionSign() const { return elbowUpperRad > 0.0 ? 1.0 : -1.0; }
  /// The robot's elbow-roll angle for a positive flexion angle, and back.
  double rollFromFlexion(double flexionRad) const { return flexionSign() * flexionRad; }
  double flexionFromRoll(double rollRad) const { return flexionSign() * rollRad; }
};

/// The torso as it is drawn (it does not move).
struct TorsoModel {
  double massKg = 0.0;
  Vec3 sizeM{};    ///< box extents along X, Y, Z
  Vec3 centreM{};  ///< box centre in the torso frame
  double neckHeightM = 0.0;
  double headRadiusM = 0.0;
};

/// The robot description the simulation and the arm view are built from (models/*.json).
struct ArmModel {
  std::string source;  ///< citation, from the file
  TorsoModel torso;
  ArmSideModel left, right;

  /// Reads and validates a model file. Throws ArmModelError naming the file, the line, the field
  /// and the reason: missing file, malformed JSON (a member given twice included), missing or
  /// mistyped field, a value outside its plausible bounds (stated in arm_model.cc: masses 1 mg
  /// to 100 kg a link, lengths 0.1 mm to 10 m, moments of inertia 1e-12 to 100 kg m^2, angles
  /// within 2 pi, torque to 1e4 N m, speed to 1000 rad/s), or a physically invalid value (an
  /// inertia that is not positive definite or breaks the triangle inequality, lower limit >=
  /// upper limit). Every value Simbody is given has passed these checks.
  static ArmModel load(const std::filesystem::path& path);
  /// The same, from JSON text; `sourceName` stands for the file in messages.
  static ArmModel parse(const std::string& text, const std::string& sourceName);
  /// The model shipped in models/nao_arms.json (compiled in, so a run never depends on the
  /// working folder).
  static const ArmModel& nao();
};

/// A model file that cannot be used. field() is the JSON path of the offending field ("" for
/// file-level problems), line() the line it is on (0 if unknown). what() reads
/// "<file> line L, column C: <field>: <reason>".
class ArmModelError : public std::runtime_error {
 public:
  ArmModelError(const std::string& file, const std::string& field, const std::string& reason,
                int line = 0, int column = 0);
  const std::string& file() const { return m_file; }
  const std::string& field() const { return m_field; }
  const std::string& reason() const { return m_reason; }
  int line() const { return m_line; }

 private:
  std::string m_file, m_field, m_reason;
  int m_line = 0;
};

}  // namespace acrl

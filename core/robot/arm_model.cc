#include "core/robot/arm_model.h"

#include <cmath>

#include "core/io/json.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"

namespace acrl {

extern const char* const kNaoArmModelJson;  // models/nao_arms.json, compiled in (CMake)

ArmModelError::ArmModelError(const std::string& file, const std::string& field,
                             const std::string& reason, int line, int column)
    : std::runtime_error(textLocation(file, line, column) + (field.empty() ? "" : field + ": ") +
                         reason),
      m_file(file),
      m_field(field),
      m_reason(reason),
      m_line(line) {}

namespace {

// The plausible bounds of a model's values: a robot's or a person's arm, from a toy to an
// industrial one. Beyond them a value is a typing error, and Simbody would fail on it with a
// message of its own (a mass of 1e300) or simulate nonsense.
constexpr double kMinMassKg = 1e-6, kMaxLinkMassKg = 100.0, kMaxTorsoMassKg = 1000.0;
constexpr double kMinLengthM = 1e-4, kMaxLengthM = 10.0;  // lengths, radii, extents, offsets
constexpr double kMaxRadiusM = 1.0;
constexpr double kMinMomentKgM2 = 1e-12, kMaxMomentKgM2 = 100.0;
constexpr double kMaxAngleRad = 2.0 * 3.14159265358979323846;
constexpr double kMinTorqueNm = 1e-6, kMaxTorqueNm = 1e4;
constexpr double kMinSpeedRadPerS = 1e-3, kMaxSpeedRadPerS = 1000.0;

// Typed reads that name the field's JSON path, and the line it is on, in their errors.
class Reader {
 public:
  explicit Reader(std::string file) : m_file(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& reason,
                         const JsonValue* at = nullptr) const {
    throw ArmModelError(m_file, field, reason, at ? at->line() : 0, at ? at->column() : 0);
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  const JsonValue& member(const JsonValue& parent, const std::string& path,
                          const std::string& key) const {
    if (!parent.isObject()) fail(path, "expected an object", &parent);
    if (!parent.contains(key)) fail(join(path, key), "missing", &parent);
    return parent.at(key);
  }

  // A finite number in [lo, hi].
  double number(const JsonValue& parent, const std::string& path, const std::string& key, double lo,
                double hi, const char* unit) const {
    const JsonValue& v = member(parent, path, key);
    return checked(v, join(path, key), lo, hi, unit);
  }

  double checked(const JsonValue& v, const std::string& field, double lo, double hi,
                 const char* unit) const {
    if (!v.isNumber()) fail(field, "expected a number", &v);
    const double x = v.asNumber();
    if (!std::isfinite(x) || x < lo || x > hi)
      fail(field,
           std::string(lo > 0 ? "must be positive, " : "must be ") + "from " + formatDouble(lo) +
               " to " + formatDouble(hi) + " " + unit + ", not " + formatDouble(x),
           &v);
    return x;
  }

  double length(const JsonValue& parent, const std::string& path, const std::string& key) const {
    return number(parent, path, key, kMinLengthM, kMaxLengthM, "m");
  }
  double offset(const JsonValue& parent, const std::string& path, const std::string& key) const {
    return number(parent, path, key, -kMaxLengthM, kMaxLengthM, "m");
  }
  double angle(const JsonValue& parent, const std::string& path, const std::string& key) const {
    return number(parent, path, key, -kMaxAngleRad, kMaxAngleRad, "rad");
  }

  // [x, y, z], each in [lo, hi] m.
  Vec3 vec3(const JsonValue& parent, const std::string& path, const std::string& key, double lo,
            double hi) const {
    const JsonValue& v = member(parent, path, key);
    if (!v.isArray() || v.asArray().size() != 3) fail(join(path, key), "expected [x, y, z]", &v);
    Vec3 out{};
    for (std::size_t i = 0; i < 3; ++i)
      out[i] = checked(v.asArray()[i], join(path, key), lo, hi, "m");
    return out;
  }

  LinkInertial inertial(const JsonValue& parent, const std::string& path,
                        const std::string& key) const {
    const std::string p = join(path, key);
    const JsonValue& link = member(parent, path, key);
    LinkInertial out;
    out.massKg = number(link, p, "mass", kMinMassKg, kMaxLinkMassKg, "kg");
    out.comM = vec3(link, p, "com", -kMaxLengthM, kMaxLengthM);
    const JsonValue& in = member(link, p, "inertia");
    const std::string ip = p + ".inertia";
    out.ixx = number(in, ip, "xx", kMinMomentKgM2, kMaxMomentKgM2, "kg m^2");
    out.iyy = number(in, ip, "yy", kMinMomentKgM2, kMaxMomentKgM2, "kg m^2");
    out.izz = number(in, ip, "zz", kMinMomentKgM2, kMaxMomentKgM2, "kg m^2");
    out.ixy = number(in, ip, "xy", -kMaxMomentKgM2, kMaxMomentKgM2, "kg m^2");
    out.ixz = number(in, ip, "xz", -kMaxMomentKgM2, kMaxMomentKgM2, "kg m^2");
    out.iyz = number(in, ip, "yz", -kMaxMomentKgM2, kMaxMomentKgM2, "kg m^2");
    // positive definite: the leading principal minors are positive (Sylvester)
    const double m2 = out.ixx * out.iyy - out.ixy * out.ixy;
    const double m3 = out.ixx * (out.iyy * out.izz - out.iyz * out.iyz) -
                      out.ixy * (out.ixy * out.izz - out.iyz * out.ixz) +
                      out.ixz * (out.ixy * out.iyz - out.iyy * out.ixz);
    if (!(out.ixx > 0 && m2 > 0 && m3 > 0)) fail(ip, "not positive definite", &in);
    // a rigid body's principal moments obey the triangle inequality; check the diagonal's
    const double slack = 1e-12;
    if (out.ixx > out.iyy + out.izz + slack || out.iyy > out.ixx + out.izz + slack ||
        out.izz > out.ixx + out.iyy + slack)
      fail(ip, "violates the triangle inequality (no rigid body has these moments)", &in);
    return out;
  }

 private:
  std::string m_file;
};

ArmSideModel readSide(const Reader& r, const JsonValue& arms, const std::string& side) {
  const std::string p = "arms." + side;
  const JsonValue& a = r.member(arms, "arms", side);
  ArmSideModel m;
  m.shoulderOffsetM = r.vec3(a, p, "shoulderOffset", -kMaxLengthM, kMaxLengthM);
  m.upperArmLengthM = r.length(a, p, "upperArmLength");
  m.elbowOffsetYM = r.offset(a, p, "elbowOffsetY");
  m.lowerArmLengthM = r.length(a, p, "lowerArmLength");
  m.handOffsetXM = r.length(a, p, "handOffsetX");
  m.handOffsetZM = r.offset(a, p, "handOffsetZ");
  m.forearm = r.inertial(a, p, "forearm");
  m.hand = r.inertial(a, p, "hand");
  const JsonValue& roll = r.member(a, p, "elbowRoll");
  const std::string rp = p + ".elbowRoll";
  m.elbowLowerRad = r.angle(roll, rp, "lower");
  m.elbowUpperRad = r.angle(roll, rp, "upper");
  if (!(m.elbowLowerRad < m.elbowUpperRad))
    r.fail(rp, "lower limit must be below the upper limit", &roll);
  if (m.elbowLowerRad < 0.0 && m.elbowUpperRad > 0.0)
    r.fail(rp, "the range must lie on one side of 0 (flexion is one direction)", &roll);
  m.torqueLimitNm = r.number(roll, rp, "torqueLimit", kMinTorqueNm, kMaxTorqueNm, "N m");
  m.speedLimitRadPerS =
      r.number(roll, rp, "speedLimit", kMinSpeedRadPerS, kMaxSpeedRadPerS, "rad/s");
  const JsonValue& posture = r.member(a, p, "posture");
  m.shoulderPitchRad = r.angle(posture, p + ".posture", "shoulderPitch");
  m.shoulderRollRad = r.angle(posture, p + ".posture", "shoulderRoll");
  m.elbowYawRad = r.angle(posture, p + ".posture", "elbowYaw");
  const JsonValue& radius = r.member(a, p, "limbRadius");
  const std::string lp = p + ".limbRadius";
  m.upperArmRadiusM = r.number(radius, lp, "upperArm", kMinLengthM, kMaxRadiusM, "m");
  m.forearmRadiusM = r.number(radius, lp, "forearm", kMinLengthM, kMaxRadiusM, "m");
  m.handRadiusM = r.number(radius, lp, "hand", kMinLengthM, kMaxRadiusM, "m");
  return m;
}

}  // namespace

ArmModel ArmModel::parse(const std::string& text, const std::string& sourceName) {
  JsonValue root;
  try {
    root = parseJson(text);  // a member given twice is refused here, with both lines
  } catch (const JsonError& e) {
    throw ArmModelError(sourceName, "", std::string("malformed JSON: ") + e.what());
  }
  const Reader r(sourceName);
  if (!root.isObject()) r.fail("", "expected a JSON object", &root);
  const JsonValue& format = r.member(root, "", "format");
  if (!format.isString() || format.asString() != "acrl-arm-model")
    r.fail("format", "expected \"acrl-arm-model\"", &format);
  const JsonValue& version = r.member(root, "", "version");
  if (!version.isNumber() || version.asNumber() != 1.0)
    r.fail("version", "only version 1 is known", &version);

  ArmModel model;
  const JsonValue& source = r.member(root, "", "source");
  if (!source.isString()) r.fail("source", "expected a string", &source);
  model.source = source.asString();

  const JsonValue& torso = r.member(root, "", "torso");
  model.torso.massKg = r.number(torso, "torso", "mass", kMinMassKg, kMaxTorsoMassKg, "kg");
  model.torso.sizeM = r.vec3(torso, "torso", "size", kMinLengthM, kMaxLengthM);
  model.torso.centreM = r.vec3(torso, "torso", "centre", -kMaxLengthM, kMaxLengthM);
  model.torso.neckHeightM = r.length(torso, "torso", "neckHeight");
  model.torso.headRadiusM = r.number(torso, "torso", "headRadius", kMinLengthM, kMaxRadiusM, "m");

  const JsonValue& arms = r.member(root, "", "arms");
  model.right = readSide(r, arms, "right");
  model.left = readSide(r, arms, "left");
  if (model.right.flexionSign() < 0)
    r.fail("arms.right.elbowRoll", "the right elbow flexes with positive roll",
           &arms.at("right").at("elbowRoll"));
  if (model.left.flexionSign() > 0)
    r.fail("arms.left.elbowRoll", "the left elbow flexes with negative roll",
           &arms.at("left").at("elbowRoll"));
  return model;
}

ArmModel ArmModel::load(const std::filesystem::path& path) {
  std::string text;
  try {
    text = readTextFile(path);
  } catch (const FileError& e) {
    throw ArmModelError(path.string(), "", std::string("cannot be read (") + e.what() + ")");
  }
  return parse(text, path.string());
}

const ArmModel& ArmModel::nao() {
  static const ArmModel model = parse(kNaoArmModelJson, "models/nao_arms.json (built in)");
  return model;
}

}  // namespace acrl

#include "core/robot/arm_model.h"

#include <cmath>

#include "core/io/json.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"

namespace acrl {

extern const char* const kNaoArmModelJson;  // models/nao_arms.json, compiled in (CMake)

ArmModelError::ArmModelError(const std::string& file, const std::string& field,
                             const std::string& reason)
    : std::runtime_error(file + (field.empty() ? "" : ": " + field) + ": " + reason),
      m_file(file), m_field(field), m_reason(reason) {}

namespace {

// Typed reads that name the field's JSON path in their errors.
class Reader {
 public:
  explicit Reader(std::string file) : m_file(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
    throw ArmModelError(m_file, field, reason);
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  const JsonValue& member(const JsonValue& parent, const std::string& path,
                          const std::string& key) const {
    if (!parent.isObject()) fail(path, "expected an object");
    if (!parent.contains(key)) fail(join(path, key), "missing");
    return parent.at(key);
  }

  double number(const JsonValue& parent, const std::string& path, const std::string& key) const {
    const JsonValue& v = member(parent, path, key);
    if (!v.isNumber()) fail(join(path, key), "expected a number");
    return v.asNumber();
  }

  double positive(const JsonValue& parent, const std::string& path, const std::string& key) const {
    const double v = number(parent, path, key);
    if (!(v > 0.0)) fail(join(path, key), "must be positive, not " + formatDouble(v));
    return v;
  }

  Vec3 vec3(const JsonValue& parent, const std::string& path, const std::string& key) const {
    const JsonValue& v = member(parent, path, key);
    if (!v.isArray() || v.asArray().size() != 3) fail(join(path, key), "expected [x, y, z]");
    Vec3 out{};
    for (std::size_t i = 0; i < 3; ++i) {
      if (!v.asArray()[i].isNumber()) fail(join(path, key), "expected numbers");
      out[i] = v.asArray()[i].asNumber();
    }
    return out;
  }

  LinkInertial inertial(const JsonValue& parent, const std::string& path,
                        const std::string& key) const {
    const std::string p = join(path, key);
    const JsonValue& link = member(parent, path, key);
    LinkInertial out;
    out.massKg = positive(link, p, "mass");
    out.comM = vec3(link, p, "com");
    const JsonValue& in = member(link, p, "inertia");
    const std::string ip = p + ".inertia";
    out.ixx = number(in, ip, "xx");
    out.iyy = number(in, ip, "yy");
    out.izz = number(in, ip, "zz");
    out.ixy = number(in, ip, "xy");
    out.ixz = number(in, ip, "xz");
    out.iyz = number(in, ip, "yz");
    // positive definite: the leading principal minors are positive (Sylvester)
    const double m2 = out.ixx * out.iyy - out.ixy * out.ixy;
    const double m3 = out.ixx * (out.iyy * out.izz - out.iyz * out.iyz) -
                      out.ixy * (out.ixy * out.izz - out.iyz * out.ixz) +
                      out.ixz * (out.ixy * out.iyz - out.iyy * out.ixz);
    if (!(out.ixx > 0 && m2 > 0 && m3 > 0)) fail(ip, "not positive definite");
    // a rigid body's principal moments obey the triangle inequality; check the diagonal's
    const double slack = 1e-12;
    if (out.ixx > out.iyy + out.izz + slack || out.iyy > out.ixx + out.izz + slack ||
        out.izz > out.ixx + out.iyy + slack)
      fail(ip, "violates the triangle inequality (no rigid body has these moments)");
    return out;
  }

 private:
  std::string m_file;
};

ArmSideModel readSide(const Reader& r, const JsonValue& arms, const std::string& side) {
  const std::string p = "arms." + side;
  const JsonValue& a = r.member(arms, "arms", side);
  ArmSideModel m;
  m.shoulderOffsetM = r.vec3(a, p, "shoulderOffset");
  m.upperArmLengthM = r.positive(a, p, "upperArmLength");
  m.elbowOffsetYM = r.number(a, p, "elbowOffsetY");
  m.lowerArmLengthM = r.positive(a, p, "lowerArmLength");
  m.handOffsetXM = r.positive(a, p, "handOffsetX");
  m.handOffsetZM = r.number(a, p, "handOffsetZ");
  m.forearm = r.inertial(a, p, "forearm");
  m.hand = r.inertial(a, p, "hand");
  const JsonValue& roll = r.member(a, p, "elbowRoll");
  const std::string rp = p + ".elbowRoll";
  m.elbowLowerRad = r.number(roll, rp, "lower");
  m.elbowUpperRad = r.number(roll, rp, "upper");
  if (!(m.elbowLowerRad < m.elbowUpperRad))
    r.fail(rp, "lower limit must be below the upper limit");
  if (m.elbowLowerRad < 0.0 && m.elbowUpperRad > 0.0)
    r.fail(rp, "the range must lie on one side of 0 (flexion is one direction)");
  m.torqueLimitNm = r.positive(roll, rp, "torqueLimit");
  m.speedLimitRadPerS = r.positive(roll, rp, "speedLimit");
  const JsonValue& posture = r.member(a, p, "posture");
  m.shoulderPitchRad = r.number(posture, p + ".posture", "shoulderPitch");
  m.shoulderRollRad = r.number(posture, p + ".posture", "shoulderRoll");
  m.elbowYawRad = r.number(posture, p + ".posture", "elbowYaw");
  const JsonValue& radius = r.member(a, p, "limbRadius");
  m.upperArmRadiusM = r.positive(radius, p + ".limbRadius", "upperArm");
  m.forearmRadiusM = r.positive(radius, p + ".limbRadius", "forearm");
  m.handRadiusM = r.positive(radius, p + ".limbRadius", "hand");
  return m;
}

}  // namespace

ArmModel ArmModel::parse(const std::string& text, const std::string& sourceName) {
  JsonValue root;
  try {
    root = parseJson(text);
  } catch (const JsonError& e) {
    throw ArmModelError(sourceName, "", std::string("malformed JSON: ") + e.what());
  }
  const Reader r(sourceName);
  if (!root.isObject()) r.fail("", "expected a JSON object");
  const JsonValue& format = r.member(root, "", "format");
  if (!format.isString() || format.asString() != "acrl-arm-model")
    r.fail("format", "expected \"acrl-arm-model\"");
  if (r.number(root, "", "version") != 1.0) r.fail("version", "only version 1 is known");

  ArmModel model;
  const JsonValue& source = r.member(root, "", "source");
  if (!source.isString()) r.fail("source", "expected a string");
  model.source = source.asString();

  const JsonValue& torso = r.member(root, "", "torso");
  model.torso.massKg = r.positive(torso, "torso", "mass");
  model.torso.sizeM = r.vec3(torso, "torso", "size");
  for (double s : model.torso.sizeM)
    if (!(s > 0.0)) r.fail("torso.size", "extents must be positive");
  model.torso.centreM = r.vec3(torso, "torso", "centre");
  model.torso.neckHeightM = r.positive(torso, "torso", "neckHeight");
  model.torso.headRadiusM = r.positive(torso, "torso", "headRadius");

  const JsonValue& arms = r.member(root, "", "arms");
  model.right = readSide(r, arms, "right");
  model.left = readSide(r, arms, "left");
  if (model.right.flexionSign() < 0) r.fail("arms.right.elbowRoll", "the right elbow flexes with positive roll");
  if (model.left.flexionSign() > 0) r.fail("arms.left.elbowRoll", "the left elbow flexes with negative roll");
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

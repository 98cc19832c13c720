#include "core/render/arm_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/render/osmesa_context.h"

namespace acrl {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSlices = 32;           // around each limb, the head and the eyes
constexpr int kCapStacks = 8;         // per hemisphere
constexpr int kBandSegments = 24;     // along the band's arc
constexpr double kGhostScale = 1.15;  // the ghost is a shell around the arm: visible when matched
constexpr double kCameraX = 1.0;      // in front of the robot, looking along -X
constexpr double kMarginFraction = 0.06;
constexpr double kTorsoRounding = 0.3;  // edge radius, as a fraction of the smallest extent

constexpr Rgb kEyeColour{0.16f, 0.20f, 0.28f};
constexpr Rgba kBandEdgeColour{0.10f, 0.55f, 0.18f, 0.85f};

// A run of the shared index array, drawn as GL_TRIANGLES.
struct MeshRange {
  GLsizei first = 0;
  GLsizei count = 0;
};

// Builds meshes into one interleaved array (position xyz, normal xyz) and one index array,
// so that a frame sets the vertex pointers once.
class MeshBuilder {
 public:
  MeshBuilder(std::vector<float>& vertices, std::vector<GLuint>& indices)
      : m_vertices(vertices), m_indices(indices) {}

  // A capsule of radius r around the segment a -> b; a sphere when a == b.
  MeshRange capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
    const MeshRange range = begin();
    const double length = (b - a).norm();
    const Eigen::Vector3d w =
        length > 1e-12 ? Eigen::Vector3d((b - a) / length) : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d helper =
        std::abs(w.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d u = w.cross(helper).normalized();
    const Eigen::Vector3d v = w.cross(u);  // u × v = w: rings run counter-clockwise about w
    const GLuint base = vertexCount();
    int rings = 0;
    for (int end = 0; end < 2; ++end) {
      for (int k = 0; k <= kCapStacks; ++k) {
        const double theta = (end == 0 ? -0.5 * kPi : 0.0) + 0.5 * kPi * k / kCapStacks;
        const double axial = std::sin(theta), radial = std::cos(theta);
        const Eigen::Vector3d centre = a + w * (end == 0 ? 0.0 : length);
        for (int j = 0; j < kSlices; ++j) {
          const double phi = 2.0 * kPi * j / kSlices;
          const Eigen::Vector3d n = axial * w + radial * (std::cos(phi) * u + std::sin(phi) * v);
          vertex(centre + r * n, n);
        }
        ++rings;
      }
    }
    wrappedGrid(base, rings, kSlices);
    return end(range);
  }

  // Two triangles per cell of a rows x columns vertex grid starting at `base`, whose columns
  // wrap round (the last joins the first), in the winding the meshes use.
  void wrappedGrid(GLuint base, int rows, int columns) {
    for (int row = 0; row + 1 < rows; ++row) {
      for (int col = 0; col < columns; ++col) {
        const int col1 = (col + 1) % columns;
        const GLuint p00 = base + static_cast<GLuint>(row * columns + col);
        const GLuint p01 = base + static_cast<GLuint>(row * columns + col1);
        const GLuint p11 = base + static_cast<GLuint>((row + 1) * columns + col1);
        const GLuint p10 = base + static_cast<GLuint>((row + 1) * columns + col);
        m_indices.insert(m_indices.end(), {p00, p01, p11, p00, p11, p10});
      }
    }
  }

  // An axis-aligned box with edges and corners rounded to radius r: a sphere split into
  // octants and pushed apart, plus flat top and bottom caps. Counter-clockwise from outside.
  MeshRange roundedBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double r) {
    const MeshRange range = begin();
    const Eigen::Vector3d inner = (0.5 * size - Eigen::Vector3d::Constant(r)).cwiseMax(0.0);
    constexpr int kQuarter = 6;  // samples per quarter circle
    constexpr int kColumns = 4 * (kQuarter + 1), kRows = 2 * (kQuarter + 1);
    constexpr std::array<std::array<double, 2>, 4> kQuadrantSigns{
        {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}};  // (x, y) signs as the longitude goes round
    const GLuint base = vertexCount();
    for (int row = 0; row < kRows; ++row) {
      const int half = row / (kQuarter + 1);
      const double theta = 0.5 * kPi * ((row % (kQuarter + 1)) / double(kQuarter) - 1 + half);
      const double sz = half == 0 ? -1.0 : 1.0;
      for (int col = 0; col < kColumns; ++col) {
        const int q = col / (kQuarter + 1);
        const double phi = 0.5 * kPi * (q + (col % (kQuarter + 1)) / double(kQuarter));
        const Eigen::Vector3d n(std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi),
                                std::sin(theta));
        const Eigen::Vector3d corner(kQuadrantSigns[q][0] * inner.x(),
                                     kQuadrantSigns[q][1] * inner.y(), sz * inner.z());
        vertex(centre + corner + r * n, n);
      }
    }
    wrappedGrid(base, kRows, kColumns);
    for (double sz : {1.0, -1.0}) {
      const GLuint cap = vertexCount();
      for (const auto& signs : kQuadrantSigns)
        vertex(centre + Eigen::Vector3d(signs[0] * inner.x(), signs[1] * inner.y(),
                                        sz * (inner.z() + r)),
               Eigen::Vector3d(0.0, 0.0, sz));
      if (sz > 0)
        m_indices.insert(m_indices.end(), {cap, cap + 1, cap + 2, cap, cap + 2, cap + 3});
      else
        m_indices.insert(m_indices.end(), {cap, cap + 2, cap + 1, cap, cap + 3, cap + 2});
    }
    return end(range);
  }

 private:
  MeshRange begin() const { return {static_cast<GLsizei>(m_indices.size()), 0}; }
  MeshRange end(MeshRange range) const {
    range.count = static_cast<GLsizei>(m_indices.size()) - range.first;
    return range;
  }
  GLuint vertexCount() const { return static_cast<GLuint>(m_vertices.size() / 6); }
  void vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    m_vertices.insert(m_vertices.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()),
                                         static_cast<float>(p.z()), static_cast<float>(n.x()),
                                         static_cast<float>(n.y()), static_cast<float>(n.z())});
  }

  std::vector<float>& m_vertices;
  std::vector<GLuint>& m_indices;
};

// The drawn links of one arm, each in its own frame (ArmFrames).
struct ArmMeshes {
  MeshRange upperArm, forearm, hand;
};

// The forearm and hand; the upper arm too unless `lowerOnly` (the ghost).
ArmMeshes buildArm(MeshBuilder& builder, const ArmSideModel& side, double scale, bool lowerOnly) {
  ArmMeshes m;
  if (!lowerOnly)
    m.upperArm = builder.capsule(Eigen::Vector3d::Zero(), elbowJointFrame(side).translation(),
                                 side.upperArmRadiusM * scale);
  m.forearm =
      builder.capsule(Eigen::Vector3d::Zero(), Eigen::Vector3d(side.lowerArmLengthM, 0.0, 0.0),
                      side.forearmRadiusM * scale);
  m.hand = builder.capsule(Eigen::Vector3d::Zero(),
                           Eigen::Vector3d(side.handOffsetXM, 0.0, side.handOffsetZM),
                           side.handRadiusM * scale);
  return m;
}

double flexionMin(const ArmSideModel& s) {
  return std::min(s.flexionFromRoll(s.elbowLowerRad), s.flexionFromRoll(s.elbowUpperRad));
}
double flexionMax(const ArmSideModel& s) {
  return std::max(s.flexionFromRoll(s.elbowLowerRad), s.flexionFromRoll(s.elbowUpperRad));
}

// The Y-Z rectangle holding the torso, the head and both arms over their flexion range
// (ghost included), with a margin, widened to the image's aspect ratio.
ArmViewBox frameModel(const ArmModel& model, int width, int height) {
  double yMin = 1e9, yMax = -1e9, zMin = 1e9, zMax = -1e9;
  auto add = [&](const Eigen::Vector3d& p, double r) {
    yMin = std::min(yMin, p.y() - r);
    yMax = std::max(yMax, p.y() + r);
    zMin = std::min(zMin, p.z() - r);
    zMax = std::max(zMax, p.z() + r);
  };
  const TorsoModel& t = model.torso;
  add({0.0, t.centreM[1], t.centreM[2]}, 0.0);
  add({0.0, t.centreM[1] - 0.5 * t.sizeM[1], t.centreM[2] - 0.5 * t.sizeM[2]}, 0.0);
  add({0.0, t.centreM[1] + 0.5 * t.sizeM[1], t.centreM[2] + 0.5 * t.sizeM[2]}, 0.0);
  add({0.0, 0.0, t.neckHeightM + t.headRadiusM}, t.headRadiusM);
  for (const ArmSideModel* side : {&model.left, &model.right}) {
    const double r =
        kGhostScale * std::max({side->upperArmRadiusM, side->forearmRadiusM, side->handRadiusM});
    constexpr int kSamples = 48;
    for (int i = 0; i <= kSamples; ++i) {
      const double f = flexionMin(*side) + (flexionMax(*side) - flexionMin(*side)) * i / kSamples;
      const ArmFrames fr = armFrames(*side, f);
      const std::array<Eigen::Vector3d, 4> points{fr.upperArm.translation(), fr.elbow(), fr.wrist(),
                                                  fr.handPoint};
      for (const Eigen::Vector3d& p : points) add(p, r);
    }
  }
  const double margin = kMarginFraction * std::max(yMax - yMin, zMax - zMin);
  const double aspect = static_cast<double>(width) / height;
  ArmViewBox box;
  box.centreYM = 0.5 * (yMin + yMax);
  box.centreZM = 0.5 * (zMin + zMax);
  box.halfWidthM = std::max(0.5 * (yMax - yMin) + margin, (0.5 * (zMax - zMin) + margin) * aspect);
  box.halfHeightM = box.halfWidthM / aspect;
  return box;
}

}  // namespace

struct ArmRenderer::Impl {
  Impl(const ArmModel& m, int width, int height)
      : model(m), context(width, height), view(frameModel(m, width, height)) {
    MeshBuilder builder(vertices, indices);
    const TorsoModel& t = model.torso;
    const Eigen::Vector3d torsoCentre(t.centreM[0], t.centreM[1], t.centreM[2]);
    const Eigen::Vector3d torsoSize(t.sizeM[0], t.sizeM[1], t.sizeM[2]);
    torso = builder.roundedBox(torsoCentre, torsoSize, kTorsoRounding * torsoSize.minCoeff());
    const Eigen::Vector3d headCentre(t.centreM[0], 0.0, t.neckHeightM + t.headRadiusM);
    neck = builder.capsule(Eigen::Vector3d(t.centreM[0], 0.0, t.centreM[2] + 0.5 * t.sizeM[2]),
                           headCentre, 0.35 * t.headRadiusM);
    head = builder.capsule(headCentre, headCentre, t.headRadiusM);
    for (double side : {1.0, -1.0}) {
      // Two dark eyes on the face, so the view reads as "facing you".
      const double az = 0.42, el = 0.08;
      const Eigen::Vector3d dir(std::cos(el) * std::cos(az), side * std::cos(el) * std::sin(az),
                                std::sin(el));
      const MeshRange eye =
          builder.capsule(headCentre + 0.86 * t.headRadiusM * dir,
                          headCentre + 0.86 * t.headRadiusM * dir, 0.2 * t.headRadiusM);
      (side > 0 ? eyeLeft : eyeRight) = eye;
    }
    left = buildArm(builder, model.left, 1.0, false);
    right = buildArm(builder, model.right, 1.0, false);
    ghost = buildArm(builder, model.left, kGhostScale, true);
    const ArmSideModel& l = model.left;
    bandRadiusM = l.lowerArmLengthM + std::hypot(l.handOffsetXM, l.handOffsetZM);
    elbowJoint = shoulderFrame(l) * elbowJointFrame(l);
  }

  void drawMesh(const MeshRange& mesh) const {
    context.gl().drawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT,
                              indices.data() + mesh.first);
  }
  void drawAt(const Eigen::Isometry3d& frame, const MeshRange& mesh) const {
    const GlApi& gl = context.gl();
    gl.pushMatrix();
    gl.multMatrixd(frame.matrix().data());
    drawMesh(mesh);
    gl.popMatrix();
  }
  void colour(const Rgb& c) const { context.gl().color4f(c.r, c.g, c.b, 1.0f); }
  void colour(const Rgba& c) const { context.gl().color4f(c.r, c.g, c.b, c.a); }
  // the forearm and hand of `meshes` at `frames`: the trainer's, the learner's and the ghost
  void drawLowerArm(const ArmFrames& frames, const ArmMeshes& meshes) const {
    drawAt(frames.forearm, meshes.forearm);
    drawAt(frames.hand, meshes.hand);
  }

  void setUpFrame(const ArmViewOptions& options) const;
  void drawBand(double targetRad, double thresholdRad);

  ArmModel model;
  OsMesaContext context;
  ArmViewBox view;
  std::vector<float> vertices;  // static meshes: xyz, normal
  std::vector<GLuint> indices;
  MeshRange torso, neck, head, eyeLeft, eyeRight;
  ArmMeshes left, right, ghost;
  double bandRadiusM = 0.0;
  Eigen::Isometry3d elbowJoint;  // torso -> the learner's elbow-roll joint, before the roll
  std::array<float, 3 * (kBandSegments + 2)> band{};  // triangle fan, rebuilt each frame
};

void ArmRenderer::Impl::setUpFrame(const ArmViewOptions& options) const {
  const GlApi& gl = context.gl();
  gl.viewport(0, 0, context.width(), context.height());
  gl.clearColor(options.background.r, options.background.g, options.background.b, 1.0f);
  gl.clearDepth(1.0);
  gl.clearStencil(0);
  gl.depthMask(GL_TRUE);  // glClear honours the write masks
  gl.stencilMask(0xff);
  gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  gl.matrixMode(GL_PROJECTION);
  gl.loadIdentity();
  if (options.mirror) gl.scaled(-1.0, 1.0, 1.0);
  gl.ortho(-view.halfWidthM, view.halfWidthM, -view.halfHeightM, view.halfHeightM, kCameraX - 0.5,
           kCameraX + 0.5);
  gl.matrixMode(GL_MODELVIEW);
  gl.loadIdentity();
  // Lights are fixed to the camera: a key light from the upper left, a weaker fill from the
  // right (eye space: x right, y up, z toward the viewer; w = 0 makes them directional).
  const GLfloat ambient[] = {0.22f, 0.22f, 0.22f, 1.0f};
  const GLfloat keyDir[] = {-0.35f, 0.55f, 1.0f, 0.0f};
  const GLfloat keyDiffuse[] = {0.75f, 0.75f, 0.75f, 1.0f};
  const GLfloat keySpecular[] = {0.35f, 0.35f, 0.35f, 1.0f};
  const GLfloat fillDir[] = {0.7f, -0.15f, 0.6f, 0.0f};
  const GLfloat fillDiffuse[] = {0.28f, 0.28f, 0.30f, 1.0f};
  const GLfloat none[] = {0.0f, 0.0f, 0.0f, 1.0f};
  gl.lightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  gl.lightfv(GL_LIGHT0, GL_POSITION, keyDir);
  gl.lightfv(GL_LIGHT0, GL_DIFFUSE, keyDiffuse);
  gl.lightfv(GL_LIGHT0, GL_SPECULAR, keySpecular);
  gl.lightfv(GL_LIGHT0, GL_AMBIENT, none);
  gl.lightfv(GL_LIGHT1, GL_POSITION, fillDir);
  gl.lightfv(GL_LIGHT1, GL_DIFFUSE, fillDiffuse);
  gl.lightfv(GL_LIGHT1, GL_SPECULAR, none);
  gl.lightfv(GL_LIGHT1, GL_AMBIENT, none);
  gl.enable(GL_LIGHT0);
  gl.enable(GL_LIGHT1);
  const GLfloat specular[] = {0.3f, 0.3f, 0.3f, 1.0f};
  gl.materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  gl.materialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
  gl.colorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  gl.enable(GL_COLOR_MATERIAL);
  if (options.lighting)
    gl.enable(GL_LIGHTING);
  else
    gl.disable(GL_LIGHTING);
  gl.shadeModel(GL_SMOOTH);

  // World: torso frame -> eye (x_e = Y, y_e = Z, z_e = X - camera), column-major.
  const GLdouble viewMatrix[16] = {
      0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, -view.centreYM, -view.centreZM, -kCameraX, 1};
  gl.loadMatrixd(viewMatrix);

  gl.enable(GL_DEPTH_TEST);
  gl.depthFunc(GL_LESS);
  gl.enable(GL_CULL_FACE);
  gl.cullFace(GL_BACK);
  gl.frontFace(options.mirror ? GL_CW : GL_CCW);  // mirroring reverses the winding
  gl.disable(GL_BLEND);
  gl.disable(GL_STENCIL_TEST);
  // Blending leaves the destination alpha at 1, so the image stays opaque.
  gl.blendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);

  gl.enableClientState(GL_VERTEX_ARRAY);
  gl.enableClientState(GL_NORMAL_ARRAY);
  gl.vertexPointer(3, GL_FLOAT, 6 * sizeof(float), vertices.data());
  gl.normalPointer(GL_FLOAT, 6 * sizeof(float), vertices.data() + 3);
}

void ArmRenderer::Impl::drawBand(double targetRad, double thresholdRad) {
  const GlApi& gl = context.gl();
  const ArmSideModel& l = model.left;
  const Eigen::Vector3d centre = elbowJoint.translation();
  auto put = [&](int i, const Eigen::Vector3d& p) {
    band[3 * i] = static_cast<float>(p.x());
    band[3 * i + 1] = static_cast<float>(p.y());
    band[3 * i + 2] = static_cast<float>(p.z());
  };
  put(0, centre);
  for (int i = 0; i <= kBandSegments; ++i) {
    const double f = targetRad - thresholdRad + 2.0 * thresholdRad * i / kBandSegments;
    const double roll = l.rollFromFlexion(f);
    put(i + 1, centre + bandRadiusM * (elbowJoint.linear() *
                                       Eigen::Vector3d(std::cos(roll), std::sin(roll), 0.0)));
  }
  // An overlay in the arm's plane: seen from either side and never hidden by the torso (the
  // forearm swings across the torso's front face).
  gl.disable(GL_LIGHTING);
  gl.disable(GL_CULL_FACE);
  gl.disable(GL_DEPTH_TEST);
  gl.disableClientState(GL_NORMAL_ARRAY);
  gl.vertexPointer(3, GL_FLOAT, 0, band.data());
  colour(kBandColour);
  gl.drawArrays(GL_TRIANGLE_FAN, 0, kBandSegments + 2);
  colour(kBandEdgeColour);  // a thin outline, so a narrow band still reads as a wedge
  gl.drawArrays(GL_LINE_LOOP, 0, kBandSegments + 2);
  gl.vertexPointer(3, GL_FLOAT, 6 * sizeof(float), vertices.data());
  gl.enableClientState(GL_NORMAL_ARRAY);
  gl.enable(GL_DEPTH_TEST);
  gl.enable(GL_CULL_FACE);
}

ArmRenderer::ArmRenderer(const ArmModel& model, int width, int height)
    : m_impl(std::make_unique<Impl>(model, width, height)) {}

ArmRenderer::~ArmRenderer() = default;

const std::vector<std::uint8_t>& ArmRenderer::render(const ArmScene& scene,
                                                     const ArmViewOptions& options) {
  Impl& d = *m_impl;
  d.context.makeCurrent();
  const GlApi& gl = d.context.gl();
  d.setUpFrame(options);

  const ArmFrames left =
      scene.leftFrames ? *scene.leftFrames : armFrames(d.model.left, scene.leftFlexionRad);
  const ArmFrames right =
      scene.rightFrames ? *scene.rightFrames : armFrames(d.model.right, scene.rightFlexionRad);
  const Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();

  d.colour(kBodyColour);
  d.drawAt(torso, d.torso);
  d.drawAt(torso, d.neck);
  d.drawAt(torso, d.head);
  d.colour(kEyeColour);
  d.drawAt(torso, d.eyeLeft);
  d.drawAt(torso, d.eyeRight);
  d.colour(kUpperArmColour);
  d.drawAt(left.upperArm, d.left.upperArm);
  d.drawAt(right.upperArm, d.right.upperArm);
  d.colour(kTrainerColour);
  d.drawLowerArm(right, d.right);

  // The learner's forearm and hand mark stencil bit 0: the overlays never cover them.
  gl.enable(GL_STENCIL_TEST);
  gl.stencilMask(0x1);
  gl.stencilFunc(GL_ALWAYS, 0x1, 0x1);
  gl.stencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  d.colour(kLearnerColour);
  d.drawLowerArm(left, d.left);

  gl.enable(GL_BLEND);
  gl.depthMask(GL_FALSE);
  if (options.ghost) {
    // After everything opaque, depth-tested, no depth writes; stencil bit 1 blends each pixel
    // once where the forearm and hand shells overlap at the wrist.
    const ArmFrames target = armFrames(d.model.left, scene.targetFlexionRad);
    gl.stencilMask(0x2);
    gl.stencilFunc(GL_EQUAL, 0x0, 0x3);
    gl.stencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    d.colour(kGhostColour);
    d.drawLowerArm(target, d.ghost);
  }
  if (options.band) {
    gl.stencilMask(0x0);
    gl.stencilFunc(GL_EQUAL, 0x0, 0x1);
    d.drawBand(scene.targetFlexionRad, scene.thresholdRad);
  }
  gl.depthMask(GL_TRUE);
  gl.disable(GL_BLEND);
  gl.disable(GL_STENCIL_TEST);

  d.context.finish();
  return d.context.pixels();
}

int ArmRenderer::width() const { return m_impl->context.width(); }
int ArmRenderer::height() const { return m_impl->context.height(); }
const ArmViewBox& ArmRenderer::viewBox() const { return m_impl->view; }
const std::string& ArmRenderer::glRenderer() const { return m_impl->context.renderer(); }

}  // namespace acrl

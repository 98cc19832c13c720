// OsMesaContext and ArmRenderer: a live context, a drawn image, the learner arm where an
// independent ray cast of the kinematics puts it, mirror, ghost and band, and a golden image.
// ACRL_UPDATE_GOLDEN=1 rewrites tests/render/data/golden_*.pam. Several tests leave their
// frames as .ppm under <temp>/acrl-render-preview for a person to look at.
#include "core/render/arm_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/render/osmesa_context.h"
#include "core/robot/arm_kinematics.h"

// Counts operator new on a thread while that thread asks for it (NoAllocationOnce...). Not
// under AddressSanitizer, whose own operator new variants would then pair with this delete.
#if defined(__SANITIZE_ADDRESS__)
#define ACRL_COUNT_ALLOCATIONS 0
#else
#define ACRL_COUNT_ALLOCATIONS 1
#endif
namespace {
thread_local bool t_countAllocations = false;
std::atomic<long> g_allocations{0};
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// Leaks inside Mesa itself, not ours: see tests/sanitizers/lsan.supp.
extern "C" const char* __lsan_default_suppressions() {
  return
#include "lsan_suppressions.inc"
      ;
}
#endif

#if ACRL_COUNT_ALLOCATIONS
// GCC pairs the inlined replacement delete's free() with the new-expression, not with the
// malloc() below, and warns; the pair is malloc/free throughout.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (t_countAllocations) ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
#endif

namespace acrl {
namespace {

namespace fs = std::filesystem;
using Pixels = std::vector<std::uint8_t>;

constexpr int kW = 320;
constexpr int kH = 240;

const ArmModel& nao() { return ArmModel::nao(); }

// --- image files (no Qt): PAM (RGBA) for the golden image, PPM (RGB) for previews ---------

void writePam(const fs::path& path, int w, int h, const Pixels& rgba) {
  std::ofstream out(path, std::ios::binary);
  out << "P7\nWIDTH " << w << "\nHEIGHT " << h << "\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\n"
      << "ENDHDR\n";
  out.write(reinterpret_cast<const char*>(rgba.data()), static_cast<std::streamsize>(rgba.size()));
}

bool readPam(const fs::path& path, int& w, int& h, Pixels& rgba) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string line;
  int depth = 0, maxval = 0;
  w = h = 0;
  while (std::getline(in, line) && line != "ENDHDR") {
    std::istringstream fields(line);
    std::string key;
    fields >> key;
    if (key == "WIDTH") fields >> w;
    if (key == "HEIGHT") fields >> h;
    if (key == "DEPTH") fields >> depth;
    if (key == "MAXVAL") fields >> maxval;
  }
  if (depth != 4 || maxval != 255 || w <= 0 || h <= 0) return false;
  rgba.resize(static_cast<std::size_t>(w) * h * 4);
  in.read(reinterpret_cast<char*>(rgba.data()), static_cast<std::streamsize>(rgba.size()));
  return static_cast<std::size_t>(in.gcount()) == rgba.size();
}

void writePreview(const std::string& name, int w, int h, const Pixels& rgba) {
  const fs::path dir = fs::temp_directory_path() / "acrl-render-preview";
  std::error_code ec;
  fs::create_directories(dir, ec);
  std::ofstream out(dir / (name + ".ppm"), std::ios::binary);
  out << "P6\n" << w << " " << h << "\n255\n";
  for (std::size_t i = 0; i < rgba.size(); i += 4)
    out.write(reinterpret_cast<const char*>(&rgba[i]), 3);
}

// --- colours ----------------------------------------------------------------------------

using Rgb8 = std::array<int, 3>;

int level(float c) { return static_cast<int>(std::lround(c * 255.0f)); }
Rgb8 rgb8(const Rgb& c) { return {level(c.r), level(c.g), level(c.b)}; }
// src over dst, as the renderer blends (8-bit destination).
Rgb8 over(const Rgba& src, const Rgb8& dst) {
  auto mix = [&](float s, int d) {
    return static_cast<int>(std::lround(s * 255.0f * src.a + d * (1.0f - src.a)));
  };
  return {mix(src.r, dst[0]), mix(src.g, dst[1]), mix(src.b, dst[2])};
}

bool near(const Pixels& img, std::size_t pixel, const Rgb8& c, int tolerance) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(img[4 * pixel + k] - c[k]) > tolerance) return false;
  return true;
}

int countNear(const Pixels& img, const Rgb8& c, int tolerance = 3) {
  int n = 0;
  for (std::size_t p = 0; p < img.size() / 4; ++p) n += near(img, p, c, tolerance);
  return n;
}

struct Centroid {
  double x = 0, y = 0;
  int count = 0;
};

Centroid centroidOf(const std::vector<bool>& mask, int w) {
  Centroid c;
  for (std::size_t p = 0; p < mask.size(); ++p) {
    if (!mask[p]) continue;
    c.x += static_cast<double>(p % w);
    c.y += static_cast<double>(p / w);
    ++c.count;
  }
  if (c.count > 0) {
    c.x /= c.count;
    c.y /= c.count;
  }
  return c;
}

std::vector<bool> maskNear(const Pixels& img, const Rgb8& c, int tolerance = 3) {
  std::vector<bool> mask(img.size() / 4);
  for (std::size_t p = 0; p < mask.size(); ++p) mask[p] = near(img, p, c, tolerance);
  return mask;
}

// --- an independent view of the same solids: orthographic rays along -X ----------------

// The frontmost X at which the ray through (y, z), travelling along -X, meets the capsule
// around a -> b of radius r; -inf if it misses.
double capsuleFrontX(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, double y,
                     double z) {
  double best = -HUGE_VAL;
  for (const Eigen::Vector3d& c : {a, b}) {
    const double d2 = (y - c.y()) * (y - c.y()) + (z - c.z()) * (z - c.z());
    if (d2 <= r * r) best = std::max(best, c.x() + std::sqrt(r * r - d2));
  }
  // Cylinder: |(p - a) - ((p - a)·u) u|² = r² with p = (x, y, z); a quadratic in x.
  const Eigen::Vector3d u = (b - a).normalized();
  const double len = (b - a).norm();
  const Eigen::Vector3d o(0.0, y - a.y(), z - a.z());  // p - a at x = a.x()
  const Eigen::Vector3d dx(1.0, 0.0, 0.0);
  const Eigen::Vector3d q0 = o - o.dot(u) * u, q1 = dx - dx.dot(u) * u;
  const double qa = q1.squaredNorm(), qb = 2.0 * q0.dot(q1), qc = q0.squaredNorm() - r * r;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (qa > 1e-12 && disc >= 0.0) {
    const double s = (-qb + std::sqrt(disc)) / (2.0 * qa);  // the larger root: the front
    const double t = (o + s * dx).dot(u);
    if (t >= 0.0 && t <= len) best = std::max(best, a.x() + s);
  }
  return best;
}

// Which pixels show the learner's forearm or hand, by ray casting the left arm's capsules and
// the torso's box straight from the model and armFrames (nothing from the renderer but its
// view box). The drawn torso's edges are rounded, the box's are not: a few edge pixels differ.
std::vector<bool> castLearnerMask(const ArmViewBox& box, int w, int h, double leftFlexion) {
  const ArmSideModel& side = nao().left;
  const TorsoModel& t = nao().torso;
  const ArmFrames f = armFrames(side, leftFlexion);
  std::vector<bool> mask(static_cast<std::size_t>(w) * h);
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const double y = box.centreYM + box.halfWidthM * (2.0 * (col + 0.5) / w - 1.0);
      const double z = box.centreZM - box.halfHeightM * (2.0 * (row + 0.5) / h - 1.0);
      const double learner =
          std::max(capsuleFrontX(f.elbow(), f.wrist(), side.forearmRadiusM, y, z),
                   capsuleFrontX(f.wrist(), f.handPoint, side.handRadiusM, y, z));
      double other = capsuleFrontX(f.upperArm.translation(), f.elbow(), side.upperArmRadiusM, y, z);
      if (std::abs(y - t.centreM[1]) <= 0.5 * t.sizeM[1] &&
          std::abs(z - t.centreM[2]) <= 0.5 * t.sizeM[2])
        other = std::max(other, t.centreM[0] + 0.5 * t.sizeM[0]);
      mask[static_cast<std::size_t>(row) * w + col] = learner > -HUGE_VAL && learner > other;
    }
  }
  return mask;
}

ArmViewOptions flat() {
  ArmViewOptions o;
  o.lighting = false;
  o.ghost = false;
  o.band = false;
  return o;
}

ArmScene scene(double left, double right, double target = 0.8) {
  ArmScene s;
  s.leftFlexionRad = left;
  s.rightFlexionRad = right;
  s.targetFlexionRad = target;
  return s;
}

// --- OsMesaContext ----------------------------------------------------------------------

TEST(OsMesaContext, ReportsARendererString) {
  OsMesaContext context(16, 16);
  const GLubyte* renderer = context.gl().getString(GL_RENDERER);
  ASSERT_NE(renderer, nullptr);
  EXPECT_GT(std::string(reinterpret_cast<const char*>(renderer)).size(), 0u);
  EXPECT_EQ(context.renderer(), reinterpret_cast<const char*>(renderer));
  std::cout << "GL_RENDERER: " << context.renderer() << ", GL_VERSION: " << context.version()
            << "\n";
}

TEST(OsMesaContext, ClearsItsOwnBuffer) {
  OsMesaContext context(8, 4);
  const GlApi& gl = context.gl();
  gl.clearColor(1.0f, 0.0f, 0.0f, 1.0f);
  gl.clear(GL_COLOR_BUFFER_BIT);
  context.finish();
  ASSERT_EQ(context.pixels().size(), 8u * 4u * 4u);
  for (std::size_t p = 0; p < 32; ++p) EXPECT_TRUE(near(context.pixels(), p, {255, 0, 0}, 0));
}

TEST(OsMesaContext, RejectsANonPositiveSize) {
  EXPECT_THROW(OsMesaContext(0, 10), OsMesaError);
  EXPECT_THROW(OsMesaContext(10, -1), OsMesaError);
}

// --- ArmRenderer ------------------------------------------------------------------------

TEST(ArmRenderer, ReturnsATopDownOpaqueRgbaBufferOfTheImageSize) {
  ArmRenderer r(nao(), kW, kH);
  const Pixels& img = r.render(scene(0.5, 0.5));
  ASSERT_EQ(img.size(), static_cast<std::size_t>(kW) * kH * 4);
  for (std::size_t p = 0; p < img.size() / 4; ++p) ASSERT_EQ(img[4 * p + 3], 255) << p;
  // The head is at the top: the pixel at the head's centre is body-coloured, its mirror row
  // (near the bottom) is not.
  const Pixels& flatImg = r.render(scene(0.5, 0.5), flat());
  const ArmViewBox& box = r.viewBox();
  const double headZ = nao().torso.neckHeightM + nao().torso.headRadiusM;
  const int row = static_cast<int>((1.0 - (headZ - box.centreZM) / box.halfHeightM) * 0.5 * kH);
  const std::size_t col = kW / 2;
  writePreview("top_down_flat", kW, kH, flatImg);
  EXPECT_TRUE(near(flatImg, static_cast<std::size_t>(row) * kW + col, rgb8(kBodyColour), 2));
  EXPECT_FALSE(
      near(flatImg, static_cast<std::size_t>(kH - 1 - row) * kW + col, rgb8(kBodyColour), 2));
}

TEST(ArmRenderer, DrawsAShadedImageNotJustBackground) {
  ArmRenderer r(nao(), kW, kH);
  const Pixels& img = r.render(scene(0.6, 1.1, 1.0));
  writePreview("shaded", kW, kH, img);
  std::set<std::uint32_t> colours;
  for (std::size_t p = 0; p < img.size() / 4; ++p)
    colours.insert(static_cast<std::uint32_t>(img[4 * p]) << 16 | img[4 * p + 1] << 8 |
                   img[4 * p + 2]);
  EXPECT_GT(colours.size(), 300u);  // smooth shading, not a few flat fills
  const int background = countNear(img, rgb8(kDefaultBackground), 0);
  EXPECT_GT(background, kW * kH / 3);
  EXPECT_LT(background, kW * kH * 9 / 10);
}

TEST(ArmRenderer, LearnerArmIsWhereTheKinematicsPutIt) {
  ArmRenderer r(nao(), kW, kH);
  for (double flexion : {0.2, 0.6, 1.0, 1.4}) {
    const Pixels& img = r.render(scene(flexion, 0.8), flat());
    writePreview("learner_" + std::to_string(flexion), kW, kH, img);
    const std::vector<bool> drawn = maskNear(img, rgb8(kLearnerColour));
    const std::vector<bool> cast = castLearnerMask(r.viewBox(), kW, kH, flexion);
    int disagree = 0;
    for (std::size_t p = 0; p < drawn.size(); ++p) disagree += drawn[p] != cast[p];
    const Centroid d = centroidOf(drawn, kW), c = centroidOf(cast, kW);
    ASSERT_GT(c.count, 200) << flexion;
    EXPECT_LT(disagree, c.count / 50) << flexion;  // a few edge pixels
    EXPECT_NEAR(d.x, c.x, 0.5) << flexion;
    EXPECT_NEAR(d.y, c.y, 0.5) << flexion;
  }
}

TEST(ArmRenderer, FlexingTheLearnerArmMovesItTowardTheMidlineAndUp) {
  ArmRenderer r(nao(), kW, kH);
  const Centroid low =
      centroidOf(maskNear(r.render(scene(0.3, 0.8), flat()), rgb8(kLearnerColour)), kW);
  const Centroid high =
      centroidOf(maskNear(r.render(scene(1.2, 0.8), flat()), rgb8(kLearnerColour)), kW);
  // Expected, from the kinematics alone: the robot's left is on the viewer's right (+Y ->
  // +column) and up is +Z (-> smaller row); the forearm+hand's midpoint moves this way.
  auto mid = [](double flexion) {
    const ArmFrames f = armFrames(nao().left, flexion);
    return Eigen::Vector3d(0.5 * (f.elbow() + f.handPoint));
  };
  const Eigen::Vector3d move = mid(1.2) - mid(0.3);
  const Eigen::Vector2d expected(move.y(), -move.z());
  const Eigen::Vector2d seen(high.x - low.x, high.y - low.y);
  ASSERT_GT(low.count, 200);
  ASSERT_GT(high.count, 200);
  EXPECT_GT(low.x, kW / 2.0);  // the learner (left) arm is on the viewer's right
  EXPECT_LT(seen.x(), 0.0);    // toward the midline
  EXPECT_LT(seen.y(), 0.0);    // up
  const double cosAngle = seen.normalized().dot(expected.normalized());
  EXPECT_GT(cosAngle, std::cos(10.0 * M_PI / 180.0))
      << seen.transpose() << " vs " << expected.transpose();
}

TEST(ArmRenderer, MirrorFlipsTheImageLeftRight) {
  ArmRenderer r(nao(), kW, kH);
  ArmViewOptions mirrored = flat();
  mirrored.mirror = true;
  const Centroid plain =
      centroidOf(maskNear(r.render(scene(0.7, 0.3), flat()), rgb8(kLearnerColour)), kW);
  const Pixels& img = r.render(scene(0.7, 0.3), mirrored);
  writePreview("mirrored_flat", kW, kH, img);
  const Centroid flipped = centroidOf(maskNear(img, rgb8(kLearnerColour)), kW);
  ASSERT_GT(plain.count, 200);
  EXPECT_NEAR(flipped.x, kW - 1 - plain.x, 1.5);
  EXPECT_NEAR(flipped.y, plain.y, 0.5);
  EXPECT_NEAR(flipped.count, plain.count, plain.count / 50);
}

// The pixels of `colour` in `s`, flat, without and then with the overlay `enabled` (the image
// with it is written as the preview `preview`).
struct OverlayPixels {
  int without, with;
};
OverlayPixels overlayPixels(const Rgb8& colour, const ArmScene& s, bool ArmViewOptions::*enabled,
                            const char* preview) {
  ArmRenderer r(nao(), kW, kH);
  ArmViewOptions o = flat();
  const int without = countNear(r.render(s, o), colour);
  o.*enabled = true;
  const Pixels& img = r.render(s, o);
  writePreview(preview, kW, kH, img);
  return {without, countNear(img, colour)};
}

TEST(ArmRenderer, GhostAppearsOnlyWhenEnabled) {
  const OverlayPixels ghost =
      overlayPixels(over(kGhostColour, rgb8(kDefaultBackground)), scene(0.2, 0.8, 1.0),
                    &ArmViewOptions::ghost, "ghost_flat");
  EXPECT_EQ(ghost.without, 0);
  EXPECT_GT(ghost.with, 300);
}

TEST(ArmRenderer, BandAppearsOnlyWhenEnabled) {
  ArmScene s = scene(1.2, 0.8, 0.3);
  s.thresholdRad = 0.1;
  const OverlayPixels band = overlayPixels(over(kBandColour, rgb8(kDefaultBackground)), s,
                                           &ArmViewOptions::band, "band_flat");
  EXPECT_EQ(band.without, 0);
  EXPECT_GT(band.with, 300);
}

TEST(ArmRenderer, WiderThresholdMakesAWiderBand) {
  ArmRenderer r(nao(), kW, kH);
  const Rgb8 bandOnBackground = over(kBandColour, rgb8(kDefaultBackground));
  ArmViewOptions o = flat();
  o.band = true;
  ArmScene s = scene(1.3, 0.8, 0.3);
  s.thresholdRad = 0.05;
  const int narrow = countNear(r.render(s, o), bandOnBackground);
  s.thresholdRad = 0.1;
  const int wide = countNear(r.render(s, o), bandOnBackground);
  // A wedge's area grows with its angle; allow for the parts the arm covers.
  EXPECT_GT(wide, 1.6 * narrow);
  EXPECT_LT(wide, 2.4 * narrow);
}

TEST(ArmRenderer, DrawsGivenFramesInsteadOfTheAngles) {
  ArmRenderer r(nao(), kW, kH);
  const Pixels expected = r.render(scene(1.2, 0.4), flat());
  ArmScene s = scene(0.3, 1.4);
  s.leftFrames = armFrames(nao().left, 1.2);
  s.rightFrames = armFrames(nao().right, 0.4);
  EXPECT_TRUE(r.render(s, flat()) == expected);
}

TEST(ArmRenderer, FramesBothArmsOverTheirWholeFlexionRange) {
  ArmRenderer r(nao(), kW, kH);
  const Rgb8 background = rgb8(kDefaultBackground);
  ArmViewOptions o;
  o.lighting = false;
  for (const ArmSideModel* side : {&nao().left, &nao().right}) {
    for (double roll : {side->elbowLowerRad, side->elbowUpperRad}) {
      const double f = side->flexionFromRoll(roll);
      const Pixels& img = r.render(scene(f, f, f), o);
      for (int col = 0; col < kW; ++col) {
        ASSERT_TRUE(near(img, static_cast<std::size_t>(col), background, 0)) << f;
        ASSERT_TRUE(near(img, static_cast<std::size_t>(kH - 1) * kW + col, background, 0)) << f;
      }
      for (int row = 0; row < kH; ++row) {
        ASSERT_TRUE(near(img, static_cast<std::size_t>(row) * kW, background, 0)) << f;
        ASSERT_TRUE(near(img, static_cast<std::size_t>(row) * kW + kW - 1, background, 0)) << f;
      }
    }
  }
}

TEST(ArmRenderer, ReturnsTheSameBufferEveryFrame) {
  ArmRenderer r(nao(), kW, kH);
  const Pixels* first = &r.render(scene(0.2, 0.2));
  const std::uint8_t* data = first->data();
  const Pixels* second = &r.render(scene(1.2, 1.2));
  EXPECT_EQ(first, second);
  EXPECT_EQ(data, second->data());
}

// Mesa JIT-compiles (and allocates) the first time it meets a combination of GL state, so
// the sequence runs once to warm up, then again counted.
TEST(ArmRenderer, NoAllocationOnceTheFramesHaveBeenSeen) {
  if (!ACRL_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
  ArmRenderer r(nao(), kW, kH);
  ArmViewOptions mirrored;
  mirrored.mirror = true;
  ArmScene s = scene(0.3, 0.9, 1.0);
  s.leftFrames = armFrames(nao().left, 0.7);
  for (int pass = 0; pass < 2; ++pass) {
    g_allocations = 0;
    t_countAllocations = pass == 1;
    for (int i = 0; i < 20; ++i) {
      s.rightFlexionRad = 0.05 * i;
      s.targetFlexionRad = 1.5 - 0.05 * i;
      r.render(s, i % 2 ? mirrored : ArmViewOptions{});
    }
    t_countAllocations = false;
  }
  EXPECT_EQ(g_allocations.load(), 0);
}

TEST(ArmRenderer, MatchesTheGoldenImage) {
  ArmRenderer r(nao(), kW, kH);
  ArmScene s = scene(0.6, 1.1, 0.95);
  s.thresholdRad = 0.08;
  const Pixels& img = r.render(s);
  writePreview("golden_candidate", kW, kH, img);
  const fs::path golden = fs::path(ACRL_TEST_DATA_DIR) / "golden_front_320x240.pam";
  const char* update = std::getenv("ACRL_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    writePam(golden, kW, kH, img);
    GTEST_SKIP() << "rewrote " << golden;
  }
  int w = 0, h = 0;
  Pixels expected;
  ASSERT_TRUE(readPam(golden, w, h, expected))
      << "cannot read " << golden << " (ACRL_UPDATE_GOLDEN=1 writes it)";
  ASSERT_EQ(w, kW);
  ASSERT_EQ(h, kH);
  int close = 0;
  for (std::size_t p = 0; p < img.size() / 4; ++p) {
    bool ok = true;
    for (int k = 0; k < 4; ++k) ok = ok && std::abs(img[4 * p + k] - expected[4 * p + k]) <= 8;
    close += ok;
  }
  EXPECT_GE(close, static_cast<int>(0.995 * kW * kH)) << "pixels within 8 levels";
}

}  // namespace
}  // namespace acrl

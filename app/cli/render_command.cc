// acrl-cli render: a PNG of the arm view at given angles, or at step N of a logged run.
#include <QBuffer>
#include <QGuiApplication>
#include <QImage>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/qt_application.h"
#include "app/cli/subcommand.h"
#include "core/io/csv.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/render/arm_renderer.h"
#include "core/robot/arm_model.h"
#include "ui/arm_view/arm_overlay.h"

namespace acrl::cli {
namespace {

const Subcommand& renderSubcommand() {
  static const Subcommand command{
      "render",
      "acrl-cli render --out FILE.png (--left RAD [--right RAD] [--target RAD] | --run CSV --step "
      "N) [options]",
      "Draws the arm view (a front view of the Nao's upper body) to a PNG file:\n"
      "at the given elbow flexion angles, or at step N of a per-step run CSV\n"
      "(runs/<condition>-seed<N>.csv of a batch folder).",
      {
          "--out FILE: PNG file to write; an existing file is kept unless --force",
          "--force: overwrite an existing output file",
          "--left RAD: learner (left) elbow flexion",
          "--right RAD: preprogrammed (right) elbow flexion; default: --target",
          "--target RAD: target of the learner (ghost and band); default: --right",
          "--run CSV: per-step CSV of a run",
          "--step N: step of --run to draw",
          "--condition NAME: condition name written in the corner",
          "--width PX: image width, default 640",
          "--height PX: image height, default 480",
          "--mirror: flip left-right, as the participant's mirror image",
          "--no-ghost: leave out the target ghost",
          "--no-band: leave out the threshold band",
          "--no-text: leave out the step and condition text",
          "--model FILE: robot model file (default: built-in Nao)",
      },
      ""};
  return command;
}

// an angle in rad; "nan" is refused as "inf" is (Arguments::number)
double angleOption(const Arguments& a, const std::string& name) {
  return a.number(name, 0.0, -4.0, 4.0);
}

// Reads step `step` of a per-step CSV: learner and target angles.
void sceneFromRun(const std::string& path, long long step, ArmScene& scene,
                  ui::ArmOverlay& overlay) {
  const CsvTable table = readCsvFile(path);
  const std::size_t stepCol = table.column("step", path);
  const std::size_t learnerCol = table.column("learner_rad", path);
  const std::size_t targetCol = table.column("target_rad", path);
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto s = parseInt(table.rows[i][stepCol]);
    if (!s || *s != step) continue;
    const auto learner = parseDouble(table.rows[i][learnerCol]);
    const auto target = parseDouble(table.rows[i][targetCol]);
    if (!learner || !std::isfinite(*learner))
      table.failField(i, learnerCol, "expected a finite angle in rad");
    if (!target || !std::isfinite(*target))
      table.failField(i, targetCol, "expected a finite angle in rad");
    scene.leftFlexionRad = *learner;
    scene.rightFlexionRad = *target;
    scene.targetFlexionRad = *target;
    overlay.step = step;
    overlay.totalSteps = static_cast<qint64>(table.rows.size());
    return;
  }
  throw UsageError(path + " has no step " + std::to_string(step));
}

// What to draw, and where: the command line read.
struct RenderJob {
  ArmScene scene;
  ArmViewOptions options;
  ui::ArmOverlay overlay;
  std::filesystem::path out;
  int width = 640, height = 480;
  ArmModel model;
};

// Throws UsageError, and the errors of an unreadable run file or robot model.
RenderJob readRenderJob(const Arguments& a) {
  RenderJob job;
  if (a.value("out").empty()) throw UsageError("--out is required");
  job.out = a.value("out");
  if (std::filesystem::exists(job.out) && !a.has("force"))
    throw UsageError(job.out.string() + " already exists; pass --force to overwrite it");
  job.width = static_cast<int>(a.integer("width", 640, 16, 4096));
  job.height = static_cast<int>(a.integer("height", 480, 16, 4096));
  ArmScene& scene = job.scene;
  if (a.has("run")) {
    if (!a.has("step")) throw UsageError("--run needs --step");
    if (a.has("left")) throw UsageError("give either --run or --left, not both");
    sceneFromRun(a.value("run"), a.integer("step", 0, 0, 1LL << 40), scene, job.overlay);
  } else if (a.has("left")) {
    scene.leftFlexionRad = angleOption(a, "left");
    const bool hasRight = a.has("right"), hasTarget = a.has("target");
    scene.rightFlexionRad = hasRight    ? angleOption(a, "right")
                            : hasTarget ? angleOption(a, "target")
                                        : scene.leftFlexionRad;
    scene.targetFlexionRad = hasTarget ? angleOption(a, "target") : scene.rightFlexionRad;
  } else {
    throw UsageError("give the angles (--left) or a logged run (--run and --step)");
  }
  job.overlay.condition = QString::fromStdString(a.value("condition"));
  job.options.mirror = a.has("mirror");
  job.options.ghost = !a.has("no-ghost");
  job.options.band = !a.has("no-band");
  if (a.has("no-text")) job.overlay = {};
  job.model = a.has("model") ? ArmModel::load(a.value("model")) : ArmModel::nao();
  return job;
}

int render(const RenderJob& job, SubcommandRun&) {
  // text needs a GUI application; the offscreen platform needs no display
  const auto app = makeQtApplication<QGuiApplication>(true);
  ArmRenderer renderer(job.model, job.width, job.height);
  QImage image =
      ui::imageFromRgba(renderer.render(job.scene, job.options).data(), job.width, job.height);
  ui::drawArmOverlay(image, job.overlay);
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) throw FileError("cannot encode the PNG");
  writeTextFileAtomic(job.out,
                      std::string_view(png.constData(), static_cast<std::size_t>(png.size())));
  std::fprintf(stderr, "acrl-cli render: %dx%d -> %s\n", job.width, job.height,
               job.out.string().c_str());
  return kExitOk;
}

}  // namespace

std::vector<Subcommand> renderSubcommands() { return {renderSubcommand()}; }

int renderCommand(const std::vector<std::string>& args) {
  return runSubcommand(args, renderSubcommand(), readRenderJob, render);
}

}  // namespace acrl::cli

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
#include "core/io/csv.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/render/arm_renderer.h"
#include "core/robot/arm_model.h"
#include "ui/arm_view/arm_overlay.h"

namespace acrl::cli {
namespace {

ArgumentParser renderParser() {
  ArgumentParser p(
      "acrl-cli render --out FILE.png (--left RAD [--right RAD] [--target RAD] | --run CSV --step "
      "N) [options]",
      "Draws the arm view (a front view of the Nao's upper body) to a PNG file:\n"
      "at the given elbow flexion angles, or at step N of a per-step run CSV\n"
      "(runs/<condition>-seed<N>.csv of a batch folder).");
  p.option({"out", "FILE", "PNG file to write; an existing file is kept unless --force"})
      .option({"force", "", "overwrite an existing output file"})
      .option({"left", "RAD", "learner (left) elbow flexion"})
      .option({"right", "RAD", "preprogrammed (right) elbow flexion; default: --target"})
      .option({"target", "RAD", "target of the learner (ghost and band); default: --right"})
      .option({"run", "CSV", "per-step CSV of a run"})
      .option({"step", "N", "step of --run to draw"})
      .option({"condition", "NAME", "condition name written in the corner"})
      .option({"width", "PX", "image width, default 640"})
      .option({"height", "PX", "image height, default 480"})
      .option({"mirror", "", "flip left-right, as the participant's mirror image"})
      .option({"no-ghost", "", "leave out the target ghost"})
      .option({"no-band", "", "leave out the threshold band"})
      .option({"no-text", "", "leave out the step and condition text"})
      .option({"model", "FILE", "robot model file (default: built-in Nao)"});
  return p;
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

}  // namespace

int renderCommand(const std::vector<std::string>& args) {
  const ArgumentParser parser = renderParser();
  ArmScene scene;
  ArmViewOptions options;
  ui::ArmOverlay overlay;
  std::filesystem::path out;
  int width = 640, height = 480;
  ArmModel model;
  try {
    const Arguments a = parser.parse(args, false);
    if (a.has("help")) {
      std::printf("%s", parser.help().c_str());
      return kExitOk;
    }
    if (a.value("out").empty()) throw UsageError("--out is required");
    out = a.value("out");
    if (std::filesystem::exists(out) && !a.has("force"))
      throw UsageError(out.string() + " already exists; pass --force to overwrite it");
    width = static_cast<int>(a.integer("width", 640, 16, 4096));
    height = static_cast<int>(a.integer("height", 480, 16, 4096));
    if (a.has("run")) {
      if (!a.has("step")) throw UsageError("--run needs --step");
      if (a.has("left")) throw UsageError("give either --run or --left, not both");
      sceneFromRun(a.value("run"), a.integer("step", 0, 0, 1LL << 40), scene, overlay);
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
    overlay.condition = QString::fromStdString(a.value("condition"));
    options.mirror = a.has("mirror");
    options.ghost = !a.has("no-ghost");
    options.band = !a.has("no-band");
    if (a.has("no-text")) overlay = {};
    model = a.has("model") ? ArmModel::load(a.value("model")) : ArmModel::nao();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "acrl-cli render: %s\nTry 'acrl-cli render --help'.\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {  // unreadable run file or robot model
    std::fprintf(stderr, "acrl-cli render: %s\n", e.what());
    return kExitUsage;
  }

  // text needs a GUI application; the offscreen platform needs no display
  const auto app = makeQtApplication<QGuiApplication>(true);
  try {
    ArmRenderer renderer(model, width, height);
    QImage image = ui::imageFromRgba(renderer.render(scene, options).data(), width, height);
    ui::drawArmOverlay(image, overlay);
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG")) throw FileError("cannot encode the PNG");
    writeTextFileAtomic(out,
                        std::string_view(png.constData(), static_cast<std::size_t>(png.size())));
    std::fprintf(stderr, "acrl-cli render: %dx%d -> %s\n", width, height, out.string().c_str());
    return kExitOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "acrl-cli render: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace acrl::cli

#include "ui/figures/figure_export.h"

#include <qcustomplot.h>

#include <QSvgGenerator>
#include <algorithm>
#include <cctype>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>

#include "core/io/atomic_file_writer.h"
#include "core/io/text_file.h"

namespace acrl::ui {
namespace {

// Qt writes the figure under this name and it is renamed once whole, so that a full disk never
// leaves a cut-short figure under the final name. The extension stays last: Qt goes by it.
std::filesystem::path tempName(const std::filesystem::path& file) {
  return file.parent_path() / (file.stem().string() + ".partial" + file.extension().string());
}

// Qt says only that it failed; the system's reason, when it left one, says why.
std::string why(int error, const char* what) {
  return error ? std::string(std::strerror(error)) + " (" + what + ")" : std::string(what);
}

QString fileName(const std::filesystem::path& file) {
  return QString::fromStdString(file.string());
}

// A PNG ends with its IEND chunk, a PDF with %%EOF: a file cut short lacks them.
constexpr std::string_view kPngEnd = "IEND\xAE\x42\x60\x82";
constexpr std::string_view kPdfEnd = "%%EOF";
constexpr std::string_view kSvgEnd = "</svg>";

// Writes `file` through `render`, which draws the figure into the file it is given and says
// whether Qt managed to: under the temporary name, renamed once it ends with `trailer`.
void writeFigure(const std::filesystem::path& file, const char* format, std::string_view trailer,
                 const std::function<bool(const QString&)>& render) {
  const std::filesystem::path temp = tempName(file);
  errno = 0;
  if (!render(fileName(temp))) {
    const int error = errno;
    std::remove(temp.c_str());
    throw FileError("cannot write " + file.string() + ": " +
                    why(error, (std::string("Qt could not write the ") + format).c_str()));
  }
  AtomicFileWriter::commitWrittenFile(temp, file, trailer);
}

bool renderSvg(QCustomPlot& plot, const QString& path) {
  QSvgGenerator svg;
  svg.setFileName(path);
  svg.setSize(QSize(kFigureWidth, kFigureHeight));
  svg.setViewBox(QRect(0, 0, kFigureWidth, kFigureHeight));
  svg.setTitle(QStringLiteral("ACRL Studio"));
  QCPPainter painter;
  if (!painter.begin(&svg)) return false;
  plot.toPainter(&painter, kFigureWidth, kFigureHeight);
  return painter.end();  // the generator closes the file as it goes
}

}  // namespace

void savePng(QCustomPlot& plot, const std::filesystem::path& file) {
  writeFigure(file, "PNG", kPngEnd, [&](const QString& path) {
    return plot.savePng(path, kFigureWidth, kFigureHeight, kPngScale);
  });
}

void savePdf(QCustomPlot& plot, const std::filesystem::path& file) {
  writeFigure(file, "PDF", kPdfEnd, [&](const QString& path) {
    return plot.savePdf(path, kFigureWidth, kFigureHeight, QCP::epNoCosmetic,
                        QStringLiteral("ACRL Studio"));
  });
}

void saveSvg(QCustomPlot& plot, const std::filesystem::path& file) {
  writeFigure(file, "SVG", kSvgEnd, [&](const QString& path) { return renderSvg(plot, path); });
}

void saveFigure(QCustomPlot& plot, const std::filesystem::path& file) {
  std::string suffix = file.extension().string();
  std::transform(suffix.begin(), suffix.end(), suffix.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (suffix == ".png") return savePng(plot, file);
  if (suffix == ".pdf") return savePdf(plot, file);
  if (suffix == ".svg") return saveSvg(plot, file);
  throw FileError("cannot write " + file.string() + ": give it the suffix .png, .pdf or .svg");
}

}  // namespace acrl::ui

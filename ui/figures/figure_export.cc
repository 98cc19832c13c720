#include "ui/figures/figure_export.h"

#include <qcustomplot.h>

#include <cstdio>

#include "core/io/atomic_file_writer.h"
#include "core/io/text_file.h"

namespace acrl::ui {
namespace {

// Qt writes the figure under this name and it is renamed once whole, so that a full disk never
// leaves a cut-short figure under the final name. The extension stays last: Qt goes by it.
std::filesystem::path tempName(const std::filesystem::path& file) {
  return file.parent_path() / (file.stem().string() + ".partial" + file.extension().string());
}

QString fileName(const std::filesystem::path& file) {
  return QString::fromStdString(file.string());
}

// A PNG ends with its IEND chunk, a PDF with %%EOF: a file cut short lacks them.
constexpr std::string_view kPngEnd = "IEND\xAE\x42\x60\x82";
constexpr std::string_view kPdfEnd = "%%EOF";

}  // namespace

void savePng(QCustomPlot& plot, const std::filesystem::path& file) {
  const std::filesystem::path temp = tempName(file);
  if (!plot.savePng(fileName(temp), kFigureWidth, kFigureHeight, kPngScale)) {
    std::remove(temp.c_str());
    throw FileError("cannot write " + file.string() + ": Qt could not write the PNG");
  }
  AtomicFileWriter::commitWrittenFile(temp, file, kPngEnd);
}

void savePdf(QCustomPlot& plot, const std::filesystem::path& file) {
  const std::filesystem::path temp = tempName(file);
  if (!plot.savePdf(fileName(temp), kFigureWidth, kFigureHeight, QCP::epNoCosmetic,
                    QStringLiteral("ACRL Studio"))) {
    std::remove(temp.c_str());
    throw FileError("cannot write " + file.string() + ": Qt could not write the PDF");
  }
  AtomicFileWriter::commitWrittenFile(temp, file, kPdfEnd);
}

}  // namespace acrl::ui

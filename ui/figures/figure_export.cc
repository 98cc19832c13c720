#include "ui/figures/figure_export.h"

#include <qcustomplot.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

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

}  // namespace

void savePng(QCustomPlot& plot, const std::filesystem::path& file) {
  const std::filesystem::path temp = tempName(file);
  errno = 0;
  if (!plot.savePng(fileName(temp), kFigureWidth, kFigureHeight, kPngScale)) {
    const int error = errno;
    std::remove(temp.c_str());
    throw FileError("cannot write " + file.string() + ": " + why(error, "Qt could not write the PNG"));
  }
  AtomicFileWriter::commitWrittenFile(temp, file, kPngEnd);
}

void savePdf(QCustomPlot& plot, const std::filesystem::path& file) {
  const std::filesystem::path temp = tempName(file);
  errno = 0;
  if (!plot.savePdf(fileName(temp), kFigureWidth, kFigureHeight, QCP::epNoCosmetic,
                    QStringLiteral("ACRL Studio"))) {
    const int error = errno;
    std::remove(temp.c_str());
    throw FileError("cannot write " + file.string() + ": " + why(error, "Qt could not write the PDF"));
  }
  AtomicFileWriter::commitWrittenFile(temp, file, kPdfEnd);
}

}  // namespace acrl::ui

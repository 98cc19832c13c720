#include "ui/figures/figure_export.h"

#include <qcustomplot.h>

#include "core/io/text_file.h"

namespace acrl::ui {
namespace {

QString fileName(const std::filesystem::path& file) {
  return QString::fromStdString(file.string());
}

}  // namespace

void savePng(QCustomPlot& plot, const std::filesystem::path& file) {
  if (!plot.savePng(fileName(file), kFigureWidth, kFigureHeight, kPngScale))
    throw FileError(file.string() + ": cannot write the PNG");
}

void savePdf(QCustomPlot& plot, const std::filesystem::path& file) {
  if (!plot.savePdf(fileName(file), kFigureWidth, kFigureHeight, QCP::epNoCosmetic,
                    QStringLiteral("ACRL Studio")))
    throw FileError(file.string() + ": cannot write the PDF");
}

}  // namespace acrl::ui

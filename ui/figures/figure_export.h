#pragma once

#include <filesystem>

class QCustomPlot;

namespace acrl::ui {

/// The report's fixed figure size, in device-independent pixels (PDF points).
constexpr int kFigureWidth = 900;
constexpr int kFigureHeight = 600;
/// PNGs are rendered at this multiple of the figure size, for print.
constexpr double kPngScale = 2.0;

/// Renders `plot` offscreen to a PNG of kFigureWidth × kFigureHeight at kPngScale (no window
/// needed, only a QApplication). Written under a temporary name (NAME.partial.png) and renamed
/// once whole, so a full disk never leaves a cut-short figure under `file`. Throws FileError
/// naming the file if it cannot be written.
void savePng(QCustomPlot& plot, const std::filesystem::path& file);
/// Renders `plot` to a vector PDF of kFigureWidth × kFigureHeight points, written as savePng()
/// writes. Throws FileError.
void savePdf(QCustomPlot& plot, const std::filesystem::path& file);
/// Renders `plot` to an SVG drawing of kFigureWidth × kFigureHeight, written as savePng()
/// writes. Throws FileError.
void saveSvg(QCustomPlot& plot, const std::filesystem::path& file);
/// savePng(), savePdf() or saveSvg() by the file's suffix (any case). Throws FileError, also
/// for another suffix.
void saveFigure(QCustomPlot& plot, const std::filesystem::path& file);

}  // namespace acrl::ui

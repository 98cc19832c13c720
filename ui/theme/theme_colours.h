#pragma once

#include <QColor>
#include <QPalette>
#include <QString>

namespace acrl {
namespace ui {

/// The few colours that carry meaning beyond the palette's roles (an alert, a caution, a note
/// that all is well, an instruction to the participant), chosen from the palette in use: a
/// dark one for a light window, a light one for a dark window, so that a dark theme stays
/// readable. REWARD stays green and PUNISH red in both.
namespace theme {

/// True when the palette's window is darker than its text (a dark theme).
bool isDark(const QPalette& palette);
/// Red: the data are in danger, the feedback budget is spent, a setting is refused.
QColor alert(const QPalette& palette);
/// Amber: why a button is disabled, what is still missing.
QColor caution(const QPalette& palette);
/// Green: done, saved, allowed.
QColor good(const QPalette& palette);
/// Blue: an instruction to follow now (the calibration's).
QColor instruction(const QPalette& palette);
/// Grey: a header line of facts, quieter than the text.
QColor quiet(const QPalette& palette);
/// The REWARD and PUNISH buttons' faces: the same hues in a light and a dark theme (white
/// labels on them read in both).
QColor rewardFace();
QColor punishFace();
/// "color: #rrggbb;" for a style sheet.
QString textStyle(const QColor& colour);

}  // namespace theme
}  // namespace ui
}  // namespace acrl

#pragma once

#include <QString>

#include "core/device/myo_error.h"

namespace acrl {
namespace ui {

/// What the experimenter reads for each Myo error, translated: one or two sentences.
QString myoErrorText(myo::MyoError error);
/// myoErrorText() with the system's `detail` in brackets at the end of its first sentence
/// ("The link to the armband was lost (no EMG for 1000 ms)."); without a detail, the text.
QString myoErrorText(myo::MyoError error, const QString& detail);

}  // namespace ui
}  // namespace acrl

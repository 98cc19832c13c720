#pragma once

#include <QString>

#include "core/device/myo_error.h"

namespace acrl::ui {

/// What the experimenter reads for each Myo error, translated.
QString myoErrorText(myo::MyoError error);

}  // namespace acrl::ui

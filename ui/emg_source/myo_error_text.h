#pragma once

#include <QString>

#include "core/device/myo_error.h"

namespace acrl {
namespace ui {

/// What the experimenter reads for each Myo error, translated.
QString myoErrorText(myo::MyoError error);

}  // namespace ui
}  // namespace acrl

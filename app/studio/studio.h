#pragma once

#include "app/studio/studio_options.h"

namespace acrl::studio {

/// Opens the study database, builds the windows and runs the event loop. Returns the exit
/// code: 0, or 1 when the database or the parameters cannot be used (after saying why).
int runStudio(const StudioOptions& options);

}  // namespace acrl::studio

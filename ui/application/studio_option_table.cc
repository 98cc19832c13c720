#include "ui/application/studio_option_table.h"

#include <QtGlobal>

namespace acrl {
namespace ui {

const std::vector<StudioOptionDefinition>& studioOptionDefinitions() {
  using K = StudioOptionKind;
  static const std::vector<StudioOptionDefinition> list = {
      {K::kHelp, {"h", "help"}, "", "Displays help on commandline options."},
      {K::kHelpAll, {"help-all"}, "", "Displays help including Qt specific options."},
      {K::kVersion, {"v", "version"}, "", "Displays version information."},
      {K::kOption,
       {"review"},
       "path",
       QT_TRANSLATE_NOOP("StudioOptions", "Open this study database in the review window only.")},
      {K::kOption,
       {"database"},
       "path",
       QT_TRANSLATE_NOOP("StudioOptions", "Study database file.")},
      {K::kOption,
       {"consent"},
       "path",
       QT_TRANSLATE_NOOP("StudioOptions",
                         "Consent records file (kept apart from the study database).")},
      {K::kOption,
       {"condition"},
       "code",
       QT_TRANSLATE_NOOP("StudioOptions", "Condition to preselect: C, CF, F, simCF, simC.")},
      {K::kOption,
       {"emg"},
       "source",
       QT_TRANSLATE_NOOP("StudioOptions", "EMG source: simulated, myo or file:PATH.")},
      {K::kOption,
       {"language"},
       "code",
       QT_TRANSLATE_NOOP("StudioOptions", "Language: en, fr or de.")},
      {K::kOption, {"seed"}, "n", QT_TRANSLATE_NOOP("StudioOptions", "Seed of the first session.")},
      {K::kOption,
       {"params"},
       "file",
       QT_TRANSLATE_NOOP("StudioOptions", "Parameters file (key=value or JSON).")},
      {K::kOption,
       {"set"},
       "key=value",
       QT_TRANSLATE_NOOP("StudioOptions",
                         "Override a parameter for this start, e.g. steps=300 (repeatable).")},
      {K::kOption,
       {"participant-window"},
       "",
       QT_TRANSLATE_NOOP("StudioOptions", "Open the participant's window.")},
      {K::kOption,
       {"autostart"},
       "",
       QT_TRANSLATE_NOOP("StudioOptions", "Start the preselected session at once.")},
      {K::kOption,
       {"quit-after"},
       "seconds",
       QT_TRANSLATE_NOOP("StudioOptions", "Quit this many seconds after starting.")},
      {K::kOption,
       {"screenshot"},
       "file",
       QT_TRANSLATE_NOOP("StudioOptions",
                         "Save the main window (with --review, the review window) to this PNG "
                         "before quitting.")},
      {K::kOption,
       {"print-timing"},
       "",
       QT_TRANSLATE_NOOP("StudioOptions", "Print the step-timing summary when quitting.")},
  };
  return list;
}

const char* studioDescription() {
  return QT_TRANSLATE_NOOP("StudioOptions",
                           "Interactive actor-critic RL user studies: a learning robot arm, live "
                           "plots, and the participant's EMG control and REWARD/PUNISH feedback.");
}

const char* studioExitStatus() {
  return QT_TRANSLATE_NOOP(
      "StudioOptions",
      "Exit status: 0 done; 1 the application could not start (a database it may not use, say); "
      "2 a usage error; 3 steps of a run could not be saved and were lost (--quit-after on a "
      "full disk), as the message on stderr says.\n");
}

}  // namespace ui
}  // namespace acrl

#include "app/cli/commands.h"

namespace acrl::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"batch", "run conditions x seeds headless and summarise them", {}, batchCommand},
      {"sweep",
       "plan, run, check and collect a sweep over a grid of parameter settings",
       {"plan", "run", "status", "collect", "slurm"},
       sweepCommand},
      {"merge", "combine the shard folders of one batch sweep", {}, mergeCommand},
      {"render", "draw the arm view to a PNG, at given angles or a logged step", {}, renderCommand},
      {"emg", "turn an EMG recording into the control signal, one row per step", {}, emgCommand},
      {"myo", "scan for Myo armbands, or record EMG from one", {"scan", "record"}, myoCommand},
      {"report",
       "figures, tables and tests of a study database or a batch folder",
       {},
       reportCommand},
      {"export", "write a study database as CSV files for pandas and R", {}, exportCommand},
      {"demo-study",
       "a study database of simulated participants, to try the review",
       {},
       demoStudyCommand},
      {"fit-participant",
       "a participant's twin from their logged runs, as a population file",
       {},
       fitParticipantCommand},
      {"power", "a study's power by simulation: power.csv and the power curve", {}, powerCommand},
  };
  return list;
}

}  // namespace acrl::cli

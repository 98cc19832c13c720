#pragma once

// A study database whose numbers the tests choose: every run has a constant |error| per window
// (its sign alternating step by step, so that only the absolute value counts), an EMG offset
// from the ideal signal on each half of the window, and presses at chosen steps. Shared by the
// analysis suite and the report's CLI suite, which derive their expected values from the
// SyntheticRun values by hand.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/store/study_database.h"
#include "core/study/parameters.h"
#include "core/task/trajectory.h"

namespace acrl::test {

/// Two windows of 800 steps; MAE over the last window.
inline Parameters syntheticParameters() {
  Parameters p;
  p.steps = 1600;
  p.maeTailSteps = 800;
  return p;
}

/// One run's chosen numbers.
struct SyntheticRun {
  SyntheticRun(std::string code, double first, double last, double low, double high,
               std::vector<std::int64_t> rewards = {}, std::vector<std::int64_t> punishments = {},
               std::vector<std::int64_t> refused = {})
      : condition(std::move(code)),
        firstWindowError(first),
        lastWindowError(last),
        emgLow(low),
        emgHigh(high),
        pressSteps(std::move(rewards)),
        punishSteps(std::move(punishments)),
        refusedSteps(std::move(refused)) {}

  std::string condition;
  double firstWindowError = 0.0;           ///< |error| over steps [0, 800)
  double lastWindowError = 0.0;            ///< |error| over steps [800, 1600): the run's MAE
  double emgLow = 0.0;                     ///< emg = ideal + emgLow while the ideal is 0
  double emgHigh = 0.0;                    ///< emg = ideal - emgHigh while the ideal is 1
  std::vector<std::int64_t> pressSteps;    ///< one REWARD press on each of these steps
  std::vector<std::int64_t> punishSteps;   ///< one PUNISH press (value -1) on each of these
  std::vector<std::int64_t> refusedSteps;  ///< one refused press on each (a spent budget)
};

inline std::vector<StepRecord> syntheticSteps(const SyntheticRun& run) {
  const Parameters params = syntheticParameters();
  std::vector<StepRecord> steps;
  for (std::int64_t t = 0; t < params.steps; ++t) {
    StepRecord r;
    r.step = t;
    r.timeS = t * params.stepMs / 1000.0;
    r.targetRad = targetAngle(params.task.trajectory, t);
    const double error = t < 800 ? run.firstWindowError : run.lastWindowError;
    r.errorRad = t % 2 == 0 ? error : -error;
    r.learnerRad = r.targetRad + r.errorRad;
    r.idealEmg = idealEmg(params.task.trajectory, t);
    r.emg = r.idealEmg > 0.5 ? r.idealEmg - run.emgHigh : r.idealEmg + run.emgLow;
    for (std::int64_t s : run.pressSteps)
      if (s == t) {
        r.presses += 1.0;
        r.pressCount += 1;
        r.rewardCount += 1;
      }
    for (std::int64_t s : run.punishSteps)
      if (s == t) {
        r.presses -= 1.0;
        r.pressCount += 1;
        r.punishCount += 1;
      }
    for (std::int64_t s : run.refusedSteps)
      if (s == t) r.refusedCount += 1;
    steps.push_back(r);
  }
  return steps;
}

inline std::vector<PressEvent> syntheticPresses(const SyntheticRun& run) {
  std::vector<PressEvent> out;
  for (std::int64_t s : run.pressSteps) out.push_back({1.0, s * 0.03, s, false, s * 0.03});
  for (std::int64_t s : run.punishSteps) out.push_back({-1.0, s * 0.03, s, false, s * 0.03});
  return out;
}

inline store::RunInfo sessionInfo() {
  store::RunInfo info;
  info.softwareVersion = "test";
  info.arm = "kinematic";
  info.emgSource = "simulated";
  info.feedbackSource = "participant";
  info.stepsPlanned = syntheticParameters().steps;
  return info;
}

/// Enrols a participant; returns the participant's code.
inline std::string enrol(store::StudyDatabase& db, std::int64_t study) {
  return db.enrolParticipant(study).code;
}

/// Runs `run` as the participant's session of run.condition and ends it with `status`.
inline std::int64_t addSession(store::StudyDatabase& db, std::int64_t study,
                               const std::string& code, const SyntheticRun& run,
                               store::RunStatus status = store::RunStatus::kComplete) {
  for (const store::RunRow& r : db.runs(study)) {
    if (r.participantCode != code || r.info.condition != run.condition) continue;
    const store::ParticipantRow p = [&] {
      for (const store::ParticipantRow& row : db.participants(study))
        if (row.code == code) return row;
      return store::ParticipantRow{};
    }();
    store::RunInfo info = sessionInfo();
    info.arm = "simbody";  // as the studio runs participants' sessions
    const std::int64_t id = db.startParticipantRun(p.id, r.info.orderPosition, info);
    db.append(id, syntheticSteps(run), syntheticPresses(run), {});
    db.finishRun(id, status, status == store::RunStatus::kAborted ? "participant felt unwell" : "");
    return id;
  }
  return 0;
}

/// A run outside the participants' order: kind "simulated" or "practice".
inline std::int64_t addOtherRun(store::StudyDatabase& db, std::int64_t study,
                                const SyntheticRun& run, store::RunKind kind) {
  store::RunInfo info = sessionInfo();
  info.condition = run.condition;
  info.kind = kind;
  info.studyId = study;
  info.seed = 7;
  info.parametersJson = syntheticParameters().toJson().dump();
  const std::int64_t id = db.createRun(info);
  db.append(id, syntheticSteps(run), syntheticPresses(run), {});
  db.finishRun(id, store::RunStatus::kComplete);
  return id;
}

/// `count` presses, one every `every` steps from `first`.
inline std::vector<std::int64_t> pressesEvery(int count, int every, int first = 5) {
  std::vector<std::int64_t> out;
  for (int i = 0; i < count; ++i) out.push_back(first + static_cast<std::int64_t>(i) * every);
  return out;
}

/// The study the suites share, named "Synthetic":
///   P0: C 0.25, CF 0.125, F 0.5 (MAE); feedback CF 40 (30 rewards every 37 steps from step 5,
///       10 punishments every 37 from step 811, 2 presses refused at steps 100 and 101), F 60
///   P1: C 0.1875, CF 0.0625, F 0.375; feedback CF 20, F 10 (all presses rewards unless said)
///   P2: C 0.3125, CF 0.25, F 0.4375; feedback CF 30, F 50 (40 rewards every 31 steps from 5,
///       10 punishments every 31 from 20)
///   P3: C 0.75 complete, CF aborted, F never run (planned)
///   two simulated runs (simC 0.5, 0.625) and one complete practice run (excluded)
/// The sessions record the simbody arm, the simulated and practice runs the kinematic one.
/// EMG offsets (low, high) per human-control run: P0 C (0.25, 0.125), CF (0.125, 0.0625);
/// P1 C (0.0625, 0.0625), CF (0.5, 0.25); P2 C (0.125, 0.375), CF (0.25, 0.25);
/// P3 C (0.5, 0.5); F and the simulated runs follow the ideal signal exactly.
struct SyntheticStudy {
  std::int64_t studyId = 0;
  std::vector<std::string> codes;  ///< P0..P3
};

inline SyntheticStudy createSyntheticStudy(store::StudyDatabase& db,
                                           const std::string& name = "Synthetic") {
  SyntheticStudy s;
  s.studyId = db.createStudy(name, 11, syntheticParameters().toJson().dump(), "consent:default");
  for (int i = 0; i < 4; ++i) s.codes.push_back(enrol(db, s.studyId));
  const auto& c = s.codes;
  const std::int64_t st = s.studyId;
  addSession(db, st, c[0], {"C", 0.5, 0.25, 0.25, 0.125, {}});
  addSession(db, st, c[0],
             {"CF",
              0.5,
              0.125,
              0.125,
              0.0625,
              pressesEvery(30, 37),
              pressesEvery(10, 37, 811),
              {100, 101}});
  addSession(db, st, c[0], {"F", 0.5, 0.5, 0.0, 0.0, pressesEvery(60, 23)});
  addSession(db, st, c[1], {"C", 0.25, 0.1875, 0.0625, 0.0625, {}});
  addSession(db, st, c[1], {"CF", 0.25, 0.0625, 0.5, 0.25, pressesEvery(20, 41)});
  addSession(db, st, c[1], {"F", 0.25, 0.375, 0.0, 0.0, pressesEvery(10, 101)});
  addSession(db, st, c[2], {"C", 0.75, 0.3125, 0.125, 0.375, {}});
  addSession(db, st, c[2], {"CF", 0.75, 0.25, 0.25, 0.25, pressesEvery(30, 50)});
  addSession(db, st, c[2],
             {"F", 0.75, 0.4375, 0.0, 0.0, pressesEvery(40, 31), pressesEvery(10, 31, 20)});
  addSession(db, st, c[3], {"C", 1.0, 0.75, 0.5, 0.5, {}});
  addSession(db, st, c[3], {"CF", 1.0, 0.5, 0.0, 0.0, pressesEvery(5, 100)},
             store::RunStatus::kAborted);
  addOtherRun(db, st, {"simC", 0.5, 0.5, 0.0, 0.0, {}}, store::RunKind::kSimulated);
  addOtherRun(db, st, {"simC", 0.5, 0.625, 0.0, 0.0, {}}, store::RunKind::kSimulated);
  addOtherRun(db, st, {"C", 0.5, 0.5, 0.0, 0.0, {}}, store::RunKind::kPractice);
  return s;
}

}  // namespace acrl::test

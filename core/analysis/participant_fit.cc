#include "core/analysis/participant_fit.h"

#include <algorithm>
#include <cmath>

#include "core/analysis/reaction_delay.h"
#include "core/store/study_database.h"

namespace acrl::analysis {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

// 1.4826 · the median absolute deviation: the sd of a normal sample, robustly
double robustSd(const std::vector<double>& v) {
  const double m = median(v);
  std::vector<double> deviation;
  for (double x : v) deviation.push_back(std::abs(x - m));
  return 1.4826 * median(deviation);
}

// The sd of the half-normal distances on the side of `level` away from the nearer end of [0, 1]
void addNoiseDistances(const std::vector<StepRecord>& steps, const ChangeResponse& r,
                       std::vector<double>& distances) {
  const double side = r.toSignal < 0.5 ? 1.0 : -1.0;
  for (std::size_t i = r.settledBegin; i < r.settledEnd; ++i) {
    const double d = (steps[i].emg - r.toSignal) * side;
    if (d > 0.0) distances.push_back(d);
  }
}

// Spikes (after a fall) or drop-outs (after a rise) from kSettleSteps after the answer to the
// end of the plateau, as ControlFit describes them.
void countArtefacts(const std::vector<StepRecord>& steps, const ChangeResponse& r, ControlFit& fit,
                    std::vector<double>& dropoutLengths) {
  const std::size_t begin = r.changeIndex + static_cast<std::size_t>(r.delaySteps + kSettleSteps);
  const std::size_t end = r.settledEnd;
  if (begin + 2 >= end) return;
  const double mid = (r.fromSignal + r.toSignal) / 2.0;
  const bool rise = r.toSignal > r.fromSignal;  // after it the signal is flexed
  const auto past = [&](std::size_t i) { return (steps[i].emg > mid) == rise; };
  if (!rise) {
    fit.restStepsSeen += static_cast<std::int64_t>(end - begin);
    for (std::size_t i = begin + 1; i + 1 < end; ++i)
      if (!past(i) && past(i - 1) && past(i + 1)) ++fit.spikes;
    return;
  }
  fit.flexedStepsSeen += static_cast<std::int64_t>(end - begin);
  for (std::size_t i = begin + 1; i < end; ++i) {
    if (past(i) || !past(i - 1)) continue;  // a drop-out starts at i
    ++fit.dropouts;
    std::size_t j = i;
    while (j < end && !past(j)) ++j;
    if (j < end) dropoutLengths.push_back(static_cast<double>(j - i));
    i = j;
  }
}

int stepPresses(const StepRecord& r) { return r.rewardCount + r.punishCount + r.refusedCount; }

bool targetMoves(const std::vector<StepRecord>& steps, std::size_t i) {
  return i > 0 && steps[i].targetRad != steps[i - 1].targetRad;
}

// Presses that were the deserved one when each press judges the step `lag` before it.
std::int64_t agreeing(const std::vector<LoggedRun>& runs, int lag, std::int64_t& judged) {
  std::int64_t agree = 0;
  judged = 0;
  for (const LoggedRun& run : runs) {
    const std::vector<StepRecord>& s = run.steps;
    for (std::size_t i = static_cast<std::size_t>(lag); i < s.size(); ++i) {
      if (s[i].rewardCount + s[i].punishCount == 0) continue;
      const bool reward = deservesReward(s, i - static_cast<std::size_t>(lag), run.thresholdRad);
      agree += reward ? s[i].rewardCount : s[i].punishCount;
      judged += s[i].rewardCount + s[i].punishCount;
    }
  }
  return agree;
}

// rewardBias and accuracy from the presses judged at `lag` (FeedbackFit's formulas)
void fitBalance(const std::vector<LoggedRun>& runs, int lag, FeedbackFit& fit) {
  double rewardGivenReward = 0, deservedReward = 0, rewardGivenPunish = 0, deservedPunish = 0;
  for (const LoggedRun& run : runs) {
    const std::vector<StepRecord>& s = run.steps;
    for (std::size_t i = static_cast<std::size_t>(lag); i < s.size(); ++i) {
      const int n = s[i].rewardCount + s[i].punishCount;
      if (n == 0) continue;
      if (deservesReward(s, i - static_cast<std::size_t>(lag), run.thresholdRad)) {
        rewardGivenReward += s[i].rewardCount;
        deservedReward += n;
      } else {
        rewardGivenPunish += s[i].rewardCount;
        deservedPunish += n;
      }
    }
  }
  if (deservedReward < 10 || deservedPunish < 10) return;
  const double pR = rewardGivenReward / deservedReward;
  const double qR = rewardGivenPunish / deservedPunish;
  const double bias = std::clamp(pR + qR - 1.0, -1.0, 1.0);
  fit.rewardBias = bias;
  if (std::abs(bias) < 1.0)
    fit.accuracy = std::clamp((1.0 + (pR - qR) / (1.0 - std::abs(bias))) / 2.0, 0.0, 1.0);
}

}  // namespace

std::optional<ControlFit> fitControl(const std::vector<LoggedRun>& runs) {
  std::vector<double> delays, distances, dropoutLengths;
  ControlFit fit;
  // the least-squares line of the answers' sizes against their step, in windows
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const LoggedRun& run : runs) {
    for (const ChangeResponse& r : setPointResponses(run.steps)) {
      delays.push_back(r.delaySteps);
      const double x = static_cast<double>(r.step) / run.windowSteps;
      const double y = (r.toSignal - r.fromSignal) / (r.toIdeal - r.fromIdeal);
      n += 1;
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      addNoiseDistances(run.steps, r, distances);
      countArtefacts(run.steps, r, fit, dropoutLengths);
    }
  }
  if (delays.empty()) return std::nullopt;
  fit.changes = static_cast<int>(delays.size());
  fit.delayMeanSteps = median(delays);
  fit.delaySdSteps = robustSd(delays);
  const double spread = n * sxx - sx * sx;
  const double slope = spread > 0.0 ? (n * sxy - sx * sy) / spread : 0.0;
  fit.fatiguePerWindow = std::max(0.0, -slope);
  fit.amplitude = (sy + fit.fatiguePerWindow * sx) / n;  // the line through the mean, at x = 0
  fit.noiseSd = distances.empty() ? 0.0 : median(distances) / 0.6745;
  if (fit.restStepsSeen > 0)
    fit.spikeRate = static_cast<double>(fit.spikes) / static_cast<double>(fit.restStepsSeen);
  if (fit.flexedStepsSeen > 0)
    fit.dropoutRate = static_cast<double>(fit.dropouts) / static_cast<double>(fit.flexedStepsSeen);
  if (!dropoutLengths.empty())
    fit.dropoutSteps = static_cast<int>(std::lround(median(dropoutLengths)));
  return fit;
}

bool deservesReward(const std::vector<StepRecord>& steps, std::size_t i, double thresholdRad) {
  const double error = std::abs(steps[i].errorRad);
  if (error < thresholdRad) return true;
  return i > 0 && error < std::abs(steps[i - 1].errorRad);
}

std::optional<FeedbackFit> fitFeedback(const std::vector<LoggedRun>& runs) {
  FeedbackFit fit;
  std::int64_t restPresses = 0, movingPresses = 0;
  for (const LoggedRun& run : runs) {
    for (std::size_t i = 0; i < run.steps.size(); ++i) {
      const int presses = stepPresses(run.steps[i]);
      fit.presses += presses;
      if (targetMoves(run.steps, i)) {
        ++fit.movingSteps;
        movingPresses += presses;
      } else {
        ++fit.restSteps;
        restPresses += presses;
      }
    }
  }
  if (fit.presses == 0 || fit.restSteps == 0) return std::nullopt;
  fit.pressesPerRun = static_cast<double>(fit.presses) / static_cast<double>(runs.size());
  fit.pressesPerStep = static_cast<double>(restPresses) / static_cast<double>(fit.restSteps);
  if (fit.movingSteps > 0 && restPresses > 0)
    fit.movingFactor = static_cast<double>(movingPresses) / static_cast<double>(fit.movingSteps) /
                       fit.pressesPerStep;
  double best = -1.0;
  for (int lag = 0; lag <= kMaxPressDelaySteps; ++lag) {
    std::int64_t judged = 0;
    const std::int64_t agree = agreeing(runs, lag, judged);
    if (judged == 0) continue;
    const double share = static_cast<double>(agree) / static_cast<double>(judged);
    if (share > best) {
      best = share;
      fit.pressDelaySteps = lag;
    }
  }
  if (best < 0.0) return fit;  // only refused presses: nothing judged
  fit.agreement = best;
  fitBalance(runs, fit.pressDelaySteps, fit);
  return fit;
}

ParticipantFit fitParticipant(const ParticipantRuns& runs) {
  ParticipantFit out;
  human::HumanParams& p = out.params;
  out.control = fitControl(runs.control);
  out.dualTaskControl = fitControl(runs.dualTask);
  out.feedback = fitFeedback(runs.feedback);
  out.dualTaskFeedback = fitFeedback(runs.dualTask);
  const auto keep = [&out](const char* name) { out.kept.push_back(name); };

  const std::optional<ControlFit>& control = out.control ? out.control : out.dualTaskControl;
  if (control) {
    p.control.delayMeanSteps = control->delayMeanSteps;
    p.control.delaySdSteps = control->delaySdSteps;
    p.control.amplitude = std::clamp(control->amplitude, 0.0, 1.0);
    p.control.fatiguePerWindow = std::min(1.0, control->fatiguePerWindow);
    p.control.noiseSd = std::min(1.0, control->noiseSd);
    if (control->restStepsSeen > 0) p.control.spikeRate = control->spikeRate;
    if (control->flexedStepsSeen > 0) p.control.dropoutRate = control->dropoutRate;
    if (control->dropoutSteps) p.control.dropoutSteps = *control->dropoutSteps;
  } else {
    for (const char* k : {"control.delayMeanSteps", "control.delaySdSteps", "control.amplitude",
                          "control.fatiguePerWindow", "control.noiseSd"})
      keep(k);
  }
  if (!control || control->restStepsSeen == 0) keep("control.spikeRate");
  if (!control || control->flexedStepsSeen == 0) keep("control.dropoutRate");
  if (!control || !control->dropoutSteps) keep("control.dropoutSteps");
  if (out.control && out.dualTaskControl) {
    p.dualTask.extraDelaySteps =
        std::max(0.0, out.dualTaskControl->delayMeanSteps - out.control->delayMeanSteps);
    if (out.control->noiseSd > 0.0)
      p.dualTask.noiseFactor =
          std::clamp(out.dualTaskControl->noiseSd / out.control->noiseSd, 1.0, 10.0);
    else
      keep("dualTask.noiseFactor");
  } else {
    keep("dualTask.extraDelaySteps");
    keep("dualTask.noiseFactor");
  }

  const std::optional<FeedbackFit>& feedback = out.feedback ? out.feedback : out.dualTaskFeedback;
  if (feedback) {
    p.feedback.pressesPerStep = std::min(1.0, feedback->pressesPerStep);
    p.feedback.movingFactor = std::min(1.0, feedback->movingFactor);
    p.feedback.pressDelaySteps = feedback->pressDelaySteps;
    if (feedback->rewardBias) p.feedback.rewardBias = *feedback->rewardBias;
    if (feedback->accuracy) p.feedback.accuracy = *feedback->accuracy;
  } else {
    for (const char* k :
         {"feedback.pressesPerStep", "feedback.movingFactor", "feedback.pressDelaySteps"})
      keep(k);
  }
  if (!feedback || !feedback->rewardBias) keep("feedback.rewardBias");
  if (!feedback || !feedback->accuracy) keep("feedback.accuracy");
  if (out.feedback && out.dualTaskFeedback && out.feedback->pressesPerStep > 0.0) {
    p.dualTask.feedbackFactor =
        std::min(1.0, out.dualTaskFeedback->pressesPerStep / out.feedback->pressesPerStep);
  } else {
    keep("dualTask.feedbackFactor");
  }
  return out;
}

ParticipantRuns loadParticipantRuns(const store::StudyDatabase& db, const std::string& code,
                                    const std::string& study) {
  try {
    std::vector<store::ParticipantRow> found;
    bool studyFound = study.empty();
    for (const store::StudyRow& s : db.studies()) {
      if (!study.empty() && s.name != study) continue;
      studyFound = true;
      for (const store::ParticipantRow& p : db.participants(s.id))
        if (p.code == code) found.push_back(p);
    }
    if (!studyFound) throw UnknownParticipantError(db.path() + " has no study \"" + study + "\"");
    if (found.empty())
      throw UnknownParticipantError(
          db.path() + " has no participant " + code +
          (study.empty() ? std::string() : " in study \"" + study + "\""));
    if (found.size() > 1)
      throw UnknownParticipantError(code + " is enrolled in " + std::to_string(found.size()) +
                                    " studies of " + db.path() + "; name one with --study");
    ParticipantRuns out;
    out.code = code;
    for (const store::RunRow& row : db.participantRuns(found[0].id)) {
      if (row.status != store::RunStatus::kComplete || row.info.kind != store::RunKind::kSession)
        continue;
      const Parameters params = store::runParameters(row.info);
      LoggedRun run{row.id, db.steps(row.id), params.task.reward.thresholdRad,
                    params.task.trajectory.windowSteps};
      if (run.steps.empty()) continue;
      if (row.info.condition == "C") out.control.push_back(std::move(run));
      if (row.info.condition == "CF") out.dualTask.push_back(std::move(run));
      if (row.info.condition == "F") out.feedback.push_back(std::move(run));
    }
    return out;
  } catch (const store::StoreError& e) {
    throw AnalysisError(e.what());
  }
}

}  // namespace acrl::analysis

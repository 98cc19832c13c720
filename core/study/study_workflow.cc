#include "core/study/study_workflow.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/random/rng.h"
#include "core/study/randomizer.h"

namespace acrl {
namespace {

using S = WorkflowState;
using A = WorkflowAction;

// keeps the practice seeds apart from the parts' (study_database.cc's runSeed())
constexpr std::uint64_t kPracticeSalt = 0x70726163;  // "prac"

bool live(S s) { return s == S::kPracticeRunning || s == S::kPartRunning; }

// the steps that have a participant's part at hand
bool partStep(S s) { return s == S::kPartReady || s == S::kInstructions || s == S::kBreak; }

}  // namespace

Refusal StudyWorkflow::selectStudy(const std::optional<StudyFacts>& study) {
  if (live(m_state)) return Refusal::kRunLive;
  if (m_state != S::kStudy) return Refusal::kNotInThisState;
  m_study = study;
  return Refusal::kNone;
}

Refusal StudyWorkflow::selectParticipant(const std::optional<ParticipantFacts>& participant) {
  if (live(m_state)) return Refusal::kRunLive;
  if (m_state != S::kParticipant) return Refusal::kNotInThisState;
  clearParticipant();
  m_participant = participant;
  if (participant) m_next = participant->nextPosition < 0 ? kParts : participant->nextPosition;
  return Refusal::kNone;
}

void StudyWorkflow::clearParticipant() {
  m_participant.reset();
  m_consentValid = false;
  m_next = 0;
  m_practicesRun = 0;
  m_lastRunEnd.reset();
}

bool StudyWorkflow::runLive() const { return live(m_state); }

Refusal StudyWorkflow::runRefusal(const Condition& condition) const {
  if (m_outsideRunLive) return Refusal::kRunLive;
  if (!m_consentValid) return Refusal::kNoConsent;  // the consent gate: no consent, no run
  if (condition.control == ControlKind::kHuman && !m_armband.ready)
    return Refusal::kArmbandNotReady;
  return Refusal::kNone;
}

Refusal StudyWorkflow::nextRefusal() const {
  switch (m_state) {
    case S::kStudy:
      return m_study ? Refusal::kNone : Refusal::kNoStudy;
    case S::kParticipant:
      if (!m_participant) return Refusal::kNoParticipant;
      return m_participant->withdrawn ? Refusal::kParticipantWithdrawn : Refusal::kNone;
    case S::kConsent:
      return m_consentValid ? Refusal::kNone : Refusal::kNoConsent;
    case S::kArmband:
      return armbandNeeded() && !m_armband.ready ? Refusal::kArmbandNotReady : Refusal::kNone;
    default:
      return Refusal::kNotInThisState;
  }
}

Refusal StudyWorkflow::backRefusal() const {
  switch (m_state) {
    case S::kStudy:
      return Refusal::kAtFirstStep;
    case S::kBreak:
    case S::kComments:
      return Refusal::kPartRecorded;
    case S::kDone:
      return Refusal::kSessionComplete;
    default:
      return Refusal::kNone;
  }
}

Refusal StudyWorkflow::refusal(WorkflowAction action) const {
  if (live(m_state)) return Refusal::kRunLive;  // nothing but the run's end, until it ends
  switch (action) {
    case A::kNext:
      return nextRefusal();
    case A::kBack:
      return backRefusal();
    case A::kNewStudy:
      return m_state == S::kStudy ? Refusal::kNone : Refusal::kNotInThisState;
    case A::kRunSimulated:
      if (m_state != S::kStudy) return Refusal::kNotInThisState;
      return m_study ? Refusal::kNone : Refusal::kNoStudy;
    case A::kEnrol:
      return m_state == S::kParticipant ? Refusal::kNone : Refusal::kNotInThisState;
    case A::kRunPractice:
      if (m_state != S::kPractice && m_state != S::kPracticeDone) return Refusal::kNotInThisState;
      return runRefusal(*findCondition("CF"));
    case A::kContinue:
      return m_state == S::kPractice || m_state == S::kPracticeDone ? Refusal::kNone
                                                                    : Refusal::kNotInThisState;
    case A::kShowInstructions:
      return partStep(m_state) ? Refusal::kNone : Refusal::kNotInThisState;
    case A::kStartPart:
      if (m_state == S::kPartReady || m_state == S::kBreak) return Refusal::kInstructionsNotShown;
      if (m_state != S::kInstructions) return Refusal::kNotInThisState;
      return runRefusal(partCondition(m_next));
    case A::kSaveComments:
      return m_state == S::kComments ? Refusal::kNone : Refusal::kNotInThisState;
    case A::kNextParticipant:
      return m_state == S::kDone ? Refusal::kNone : Refusal::kNotInThisState;
    case A::kWithdraw:
      if (!m_participant) return Refusal::kNoParticipant;
      return m_participant->withdrawn ? Refusal::kParticipantWithdrawn : Refusal::kNone;
  }
  return Refusal::kNotInThisState;
}

void StudyWorkflow::next() {
  switch (m_state) {
    case S::kStudy:
      m_state = S::kParticipant;
      break;
    case S::kParticipant:  // a participant with every part done has only the comments left
      m_state = m_next >= kParts ? S::kComments : S::kConsent;
      break;
    case S::kConsent:
      m_state = S::kArmband;
      break;
    default:  // kArmband: the practice is offered, to a resuming participant too
      m_state = S::kPractice;
      break;
  }
}

void StudyWorkflow::back() {
  switch (m_state) {
    case S::kParticipant:
      clearParticipant();
      m_state = S::kStudy;
      break;
    case S::kConsent:
      m_state = S::kParticipant;
      break;
    case S::kArmband:
      m_state = S::kConsent;
      break;
    case S::kPractice:
    case S::kPracticeDone:
      m_state = S::kArmband;
      break;
    case S::kPartReady:
      m_state = S::kPractice;
      break;
    default:  // kInstructions: the instructions leave the participant's window
      m_state = S::kPartReady;
      break;
  }
}

Refusal StudyWorkflow::apply(WorkflowAction action) {
  const Refusal why = refusal(action);
  if (why != Refusal::kNone) return why;
  switch (action) {
    case A::kNext:
      next();
      break;
    case A::kBack:
      back();
      break;
    case A::kNewStudy:
    case A::kRunSimulated:
    case A::kEnrol:
      break;  // the step stays; a new study or participant is then selected
    case A::kRunPractice:
      ++m_practicesRun;
      m_state = S::kPracticeRunning;
      break;
    case A::kContinue:
      m_state = S::kPartReady;
      m_lastRunEnd.reset();  // the practice's end says nothing of the parts
      break;
    case A::kShowInstructions:
      m_state = S::kInstructions;
      break;
    case A::kStartPart:
      m_state = S::kPartRunning;
      break;
    case A::kSaveComments:
      m_state = S::kDone;
      break;
    case A::kNextParticipant:
    case A::kWithdraw:
      clearParticipant();
      m_state = S::kParticipant;
      break;
  }
  return Refusal::kNone;
}

Refusal StudyWorkflow::runEnded(RunEnd end) {
  if (!live(m_state)) return Refusal::kNoRunLive;
  m_lastRunEnd = end;
  if (m_state == S::kPracticeRunning) {
    m_state = S::kPracticeDone;
  } else if (end != RunEnd::kFinished) {
    m_state = S::kInstructions;  // the same part again, its instructions back on the screen
  } else {
    ++m_next;
    m_state = m_next >= kParts ? S::kComments : S::kBreak;
  }
  return Refusal::kNone;
}

int StudyWorkflow::position() const { return m_participant && m_next < kParts ? m_next : -1; }

int StudyWorkflow::partsDone() const { return m_participant ? m_next : 0; }

const Condition& StudyWorkflow::partCondition(int position) const {
  if (!m_participant) throw std::logic_error("StudyWorkflow::partCondition: no participant");
  if (position < 0 || position >= kParts)
    throw std::out_of_range("StudyWorkflow::partCondition: position " + std::to_string(position));
  const ConditionOrder& order =
      conditionOrders().at(static_cast<std::size_t>(m_participant->conditionOrder));
  return *findCondition(order[static_cast<std::size_t>(position)]);
}

PlannedRun StudyWorkflow::plannedPart() const {
  if (!m_study || position() < 0)
    throw std::logic_error("StudyWorkflow::plannedPart: no part left");
  PlannedRun run;
  run.condition = &partCondition(m_next);
  run.seed = m_participant->partSeeds[static_cast<std::size_t>(m_next)];
  run.steps = m_study->partSteps;
  run.orderPosition = m_next;
  return run;
}

PlannedRun StudyWorkflow::plannedPractice() const {
  if (!m_study || !m_participant)
    throw std::logic_error("StudyWorkflow::plannedPractice: no study or participant");
  PlannedRun run;
  run.condition = findCondition("CF");
  // one seed per participant and repetition, below 2^53 like the parts' seeds
  const std::uint64_t repetition = static_cast<std::uint64_t>(m_participant->enrolIndex) * 65536 +
                                   static_cast<std::uint64_t>(m_practicesRun);
  run.seed = mixSeed(mixSeed(m_study->seed, kPracticeSalt), repetition) >> 11;
  run.steps = practiceSteps(m_study->stepMs);
  run.practice = true;
  return run;
}

std::vector<PlannedRun> StudyWorkflow::plannedSimulatedRuns(const StudyFacts& study, int seeds) {
  std::vector<PlannedRun> runs;
  for (const char* code : {"simCF", "simC"}) {
    for (int k = 0; k < seeds; ++k) {
      PlannedRun run;
      run.condition = findCondition(code);
      run.seed = study.seed * 1000 + static_cast<std::uint64_t>(k) + 1;
      run.steps = study.partSteps;
      runs.push_back(run);
    }
  }
  return runs;
}

bool StudyWorkflow::armbandNeeded() const {
  if (!m_participant) return false;
  for (int p = m_next; p < kParts; ++p)
    if (partCondition(p).control == ControlKind::kHuman) return true;
  return false;  // only F left (the optional practice checks the armband itself)
}

const Condition* StudyWorkflow::armbandCondition() const {
  if (!m_participant) return nullptr;
  for (int p = m_next; p < kParts; ++p)
    if (partCondition(p).control == ControlKind::kHuman) return &partCondition(p);
  return findCondition("CF");
}

ParticipantScreen StudyWorkflow::participantScreen() const {
  if (m_outsideRunLive) return ParticipantScreen::kRobot;  // whoever started the run
  switch (m_state) {
    case S::kPractice:
      return ParticipantScreen::kPracticeInstructions;
    case S::kPracticeRunning:
    case S::kPartRunning:
      return ParticipantScreen::kRobot;
    case S::kPracticeDone:
      return ParticipantScreen::kPracticeOver;
    case S::kInstructions:
      return ParticipantScreen::kInstructions;
    case S::kBreak:
      return ParticipantScreen::kBreak;
    case S::kComments:
    case S::kDone:
      return ParticipantScreen::kThanks;
    default:
      return ParticipantScreen::kWelcome;
  }
}

const Condition* StudyWorkflow::screenCondition() const {
  switch (participantScreen()) {
    case ParticipantScreen::kPracticeInstructions:
      return findCondition("CF");
    case ParticipantScreen::kInstructions:
      return &partCondition(m_next);
    default:
      return nullptr;
  }
}

QuitMeaning StudyWorkflow::quitMeaning() const {
  if (live(m_state)) return QuitMeaning::kAbortsLiveRun;
  if (m_state == S::kStudy || m_state == S::kParticipant || m_state == S::kDone)
    return QuitMeaning::kNothingToLose;
  return QuitMeaning::kLeavesParticipantUnfinished;
}

std::int64_t StudyWorkflow::practiceSteps(double stepMs) {
  return std::llround(kPracticeSeconds * 1000.0 / stepMs);
}

std::int64_t StudyWorkflow::durationMs(std::int64_t steps, double stepMs) {
  return std::llround(static_cast<double>(steps) * stepMs);
}

std::string StudyWorkflow::clockText(std::int64_t milliseconds) {
  const std::int64_t s = (std::max<std::int64_t>(0, milliseconds) + 999) / 1000;
  const std::int64_t seconds = s % 60;
  return std::to_string(s / 60) + (seconds < 10 ? ":0" : ":") + std::to_string(seconds);
}

std::string StudyWorkflow::partLengthText() const {
  if (!m_study) throw std::logic_error("StudyWorkflow::partLengthText: no study");
  return clockText(durationMs(m_study->partSteps, m_study->stepMs));
}

std::string StudyWorkflow::timeLeftText(std::int64_t stepsTaken) const {
  if (!m_study) throw std::logic_error("StudyWorkflow::timeLeftText: no study");
  const std::int64_t steps =
      m_state == S::kPracticeRunning ? practiceSteps(m_study->stepMs) : m_study->partSteps;
  const std::int64_t left = m_state == S::kPracticeRunning || m_state == S::kPartRunning
                                ? std::max<std::int64_t>(0, steps - stepsTaken)
                                : steps;
  return clockText(durationMs(left, m_study->stepMs));
}

std::string_view refusalName(Refusal refusal) {
  static constexpr std::array<std::string_view, 13> kNames = {
      "kNone",           "kNotInThisState",       "kAtFirstStep",
      "kNoStudy",        "kNoParticipant",        "kParticipantWithdrawn",
      "kNoConsent",      "kArmbandNotReady",      "kRunLive",
      "kNoRunLive",      "kInstructionsNotShown", "kPartRecorded",
      "kSessionComplete"};
  return kNames.at(static_cast<std::size_t>(refusal));
}

std::string_view stateName(WorkflowState state) {
  static constexpr std::array<std::string_view, 13> kNames = {
      "kStudy",           "kParticipant",  "kConsent",   "kArmband",      "kPractice",
      "kPracticeRunning", "kPracticeDone", "kPartReady", "kInstructions", "kPartRunning",
      "kBreak",           "kComments",     "kDone"};
  return kNames.at(static_cast<std::size_t>(state));
}

}  // namespace acrl

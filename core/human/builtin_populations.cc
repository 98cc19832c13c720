#include "core/human/builtin_populations.h"

namespace acrl::human {

using D = Distribution;

Population evenPopulation() {
  Population p;
  p.name = "even";
  p.description =
      "The first demo participants: noise, delay, press rate and accuracy spread evenly over "
      "the participants, the delay fixed per participant, no other effect of the human model.";
  // u = i / (n - 1) over the participants; the delay and the press rate use u shifted by one
  // participant, so that a noisy controller is not always also the most eager trainer
  p.control = {{"delayMeanSteps", D::spread(0.0, 8.0, 1)},
               {"delaySdSteps", D::fixed(0.0)},
               {"amplitude", D::fixed(1.0)},
               {"noiseSd", D::spread(0.05, 0.10)},
               {"spikeRate", D::fixed(0.0)},
               {"dropoutRate", D::fixed(0.0)},
               {"dropoutSteps", D::fixed(0.0)},
               {"fatiguePerWindow", D::fixed(0.0)}};
  p.dualTask = {{"noiseFactor", D::fixed(1.0)},
                {"extraDelaySteps", D::fixed(0.0)},
                {"feedbackFactor", D::fixed(1.0)}};
  FeedbackStyleShare style;
  style.name = "even";
  style.feedback = {{"pressesPerStep", D::spread(0.05, 0.10, 1)},
                    {"movingFactor", D::fixed(1.0)},
                    {"rewardBias", D::fixed(0.0)},
                    {"accuracy", D::spread(0.7, 0.2)},
                    {"pressDelaySteps", D::fixed(0.0)}};
  p.feedbackStyles.push_back(style);
  return p;
}

Population paper2017Population() {
  Population p;
  p.name = "paper2017";
  p.description =
      "Tuned to Mathewson & Pilarski (2017): a reaction delay of about 20 steps, noisier and "
      "later control and sparser feedback in C+F, two feedback styles (under and over 400 "
      "presses per run in F), and feedback that drops while the target moves.";
  p.control = {
      // "about 20 steps (about 660 ms)" after each set-point change: the grey bands at steps
      // 5-25 and 400-420 of Fig. 2
      {"delayMeanSteps", D::normal(20.0, 3.0, 12.0, 28.0)},
      // the bands are about 20 steps wide: a participant's own delay varies by a few steps
      // from one change to the next
      {"delaySdSteps", D::normal(4.0, 1.0, 2.0, 7.0)},
      // Fig. 2's mean EMG stays below the ideal plateau of 1: a comfortable flexion, not a
      // maximal one
      {"amplitude", D::normal(0.85, 0.05, 0.7, 1.0)},
      // the simulated EMG's N(0, 0.05) (the paper's sim conditions), a little more for a Myo
      {"noiseSd", D::normal(0.06, 0.015, 0.03, 0.1)},
      // not reported by the paper; rare, brief Myo artefacts that show in a run without
      // dominating its EMG error
      {"spikeRate", D::fixed(0.002)},
      {"dropoutRate", D::fixed(0.001)},
      {"dropoutSteps", D::fixed(8.0)},
      // not reported by the paper: a slow loss of 0.5 % of the plateau per 24 s window, about
      // 6 % over a run of 13 windows
      {"fatiguePerWindow", D::normal(0.005, 0.002, 0.0, 0.01)}};
  p.dualTask = {
      // Fig. 2 and Fig. 5: more variable EMG in C+F than in C ("concentrating on both control
      // and feedback is difficult")
      {"noiseFactor", D::normal(1.3, 0.15, 1.0, 2.0)},
      // Fig. 2: later corrections in C+F
      {"extraDelaySteps", D::normal(4.0, 2.0, 0.0, 10.0)},
      // Fig. 3 and Fig. 6: feedback sparser in C+F than in F, "a subject-specific trend"
      {"feedbackFactor", D::normal(0.7, 0.15, 0.35, 1.0)}};
  // Fig. 3: feedback drops while the target moves (steps 400-450); people "wait for the robot
  // to find stability" and press at the steady states
  const D moving = D::normal(0.3, 0.1, 0.05, 0.6);
  // not reported by the paper: no leaning on average, some participants one way or the other
  const D bias = D::normal(0.0, 0.15, -0.5, 0.5);
  // not reported by the paper for people: the simulated trainer's 0.8 (its sim(C+F))
  const D accuracy = D::normal(0.8, 0.08, 0.6, 0.95);
  // a judgement comes about one reaction time (20 steps, 660 ms) after what it judges
  const D pressDelay = D::normal(20.0, 4.0, 8.0, 35.0);
  // Fig. 6: two styles, fewer and more than 400 presses per run; in F about 90 % of a run's
  // 10400 steps are at rest, so 0.036 presses per step stays under 400 and 0.05 goes over
  FeedbackStyleShare sparing;
  sparing.name = "sparing";
  sparing.weight = 0.5;
  sparing.feedback = {{"pressesPerStep", D::normal(0.022, 0.007, 0.008, 0.036)},
                      {"movingFactor", moving},
                      {"rewardBias", bias},
                      {"accuracy", accuracy},
                      {"pressDelaySteps", pressDelay}};
  FeedbackStyleShare generous = sparing;
  generous.name = "generous";
  generous.feedback["pressesPerStep"] = D::normal(0.09, 0.025, 0.05, 0.15);
  p.feedbackStyles = {sparing, generous};
  return p;
}

}  // namespace acrl::human

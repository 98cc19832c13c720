// The whole pipeline on the real Myo recordings of tests/data/myo-readings: calibrated on the
// first 10 s of each flexion file, the control signal must separate flexion from rest on the
// rest of the file, and read the rest-only file as rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <tuple>
#include <vector>

#include "core/emg/emg_calibrator.h"
#include "core/emg/myo_readings_file.h"
#include "core/emg/recorded_emg_control.h"
#include "core/stats/roc.h"

namespace acrl {
namespace {

constexpr double kCalibrationS = 10.0;
constexpr double kIgnoreAfterCueS = 0.5;

std::string dataFile(const std::string& session, const std::string& name) {
  return std::string(ACRL_SOURCE_DIR) + "/tests/data/myo-readings/" + session + "/" + name;
}

// AUC of the per-step control signal against the cue label of each step's last sample, over
// the steps after the calibration, leaving out those within kIgnoreAfterCueS of a cue change
double separationAuc(const EmgRecording& rec, const std::vector<double>& signal,
                     const EmgPipelineConfig& config) {
  const EmgStepClock clock(config.stepMs, rec.sampleRateHz());
  std::vector<double> rest, flex;
  std::int64_t lastChange = -1000000;
  std::size_t sample = 0;
  for (std::size_t s = 0; s < signal.size(); ++s) {
    const std::int64_t last = clock.endPosition(static_cast<std::int64_t>(s)) - 1;
    for (; sample <= static_cast<std::size_t>(last); ++sample)
      if (sample > 0 && rec.labels[sample] != rec.labels[sample - 1])
        lastChange = static_cast<std::int64_t>(sample);
    const double timeS = static_cast<double>(last) / rec.sampleRateHz();
    const double sinceChangeS = static_cast<double>(last - lastChange) / rec.sampleRateHz();
    if (timeS < kCalibrationS || sinceChangeS < kIgnoreAfterCueS) continue;
    (rec.labels[static_cast<std::size_t>(last)] == 0 ? rest : flex).push_back(signal[s]);
  }
  EXPECT_GT(rest.size(), 500u);
  EXPECT_GT(flex.size(), 500u);
  return rocAuc(rest, flex);
}

class EmgSeparation : public ::testing::TestWithParam<std::tuple<std::string, EmgReduction>> {};

TEST_P(EmgSeparation, FlexionSeparatesFromRestAfterCalibration) {
  const auto& [session, reduction] = GetParam();
  const EmgRecording rec = readMyoReadingsFile(dataFile(session, "1.txt"));
  EmgPipelineConfig config;
  config.reduction = reduction;
  const EmgCalibration cal = calibrateFromRecording(rec, config, kCalibrationS);
  const std::vector<double> signal = recordedControlSignal(rec, config, cal);
  const double auc = separationAuc(rec, signal, config);
  std::cout << "[ AUC      ] " << session << "/1.txt, " << emgReductionName(reduction) << ": "
            << auc << " (method " << cal.method << ", rest " << cal.rest << ", flex " << cal.flex
            << " counts)\n";
  RecordProperty("auc", std::to_string(auc));
  EXPECT_GE(auc, 0.97);
}

INSTANTIATE_TEST_SUITE_P(
    MyoReadings, EmgSeparation,
    ::testing::Combine(::testing::Values("21547-1", "78945-1"),
                       ::testing::Values(EmgReduction::kContrast, EmgReduction::kPrincipal,
                                         EmgReduction::kMean)),
    [](const ::testing::TestParamInfo<std::tuple<std::string, EmgReduction>>& p) {
      return "s" + std::get<0>(p.param).substr(0, 5) + "_" + emgReductionName(std::get<1>(p.param));
    });

class EmgRecordings : public ::testing::TestWithParam<std::string> {};

TEST_P(EmgRecordings, RestOnlyRecordingReadsAsRest) {
  const EmgPipelineConfig config;
  const EmgCalibration cal = calibrateFromRecording(
      readMyoReadingsFile(dataFile(GetParam(), "1.txt")), config, kCalibrationS);
  const EmgRecording rest = readMyoReadingsFile(dataFile(GetParam(), "0.txt"));
  const std::vector<double> signal = recordedControlSignal(rest, config, cal);
  // after the window has filled
  int below = 0, counted = 0;
  for (std::size_t s = 10; s < signal.size(); ++s, ++counted) below += signal[s] < 0.5;
  const double fraction = static_cast<double>(below) / counted;
  std::cout << "[ REST     ] " << GetParam() << "/0.txt: " << fraction * 100.0
            << " % of steps below 0.5\n";
  RecordProperty("rest_fraction", std::to_string(fraction));
  EXPECT_GE(fraction, 0.9);
}

// The study window's calibration (5 s relaxed, then 5 s flexed, cued by time) on the samples
// [first, first + 2000) of a recording; throws as EmgCalibrator::fromLabels() does.
EmgCalibration calibrateCued(const EmgRecording& rec, std::size_t first,
                             const EmgPipelineConfig& config) {
  EmgCalibrator cal(config);
  for (std::size_t i = first; i < first + 2000 && i < rec.samples.size(); ++i)
    cal.add(rec.samples[i], i - first >= 1000);
  return cal.fromLabels();
}

TEST_P(EmgRecordings, EveryCuedCalibrationOfTheFlexionFilePassesComfortably) {
  // 1.txt alternates rest and flexion about every 5 s from rest: a calibration starts at each
  // rest cue that has 10 s of recording after it
  const EmgRecording rec = readMyoReadingsFile(dataFile(GetParam(), "1.txt"));
  const EmgPipelineConfig config;
  int calibrations = 0;
  for (std::size_t first = 0; first + 2000 <= rec.samples.size(); ++first) {
    if (rec.labels[first] != 0 || (first > 0 && rec.labels[first - 1] == 0)) continue;
    const EmgCalibration c = calibrateCued(rec, first, config);
    std::cout << "[ SEPARATE ] " << GetParam() << "/1.txt from " << first / 200.0
              << " s: d = " << c.separation << "\n";
    EXPECT_GE(c.separation, 1.5 * config.minSeparation) << "from sample " << first;
    ++calibrations;
  }
  EXPECT_EQ(calibrations, 5);
}

TEST_P(EmgRecordings, RestOnlyStreamIsRefusedAtEveryOffset) {
  // the complaint: "rest 33.9, flexion 34.1. Ready." on a stream with no rest/flex contrast
  const EmgRecording rec = readMyoReadingsFile(dataFile(GetParam(), "0.txt"));
  const EmgPipelineConfig config;
  int refused = 0, tried = 0;
  double worst = 0.0;
  for (std::size_t first = 0; first + 2000 <= rec.samples.size(); first += 50, ++tried) {
    try {
      const EmgCalibration c = calibrateCued(rec, first, config);
      ADD_FAILURE() << "accepted from sample " << first << " with d = " << c.separation;
    } catch (const EmgSeparationError& e) {
      ++refused;
      worst = std::max(worst, e.refused().separation);
    } catch (const EmgCalibrationError&) {
      ++refused;  // flexion no stronger than rest at all
    }
  }
  std::cout << "[ SEPARATE ] " << GetParam() << "/0.txt: " << refused << " of " << tried
            << " refused, largest d " << worst << "\n";
  EXPECT_EQ(refused, tried);
  EXPECT_GE(tried, 200);
}

INSTANTIATE_TEST_SUITE_P(MyoReadings, EmgRecordings, ::testing::Values("21547-1", "78945-1"),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           return "s" + p.param.substr(0, 5);
                         });

}  // namespace
}  // namespace acrl

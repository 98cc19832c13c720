// Stage 6 (control steps), the replay and the replayed control source.
#include "core/emg/recorded_emg_control.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "core/emg/emg_replay.h"

namespace acrl {
namespace {

// A pipeline that shows which sample it saw last: no high-pass, a one-sample window, channel
// 0 only, rest 0 and flex 127, so value = |ch0| / 127.
EmgPipelineConfig echoConfig() {
  EmgPipelineConfig c;
  c.highPassHz = 0.0;
  c.windowMs = 5.0;
  c.deadZone = 0.0;
  return c;
}

EmgCalibration echoCalibration() {
  EmgCalibration c;
  c.weights = {1, 0, 0, 0, 0, 0, 0, 0};
  c.rest = 0.0;
  c.flex = 127.0;
  return c;
}

double echo(std::int64_t index) { return static_cast<double>(index % 100) / 127.0; }

// sample at index i carries ch0 = i mod 100
EmgRecording recording(const std::vector<std::int64_t>& indices) {
  EmgRecording rec;
  rec.source = "/some/folder/pilot-07.csv";
  for (const std::int64_t i : indices) {
    myo::EmgSample s{};
    s[0] = static_cast<std::int8_t>(i % 100);
    rec.samples.push_back(s);
    rec.sampleIndices.push_back(i);
  }
  return rec;
}

std::vector<std::int64_t> range(std::int64_t from, std::int64_t to) {
  std::vector<std::int64_t> v;
  for (std::int64_t i = from; i < to; ++i) v.push_back(i);
  return v;
}

TEST(EmgStepClock, SixSamplesPerThirtyMsStepAt200Hz) {
  const EmgStepClock clock(30.0, 200.0);
  EXPECT_EQ(clock.endPosition(0), 6);
  EXPECT_EQ(clock.endPosition(1), 12);
  EXPECT_EQ(clock.endPosition(9999), 60000);
  EXPECT_EQ(clock.stepsIn(11980), 1996);  // 59.9 s / 0.03 s
  EXPECT_EQ(clock.stepsIn(5), 0);
  EXPECT_DOUBLE_EQ(clock.endTimeS(0), 0.03);
}

TEST(EmgStepClock, NonIntegerSamplesPerStepRoundUp) {
  // 25 ms at 200 Hz is 5 samples; 30 ms at 250 Hz is 7.5: step 0 ends after sample 7 (t = 28 ms)
  const EmgStepClock clock(30.0, 250.0);
  EXPECT_EQ(clock.endPosition(0), 8);
  EXPECT_EQ(clock.endPosition(1), 15);
  EXPECT_EQ(clock.stepsIn(15), 2);
  EXPECT_EQ(clock.stepsIn(14), 1);
}

TEST(RecordedEmgControl, StepTakesTheValueAfterItsLastSample) {
  const EmgRecording rec = recording(range(0, 600));
  RecordedEmgControl source(rec, echoConfig(), echoCalibration());
  ASSERT_EQ(source.length(), 100);
  for (std::int64_t s = 0; s < 100; ++s) ASSERT_DOUBLE_EQ(source.signal(s), echo(6 * s + 5)) << s;
  EXPECT_THROW(source.signal(100), std::out_of_range);
}

TEST(RecordedEmgControl, ValueHoldsThroughAGap) {
  // samples 6..11 lost: step 1 has none, so it keeps step 0's value
  std::vector<std::int64_t> idx = range(0, 6);
  for (std::int64_t i = 12; i < 24; ++i) idx.push_back(i);
  const EmgRecording rec = recording(idx);
  RecordedEmgControl source(rec, echoConfig(), echoCalibration());
  EXPECT_DOUBLE_EQ(source.signal(0), echo(5));
  EXPECT_DOUBLE_EQ(source.signal(1), echo(5));
  EXPECT_DOUBLE_EQ(source.signal(2), echo(17));
}

TEST(RecordedEmgControl, LoopRepeatsThePlayedPart) {
  const EmgRecording rec = recording(range(0, 60));  // 10 steps
  RecordedEmgControl source(rec, echoConfig(), echoCalibration(), 30, true);
  EXPECT_FALSE(source.length());
  // the played part is samples 30..59 (5 steps), then 30..59 again
  EXPECT_DOUBLE_EQ(source.signal(0), echo(35));
  EXPECT_DOUBLE_EQ(source.signal(4), echo(59));
  EXPECT_DOUBLE_EQ(source.signal(5), echo(35));
  EXPECT_DOUBLE_EQ(source.signal(12), echo(30 + (12 % 5) * 6 + 5));
}

TEST(RecordedEmgControl, StartSkipsTheCalibrationPart) {
  const EmgRecording rec = recording(range(0, 120));
  RecordedEmgControl source(rec, echoConfig(), echoCalibration(), 60);
  EXPECT_EQ(source.length(), 10);
  EXPECT_DOUBLE_EQ(source.signal(0), echo(65));
}

TEST(RecordedEmgControl, GoingBackIsALogicError) {
  const EmgRecording rec = recording(range(0, 60));
  RecordedEmgControl source(rec, echoConfig(), echoCalibration());
  source.signal(3);
  EXPECT_DOUBLE_EQ(source.signal(3), echo(23));  // the same step again is fine
  EXPECT_THROW(source.signal(2), std::logic_error);
}

TEST(RecordedEmgControl, NameIsFileAndBaseName) {
  const EmgRecording rec = recording(range(0, 6));
  EXPECT_EQ(RecordedEmgControl(rec, echoConfig(), echoCalibration()).name(), "file:pilot-07.csv");
}

TEST(RecordedEmgControl, OfflineSignalEqualsStreamingPushes) {
  // the naive reference: push every sample and read the value after each sixth
  EmgRecording rec = recording({});
  for (int i = 0; i < 1200; ++i) {
    myo::EmgSample s{};
    for (int c = 0; c < 8; ++c)
      s[static_cast<std::size_t>(c)] = static_cast<std::int8_t>((i * (c + 3)) % 61 - 30);
    rec.samples.push_back(s);
    rec.sampleIndices.push_back(i);
  }
  const EmgPipelineConfig config;
  const EmgCalibration cal;
  const std::vector<double> offline = recordedControlSignal(rec, config, cal);
  EmgPipeline p(config, cal);
  ASSERT_EQ(offline.size(), 200u);
  for (int i = 0; i < 1200; ++i) {
    p.push(rec.samples[static_cast<std::size_t>(i)]);
    if (i % 6 == 5) {
      ASSERT_EQ(offline[static_cast<std::size_t>(i / 6)], p.value()) << i;
    }
  }
}

TEST(RecordedEmgControl, OfflineSignalPastTheEndWithoutLoopThrows) {
  const EmgRecording rec = recording(range(0, 60));
  EXPECT_THROW(recordedControlSignal(rec, echoConfig(), echoCalibration(), 0, 11),
               std::out_of_range);
  EXPECT_EQ(recordedControlSignal(rec, echoConfig(), echoCalibration(), 0, 25, true).size(), 25u);
}

TEST(EmgReplay, PacedReplayPushesTheSamplesDueByElapsedTime) {
  const EmgRecording rec = recording(range(0, 400));
  EmgPipeline p(echoConfig(), echoCalibration());
  EmgReplay replay(rec, p);
  EXPECT_EQ(replay.positionsDue(0.0), 1);     // sample 0 is due at t = 0
  EXPECT_EQ(replay.positionsDue(0.0299), 6);  // samples 0..5
  EXPECT_EQ(replay.positionsDue(0.03), 7);    // sample 6 is due at exactly 30 ms
  EXPECT_DOUBLE_EQ(replay.advanceToTime(0.5), echo(100));
  EXPECT_EQ(replay.position(), 101);
  EXPECT_DOUBLE_EQ(replay.advanceToTime(0.2), echo(100));  // time going back pushes nothing
  EXPECT_DOUBLE_EQ(replay.advanceToTime(100.0), echo(399));
  EXPECT_TRUE(replay.finished());
}

TEST(EmgReplay, StartOutsideTheRecordingThrows) {
  const EmgRecording rec = recording(range(0, 10));
  EmgPipeline p(echoConfig(), echoCalibration());
  EXPECT_THROW(EmgReplay(rec, p, 10), std::invalid_argument);
}

}  // namespace
}  // namespace acrl

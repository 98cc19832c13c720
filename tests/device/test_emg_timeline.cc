// The 200 Hz timeline rebuilt from notifications on the four rotating EMG characteristics.
#include "core/device/emg_timeline.h"

#include <gtest/gtest.h>

namespace acrl::myo {
namespace {

EmgPacket packetTagged(int tag) {  // channel 0 carries a tag so a sample can be traced
  EmgPacket p{};
  p.samples[0][0] = static_cast<std::int8_t>(tag);
  p.samples[1][0] = static_cast<std::int8_t>(tag + 1);
  return p;
}

constexpr double kPeriodS = 0.010;  // one notification every 10 ms at 200 Hz

// A timeline and the samples it put out; notifications of `tag`ged packets go in.
struct FedTimeline : EmgTimeline {
  void feed(int characteristic, double arrivalS, int tag = 0) {
    add(characteristic, packetTagged(tag), arrivalS, out);
  }
  // `count` notifications in rotation, one every period from 0 s
  void feedOnTime(int count) {
    for (int n = 0; n < count; ++n) feed(n % 4, n * kPeriodS);
  }
  std::vector<TimedSample> out;
};

TEST(EmgTimeline, NumbersAnUnbrokenStreamConsecutively) {
  FedTimeline timeline;
  for (int n = 0; n < 40; ++n) timeline.feed(n % 4, n * kPeriodS, 2 * n);
  ASSERT_EQ(timeline.out.size(), 80u);
  for (int i = 0; i < 80; ++i) {
    EXPECT_EQ(timeline.out[i].index, i);
    EXPECT_EQ(timeline.out[i].channels[0], i);
  }
  EXPECT_EQ(timeline.samplesReceived(), 80);
  EXPECT_EQ(timeline.samplesMissing(), 0);
  EXPECT_TRUE(timeline.gaps().empty());
  // 39 notifications (78 samples) after the first one, over 0.39 s: 200 Hz.
  EXPECT_DOUBLE_EQ(timeline.sampleRateHz(39 * kPeriodS), 78 / 0.39);
  EXPECT_EQ(timeline.samplesExpected(39 * kPeriodS), 80);
}

TEST(EmgTimeline, BurstyArrivalDoesNotMoveSamples) {
  // Four notifications per 40 ms connection event, all arriving at once.
  FedTimeline timeline;
  for (int n = 0; n < 16; ++n) timeline.feed(n % 4, (n / 4) * 0.040);
  EXPECT_EQ(timeline.samplesMissing(), 0);
  EXPECT_EQ(timeline.out.back().index, 31);
}

TEST(EmgTimeline, ASkipInTheRotationIsAGap) {
  FedTimeline timeline;
  timeline.feed(0, 0.00);
  timeline.feed(1, 0.01);
  // EmgData2 and EmgData3 lost; EmgData0 arrives on time.
  timeline.feed(0, 0.04);
  ASSERT_EQ(timeline.gaps().size(), 1u);
  EXPECT_EQ(timeline.gaps()[0].firstIndex, 4);
  EXPECT_EQ(timeline.gaps()[0].count, 4);
  EXPECT_EQ(timeline.out.back().index, 9);
  EXPECT_EQ(timeline.samplesMissing(), 4);
  EXPECT_EQ(timeline.samplesReceived(), 6);
}

TEST(EmgTimeline, ALongSilenceCountsWholeRotationsByTheClock) {
  FedTimeline timeline;
  timeline.feedOnTime(4);
  // notifications 4..153 lost (150 of them, 1.5 s): the next is EmgData2 at 1.54 s, 15 ms late
  timeline.feed(2, 1.555);
  ASSERT_EQ(timeline.gaps().size(), 1u);
  EXPECT_EQ(timeline.gaps()[0].firstIndex, 8);
  EXPECT_EQ(timeline.gaps()[0].count, 300);
  EXPECT_EQ(timeline.out.back().index, 309);
}

TEST(EmgTimeline, ADelayedBacklogIsNotALoss) {
  // a busy host holds 40 notifications back for 400 ms, then delivers them at once
  FedTimeline timeline;
  timeline.feed(0, 0.0);
  for (int n = 1; n <= 40; ++n) timeline.feed(n % 4, 0.41 + 1e-4 * n);
  EXPECT_TRUE(timeline.gaps().empty());
  EXPECT_EQ(timeline.out.back().index, 81);
}

TEST(EmgTimeline, AfterAnInterruptionOnlyTheClockCounts) {
  FedTimeline timeline;
  timeline.feed(0, 0.0);
  timeline.feed(1, 0.01);
  timeline.markInterruption();
  // Reconnected 1 s later; the rotation restarts at EmgData1: 99 notifications fell between.
  timeline.feed(1, 1.01);
  ASSERT_EQ(timeline.gaps().size(), 1u);
  EXPECT_EQ(timeline.gaps()[0].firstIndex, 4);
  EXPECT_EQ(timeline.gaps()[0].count, 198);
  // Back to the rotation: EmgData2 next, no gap.
  timeline.feed(2, 1.02);
  EXPECT_EQ(timeline.gaps().size(), 1u);
  EXPECT_EQ(timeline.out.back().index, 205);
}

TEST(EmgTimeline, RejectsAnUnknownCharacteristic) {
  FedTimeline timeline;
  EXPECT_THROW(timeline.feed(4, 0.0), std::invalid_argument);
  EXPECT_THROW(timeline.feed(-1, 0.0), std::invalid_argument);
  EXPECT_TRUE(timeline.out.empty());
  EXPECT_EQ(timeline.samplesExpected(5.0), 0);
  EXPECT_EQ(timeline.sampleRateHz(5.0), 0.0);
}

// A link lost for good: "466 of 1191 expected (0 missing)" and "gaps: 0" left the tail uncounted
TEST(EmgTimeline, ALinkLostForGoodCountsItsTailAsOneGap) {
  FedTimeline timeline;
  timeline.feedOnTime(20);
  // the last notification at 0.19 s; the link is given up 1 s later: 100 notifications lost
  timeline.endLost(1.1925);
  EXPECT_TRUE(timeline.endedLost());
  EXPECT_EQ(timeline.samplesReceived(), 40);
  EXPECT_EQ(timeline.samplesExpected(1.1925), 240);
  EXPECT_EQ(timeline.samplesMissing(), 200);
  ASSERT_EQ(timeline.gaps().size(), 1u);
  EXPECT_EQ(timeline.gaps()[0].firstIndex, 40);
  EXPECT_EQ(timeline.gaps()[0].count, 200);
  EXPECT_EQ(timeline.samplesReceived() + timeline.samplesMissing(),
            timeline.samplesExpected(1.1925));
  // the summary is printed later: what was expected stops at the end
  EXPECT_EQ(timeline.samplesExpected(5.0), 240);
  timeline.endLost(9.0);
  EXPECT_EQ(timeline.samplesMissing(), 200) << "ended once";
}

TEST(EmgTimeline, EndingLostBeforeAnySampleCountsNothing) {
  EmgTimeline timeline;
  timeline.endLost(3.0);
  EXPECT_EQ(timeline.samplesExpected(3.0), 0);
  EXPECT_EQ(timeline.samplesMissing(), 0);
  EXPECT_TRUE(timeline.gaps().empty());
}

TEST(EmgTimeline, EndingLostRightAfterTheLastNotificationLeavesNoGap) {
  FedTimeline timeline;
  timeline.feedOnTime(8);
  timeline.endLost(7 * kPeriodS + 0.004);
  EXPECT_EQ(timeline.samplesMissing(), 0);
  EXPECT_TRUE(timeline.gaps().empty());
}

}  // namespace
}  // namespace acrl::myo

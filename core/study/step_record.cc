#include "core/study/step_record.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/io/csv.h"
#include "core/io/number_format.h"

namespace acrl {

const std::vector<std::string>& stepRecordColumns() {
  static const std::vector<std::string> columns = {
      "step",       "time_s",    "target_rad",   "learner_rad",  "error_rad",
      "emg",        "ideal_emg", "action",       "mu",           "sigma",
      "reward_mdp", "presses",   "press_count",  "reward_human", "reward_total",
      "delta",      "emg_stale", "reward_count", "punish_count", "refused_count"};
  return columns;
}

std::array<double, kStepRecordFields> stepRecordValues(const StepRecord& r) {
  return {static_cast<double>(r.step),
          r.timeS,
          r.targetRad,
          r.learnerRad,
          r.errorRad,
          r.emg,
          r.idealEmg,
          r.action,
          r.mu,
          r.sigma,
          r.rewardMdp,
          r.presses,
          static_cast<double>(r.pressCount),
          r.rewardHuman,
          r.rewardTotal,
          r.delta,
          r.emgStale ? 1.0 : 0.0,
          static_cast<double>(r.rewardCount),
          static_cast<double>(r.punishCount),
          static_cast<double>(r.refusedCount)};
}

StepRecord stepRecordFromValues(const std::array<double, kStepRecordFields>& v) {
  StepRecord r;
  r.step = static_cast<std::int64_t>(v[0]);
  r.timeS = v[1];
  r.targetRad = v[2];
  r.learnerRad = v[3];
  r.errorRad = v[4];
  r.emg = v[5];
  r.idealEmg = v[6];
  r.action = v[7];
  r.mu = v[8];
  r.sigma = v[9];
  r.rewardMdp = v[10];
  r.presses = v[11];
  r.pressCount = static_cast<int>(v[12]);
  r.rewardHuman = v[13];
  r.rewardTotal = v[14];
  r.delta = v[15];
  r.emgStale = v[16] != 0.0;
  r.rewardCount = static_cast<int>(v[17]);
  r.punishCount = static_cast<int>(v[18]);
  r.refusedCount = static_cast<int>(v[19]);
  return r;
}

bool isIntegerStepColumn(const std::string& column) {
  return column == "step" || column == "press_count" || column == "emg_stale" ||
         column == "reward_count" || column == "punish_count" || column == "refused_count";
}

int rewardsFromPressSum(double presses, int pressCount, double rewardValue, double punishValue) {
  if (pressCount <= 0 || rewardValue == punishValue) return 0;
  // presses = n_r·rewardValue + (pressCount - n_r)·punishValue
  const double rewards = (presses - pressCount * punishValue) / (rewardValue - punishValue);
  return std::clamp(static_cast<int>(std::lround(rewards)), 0, pressCount);
}

namespace {

// The text of the doubles written lately, by bit pattern, so that a value a record repeats
// (error_rad is reward_mdp and reward_total outside the band; target_rad stays for many steps)
// is copied rather than searched for its shortest digits again. Direct-mapped: a value takes
// the slot its bits hash to. Only for the columns that repeat: the time, the action, mu,
// sigma and delta are new on every step, and are written straight away.
class RecentNumbers {
 public:
  char* write(char* out, double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    Entry& e = m_entries[(bits * 0x9E3779B97F4A7C15ull) >> (64 - kSlotBits)];
    if (e.size != 0 && e.bits == bits) {
      std::memcpy(out, e.text, kDoubleRoom);  // the room is there; only `size` counts
      return out + e.size;
    }
    char* end = writeDouble(out, value);
    e.bits = bits;
    e.size = static_cast<unsigned char>(end - out);
    std::memcpy(e.text, out, kDoubleRoom);  // a fixed size: no call; only `size` counts
    return end;
  }

 private:
  static constexpr int kSlotBits = 8;
  struct Entry {
    std::uint64_t bits = 0;
    unsigned char size = 0;  // 0: empty
    char text[kDoubleRoom] = {};
  };
  std::array<Entry, std::size_t{1} << kSlotBits> m_entries;
};

}  // namespace

void appendStepRecordsCsv(TextBuffer& out, const std::vector<StepRecord>& records) {
  CsvWriter header;
  header.row(stepRecordColumns());
  out.append(header.text());
  // the same text as CsvWriter's fields: numbers need no quotes, so each record is written
  // straight into the buffer, which has room for the longest record; most records are under
  // kRecordTypical, so that room is mostly there from the start
  constexpr std::size_t kRecordMax = kStepRecordFields * (kDoubleRoom + 1) + 2;
  constexpr std::size_t kRecordTypical = 256;
  out.reserve(out.size() + records.size() * kRecordTypical);
  RecentNumbers recent;
  for (const StepRecord& r : records) {
    char* p = out.room(kRecordMax);
    const auto number = [&p, &recent](double v) {
      p = recent.write(p, v);
      *p++ = ',';
    };
    const auto fresh = [&p](double v) {  // a column whose values do not repeat: 16-17 digits
      p = writeManyDigits(p, v);
      *p++ = ',';
    };
    const auto whole = [&p](std::int64_t v) {
      p = writeInt(p, v);
      *p++ = ',';
    };
    whole(r.step);
    p = writeDouble(p, r.timeS);  // new on every step, but a few decimals only
    *p++ = ',';
    number(r.targetRad);
    number(r.learnerRad);
    number(r.errorRad);
    number(r.emg);
    number(r.idealEmg);
    fresh(r.action);
    fresh(r.mu);
    fresh(r.sigma);
    number(r.rewardMdp);
    number(r.presses);
    whole(r.pressCount);
    number(r.rewardHuman);
    number(r.rewardTotal);
    fresh(r.delta);
    whole(r.emgStale ? 1 : 0);
    whole(r.rewardCount);
    whole(r.punishCount);
    whole(r.refusedCount);
    p[-1] = '\r';  // the last field's comma
    *p++ = '\n';
    out.setEnd(p);
  }
}

std::string stepRecordsCsv(const std::vector<StepRecord>& records) {
  TextBuffer out;
  appendStepRecordsCsv(out, records);
  return std::string(out.view());
}

}  // namespace acrl

#include "core/power/power_curve.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/io/csv.h"
#include "core/stats/wilson.h"

namespace acrl::power {

PowerPoint powerPoint(int participants, const std::vector<ReplicationResult>& results) {
  PowerPoint p;
  p.participants = participants;
  p.replications = static_cast<int>(results.size());
  for (const ReplicationResult& r : results) p.rejections += r.test.rejected ? 1 : 0;
  if (p.replications == 0) return p;
  p.power = static_cast<double>(p.rejections) / p.replications;
  const WilsonInterval w = wilsonInterval(p.rejections, p.replications);
  p.wilsonLow = w.low;
  p.wilsonHigh = w.high;
  return p;
}

PowerAnalysis analysePower(const PowerDesign& design, const std::vector<int>& participants,
                           int replications, std::uint64_t seed, int jobs,
                           const PowerProgress& progress) {
  checkDesign(design);
  if (participants.empty()) throw std::invalid_argument("no participant count given");
  for (int n : participants)
    if (n < 2)
      throw std::invalid_argument("a study needs at least 2 participants, not " +
                                  std::to_string(n));
  if (replications < 1 || jobs < 1)
    throw std::invalid_argument("replications and jobs must be at least 1");

  const int total = static_cast<int>(participants.size()) * replications;
  PowerAnalysis out;
  out.replications.resize(static_cast<std::size_t>(total));
  std::atomic<int> next{0};
  std::mutex mutex;  // guards done, the progress callback and the first error
  int done = 0;
  std::exception_ptr error;
  auto work = [&] {
    for (int task = next++; task < total; task = next++) {
      const int count = participants[static_cast<std::size_t>(task / replications)];
      try {
        out.replications[static_cast<std::size_t>(task)] =
            runReplication(design, count, task % replications, seed);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next = total;  // the others stop at their next task
        return;
      }
      const std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (progress) progress(done, total);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::min(jobs, total); ++j) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);

  for (std::size_t k = 0; k < participants.size(); ++k) {
    const auto first = out.replications.begin() + static_cast<std::ptrdiff_t>(k) * replications;
    out.points.push_back(powerPoint(participants[k], {first, first + replications}));
  }
  return out;
}

std::string powerCsv(const std::vector<PowerPoint>& points) {
  CsvWriter csv;
  csv.row({"participants", "replications", "rejections", "power", "wilson_low", "wilson_high"});
  for (const PowerPoint& p : points) {
    csv.field(p.participants).field(p.replications).field(p.rejections).field(p.power);
    csv.field(p.wilsonLow).field(p.wilsonHigh).endRow();
  }
  return csv.text();
}

std::string replicationsCsv(const std::vector<ReplicationResult>& results) {
  CsvWriter csv;
  csv.row({"participants", "replication", "seed", "n", "statistic", "p", "rejected"});
  for (const ReplicationResult& r : results) {
    csv.field(r.participants).field(r.index).field(std::to_string(r.seed)).field(r.test.n);
    csv.field(r.test.statistic).field(r.test.p).field(r.test.rejected ? 1 : 0).endRow();
  }
  return csv.text();
}

int participantsForPower(const std::vector<PowerPoint>& points, double target) {
  int best = 0;
  for (const PowerPoint& p : points)
    if (p.power >= target && (best == 0 || p.participants < best)) best = p.participants;
  return best;
}

}  // namespace acrl::power

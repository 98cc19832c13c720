#include "core/sweep/sweep_status.h"

#include <set>
#include <system_error>

#include "core/io/json.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/sweep/sweep_claim.h"
#include "core/sweep/sweep_plan.h"
#include "core/sweep/sweep_runner.h"

namespace acrl {
namespace fs = std::filesystem;

SweepStatus sweepStatus(const fs::path& dir) {
  const SweepPlan plan = readSweepPlan(dir);
  std::set<int> done, failed, claimed;
  std::error_code ec;
  for (fs::directory_iterator it(dir / "tasks", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto dot = name.find('.');
    const auto number = parseInt(name.substr(0, dot));
    if (!number || dot == std::string::npos) continue;
    const std::string suffix = name.substr(dot);
    const int n = static_cast<int>(*number);
    std::error_code sizeError;
    if (suffix == ".json" && it->file_size(sizeError) > 0 && !sizeError) done.insert(n);
    if (suffix == ".failed.json") failed.insert(n);
    if (suffix == ".claim") claimed.insert(n);
  }
  SweepStatus s;
  s.tasks = static_cast<int>(plan.tasks.size());
  for (const SweepTask& t : plan.tasks) {
    const int n = t.number;
    if (done.count(n)) {
      ++s.done;
    } else if (claimed.count(n) && [&] {
                 const auto owner = readClaim(sweepClaimFile(dir, n));
                 return owner && !owner->stale;
               }()) {
      ++s.running;
    } else if (failed.count(n)) {
      ++s.failed;
      s.failedTasks.push_back(n);
      if (s.failedMessages.size() < 5) {
        try {
          const JsonValue j = parseJson(readTextFile(sweepFailedFile(dir, n)));
          s.failedMessages.push_back(j.at("message").asString());
        } catch (const std::exception& e) {
          s.failedMessages.push_back(std::string("(unreadable: ") + e.what() + ")");
        }
      }
    } else {
      ++s.missing;
      s.missingTasks.push_back(n);
    }
  }
  return s;
}

}  // namespace acrl

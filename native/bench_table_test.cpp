// The tables of `dualarm bench` (bench_table.h): the nearest-rank percentile at its edges, and
// the --seeds table's counts, rates, "-" for no solved run, failures by status and by message
// (most frequent first, ties in order) and skipped scenes.

#include "bench_table.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

namespace dualarm::cli {
namespace {

BenchRun run(PlanStatus status, double time_ms, std::string message = "") {
  BenchRun r;
  r.status = status;
  r.message = std::move(message);
  r.stats = {{"time_ms", time_ms}, {"regrasps", 0.0}};
  return r;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::string::size_type at = 0;
  while (at < text.size()) {
    const auto end = text.find('\n', at);
    lines.push_back(text.substr(at, end - at));
    at = end == std::string::npos ? text.size() : end + 1;
  }
  return lines;
}

TEST_CASE("the nearest-rank percentile", "[bench_table]") {
  std::vector<double> twenty;
  for (int i = 20; i >= 1; --i) twenty.push_back(i);  // unsorted on purpose
  CHECK(percentile_of(twenty, 95.0) == 19.0);
  CHECK(percentile_of(twenty, 50.0) == 10.0);
  CHECK(percentile_of(twenty, 100.0) == 20.0);
  CHECK(percentile_of(twenty, 1.0) == 1.0);
  CHECK(percentile_of({7.0}, 95.0) == 7.0);
  CHECK(percentile_of({3.0, 1.0, 2.0}, 95.0) == 3.0);  // fewer than 20: the slowest
  std::vector<double> hundred;
  for (int i = 1; i <= 100; ++i) hundred.push_back(i);
  CHECK(percentile_of(hundred, 95.0) == 95.0);
}

TEST_CASE("the seeds table", "[bench_table]") {
  SceneBench mixed;
  mixed.scene = "random-1-1";
  mixed.runs = {run(PlanStatus::Solved, 10.0),
                run(PlanStatus::Failed, 50.0, "stuck"),
                run(PlanStatus::Solved, 30.0),
                run(PlanStatus::Timeout, 60000.0, "time limit"),
                run(PlanStatus::Failed, 40.0, "no goal"),
                run(PlanStatus::Failed, 45.0, "stuck")};
  SceneBench none;
  none.scene = "hard";
  none.runs = {run(PlanStatus::Failed, 5.0, "stuck")};
  SceneBench all;
  all.scene = "easy";
  all.runs = {run(PlanStatus::Solved, 2.0), run(PlanStatus::Solved, 4.0)};
  SceneBench skipped;
  skipped.scene = "figure-2";
  skipped.skipped = true;
  skipped.skip_reason = "planner 3 needs two 3-link arms";

  const std::vector<std::string> lines = lines_of(seeds_table({mixed, none, all, skipped}));
  REQUIRE(lines.size() == 11);
  CHECK(lines[0] ==
        "scene         runs  solved    rate      median         p95  median_solved     p95_solved");
  // all runs: 10 30 40 45 50 60000; solved: 10 30
  CHECK(lines[1] ==
        "random-1-1       6       2   33.3%      42.500   60000.000         20.000         30.000");
  CHECK(lines[2] == "            not solved: 3 failed, 1 timeout");
  CHECK(lines[3] == "                 2  failed: stuck");
  CHECK(lines[4] == "                 1  failed: no goal");
  CHECK(lines[5] == "                 1  timeout: time limit");
  CHECK(lines[6] ==
        "hard             1       0    0.0%       5.000       5.000              -              -");
  CHECK(lines[7] == "            not solved: 1 failed");
  CHECK(lines[8] == "                 1  failed: stuck");
  CHECK(lines[9] ==
        "easy             2       2  100.0%       3.000       4.000          3.000          4.000");
  CHECK(lines[10] == "figure-2    skipped: planner 3 needs two 3-link arms");
}

}  // namespace
}  // namespace dualarm::cli

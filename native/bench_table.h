#pragma once
// The tables `dualarm bench` prints. With --runs: per scene, the status and regrasps of its runs
// and the median, min and max of every timing stat. With --seeds: per scene, how many of its runs
// (one per seed) were solved, the median and 95th percentile of time_ms over all runs and over the
// solved ones, and what the others gave, by status and by message. wasm/bench.mjs prints the same
// tables for the wasm module.

#include "dualarm/plan.h"

#include <map>
#include <string>
#include <vector>

namespace dualarm::cli {

// What one run of a scene left behind.
struct BenchRun {
  PlanStatus status = PlanStatus::Failed;
  std::string message;
  std::map<std::string, double> stats;
  std::string digest;  // plan_digest: equal for every run of a deterministic planner
};

struct SceneBench {
  std::string scene;  // the file's name without .json
  bool skipped = false;
  std::string skip_reason;  // the planner's invalid_scene message
  std::vector<BenchRun> runs;
};

struct Spread {
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;
};

// Of a non-empty list; the median of an even count is the mean of the two middle values.
Spread spread_of(std::vector<double> values);

// The nearest-rank percentile of a non-empty list: the smallest value with at least `percent` %
// of the values at or below it (percent in (0, 100]; 100 gives the max).
double percentile_of(std::vector<double> values, double percent);

// The CPU's model name from /proc/cpuinfo, or "unknown CPU".
std::string cpu_model();

// "machine: <cpu>, <n> cores; build: <type>, <compiler>, <target>" from api::build_info().
std::string machine_line(const std::string& cpu, unsigned cores, const std::string& build_info);

// The table, one line per timing stat of each scene ("time_ms" first), then a note for every
// scene whose runs gave different plans.
std::string bench_table(const std::vector<SceneBench>& scenes);

// The table of `--seeds`: one line per scene (runs, solved, rate, then median and p95 of time_ms
// over all runs and over the solved runs, "-" when there are none), then for a scene with runs not
// solved a line of counts by status and one line per distinct (status, message), most frequent
// first. Skipped scenes as in bench_table.
std::string seeds_table(const std::vector<SceneBench>& scenes);

}  // namespace dualarm::cli

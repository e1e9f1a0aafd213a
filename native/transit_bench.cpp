// dualarm_transit_bench: transit queries alone, the bar fixed, answered by the paper's door
// (straight motion, shortcuts, the joint-grid search) and by the sampling door (straight motion,
// shortcuts, RRT-Connect), with the same Validity. Four sets of queries: two 2-link arms in the
// bar's plane (figure-4), above it (figure-2), two 3-link arms (figure-1), and one of each
// (figure-1 with its first arm's last two links made one). Each query joins two random free
// configurations of both arms, drawn from the seed. It prints, per set and door, how many were
// found, the median and 95th percentile of the time per query (every query, found or not) and the
// median joint travel of the paths found. It prints figures and exits 0 whatever they are.

#include "bench_table.h"
#include "dualarm/api.h"
#include "dualarm/random.h"
#include "dualarm/scene_io.h"
#include "dualarm/transit.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dualarm::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct QuerySet {
  std::string name;
  Scene scene;
};

Scene bundled(const std::string& relative) {
  const std::string path = std::string(DUALARM_SOURCE_DIR) + "/" + relative;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str());
}

// figure-1 with one 2-link arm: its first arm's last two links made one, of their length.
Scene mixed() {
  Scene s = bundled("scenes/figure-1.json");
  Arm& arm = s.arms[0];
  arm.links = {arm.links[0], arm.links[1] + arm.links[2]};
  arm.limits.resize(2);
  arm.max_velocity.resize(std::min<std::size_t>(arm.max_velocity.size(), 2));
  arm.max_acceleration.resize(std::min<std::size_t>(arm.max_acceleration.size(), 2));
  s.start.arms[0].resize(2);
  s.goal.arms[0].resize(2);
  s.name = "figure-1, mixed";
  return s;
}

std::vector<QuerySet> query_sets() {
  return {{"2-link, in the plane (figure-4)", bundled("scenes/figure-4.json")},
          {"2-link, above (figure-2)", bundled("scenes/figure-2.json")},
          {"3-link (figure-1)", bundled("scenes/figure-1.json")},
          {"2-link and 3-link (figure-1)", mixed()}};
}

// A free configuration of both arms with the bar at its start pose, drawn from `rng`; false after
// 10 000 draws without one.
bool random_free(const Validity& v, const Scene& scene, Random& rng, Config& out) {
  out = scene.start;
  for (int attempt = 0; attempt < 10'000; ++attempt) {
    for (std::size_t i = 0; i < 2; ++i) {
      const Arm& arm = scene.arms[i];
      for (std::size_t k = 0; k < arm.links.size(); ++k) {
        const JointLimit limit = k < arm.limits.size() ? arm.limits[k] : JointLimit{};
        const double u = rng.unit();
        out.arms[i][k] = limit.limited ? limit.lo + u * (limit.hi - limit.lo) : -kPi + u * kTwoPi;
      }
    }
    if (v.is_free(out)) return true;
  }
  return false;
}

double joint_travel(const std::vector<Config>& path) {
  double sum = 0.0;
  for (std::size_t w = 1; w < path.size(); ++w) {
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t k = 0; k < path[w].arms[i].size(); ++k) {
        sum += std::abs(path[w].arms[i][k] - path[w - 1].arms[i][k]);
      }
    }
  }
  return sum;
}

struct DoorFigures {
  int found = 0;
  std::vector<double> ms;
  std::vector<double> travel;  // rad, of the paths found
};

struct Options {
  int queries = 30;
  std::uint64_t seed = 1;
  long grid_expansions = 200'000;
  long rrt_samples = RrtSettings{}.max_samples;
};

void time_query(const Validity& v, const Config& a, const Config& b, const TransitSettings& ts,
                std::span<const TransitStrategy> strategies, DoorFigures& out) {
  PlanContext context(1, 600.0);
  const Clock::time_point t0 = Clock::now();
  const TransitResult r = plan_transit(v, a, b, ts, strategies, context);
  out.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  if (!r.found) return;
  ++out.found;
  out.travel.push_back(joint_travel(r.waypoints));
}

std::string row(const std::string& door, const DoorFigures& f, int queries) {
  char line[160];
  const std::string travel =
      f.travel.empty() ? "-" : std::to_string(spread_of(f.travel).median).substr(0, 6);
  std::snprintf(line, sizeof line, "  %-10s %3d / %-3d %12.3f %12.3f %12s\n", door.c_str(), f.found,
                queries, spread_of(f.ms).median, percentile_of(f.ms, 95.0), travel.c_str());
  return line;
}

void bench_set(const QuerySet& set, const Options& o) {
  const Validity v(set.scene);
  Random rng(derive_seed(o.seed, 1));
  TransitSettings ts;
  ts.max_expansions = o.grid_expansions;
  RrtSettings rrt;
  rrt.max_samples = o.rrt_samples;
  const std::array<TransitStrategy, 3> paper{straight_transit, shortcut_transit, grid_transit};
  const std::array<TransitStrategy, 3> sampling{straight_transit, shortcut_transit,
                                                rrt_strategy(derive_seed(o.seed, 2), rrt)};
  DoorFigures grid;
  DoorFigures rrt_figures;
  int asked = 0;
  for (int q = 0; q < o.queries; ++q) {
    Config a;
    Config b;
    if (!random_free(v, set.scene, rng, a) || !random_free(v, set.scene, rng, b)) break;
    ++asked;
    time_query(v, a, b, ts, paper, grid);
    time_query(v, a, b, ts, sampling, rrt_figures);
  }
  std::cout << set.name << ": " << asked << " queries\n"
            << "  door        found    median ms       p95 ms  travel rad\n"
            << row("grid", grid, asked) << row("rrt", rrt_figures, asked);
  if (asked > 0) {
    const double ratio =
        spread_of(grid.ms).median / std::max(spread_of(rrt_figures.ms).median, 1e-9);
    std::printf("  median time, grid / rrt: %.2f\n\n", ratio);
  }
}

int run(int argc, char** argv) {
  Options o;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    const bool has_value = a + 1 < argc;
    if (arg == "--queries" && has_value) {
      o.queries = std::max(1, std::atoi(argv[++a]));
    } else if (arg == "--seed" && has_value) {
      o.seed = std::strtoull(argv[++a], nullptr, 10);
    } else if (arg == "--grid-expansions" && has_value) {
      o.grid_expansions = std::max(1L, std::atol(argv[++a]));
    } else if (arg == "--rrt-samples" && has_value) {
      o.rrt_samples = std::max(1L, std::atol(argv[++a]));
    } else {
      std::cerr << "usage: dualarm_transit_bench [--queries N] [--seed S] [--grid-expansions N]\n"
                   "                             [--rrt-samples N]\n"
                   "  --queries N          random free pairs per set (default 30)\n"
                   "  --seed S             the queries' and RRT's seed (default 1)\n"
                   "  --grid-expansions N  the grid search's bound per query (default 200000)\n"
                   "  --rrt-samples N      RRT-Connect's bound per query (default 20000)\n";
      return 2;
    }
  }
  std::cout << "dualarm transit bench: " << o.queries << " queries per set, seed " << o.seed
            << ", grid bound " << o.grid_expansions << " expansions, rrt bound " << o.rrt_samples
            << " samples\n"
            << machine_line(cpu_model(),
                            static_cast<unsigned>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN))),
                            api::build_info())
            << "\n\n"
            << std::flush;
  for (const QuerySet& set : query_sets()) bench_set(set, o);
  return 0;
}

}  // namespace
}  // namespace dualarm::cli

int main(int argc, char** argv) {
  try {
    return dualarm::cli::run(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << "dualarm_transit_bench: " << error.what() << '\n';
    return 2;
  }
}

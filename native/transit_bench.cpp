// dualarm_transit_bench: transit queries alone, the bar fixed, answered by the paper's door
// (straight motion, shortcuts, the joint-grid search) and by the sampling door (straight motion,
// shortcuts, RRT-Connect), with the same Validity. Four sets of queries: two 2-link arms in the
// bar's plane (figure-4), above it (figure-2), two 3-link arms (figure-1), and one of each
// (figure-1 with its first arm's last two links made one). Each query joins two random free
// configurations of both arms, drawn from the seed. It prints, per set and door, how many were
// found, the median and 95th percentile of the time per query (every query, found or not) and the
// median joint travel of the paths found. The two strategies alone are timed too, without the
// door's straight motions and shortcuts: RRT-Connect (with its greedy shortcuts but not its
// partial ones, as OMPL's path is not simplified either), and, when OMPL was found at build time
// (DUALARM_OMPL, a peer benchmark only, never the product's dependency), OMPL's RRTConnect given
// the same Validity for states and motions; their speeds are compared on the queries both solve.
// It prints figures and exits 0 whatever they are.

#include "bench_table.h"
#include "bundled_scene.h"
#include "dualarm/api.h"
#include "dualarm/kinematics.h"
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
#include <utility>
#include <vector>

#if DUALARM_OMPL
#include <ompl/base/MotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/config.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>
#endif

namespace dualarm::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct QuerySet {
  std::string name;
  Scene scene;
};

// figure-1 with one 2-link arm: its first arm's last two links made one, of their length.
Scene mixed() {
  Scene s = bundled_scene("scenes/figure-1.json");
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
  return {{"2-link, in the plane (figure-4)", bundled_scene("scenes/figure-4.json")},
          {"2-link, above (figure-2)", bundled_scene("scenes/figure-2.json")},
          {"3-link (figure-1)", bundled_scene("scenes/figure-1.json")},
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

// One door's answer to one query.
struct Answer {
  bool found = false;
  double ms = 0.0;
  double travel = 0.0;  // rad, of the path found
};

struct Options {
  int queries = 30;
  std::uint64_t seed = 1;
  long grid_expansions = 200'000;
  long rrt_samples = RrtSettings{}.max_samples;
  double ompl_seconds = 1.0;
};

template <class Solve>
Answer timed(Solve&& solve) {
  Answer a;
  std::vector<Config> path;
  const Clock::time_point t0 = Clock::now();
  a.found = solve(path);
  a.ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  if (a.found) a.travel = path_travel(path);
  return a;
}

Answer door(const Validity& v, const Config& a, const Config& b, const TransitSettings& ts,
            std::span<const TransitStrategy> strategies) {
  return timed([&](std::vector<Config>& path) {
    PlanContext context(1, 600.0);
    TransitResult r = plan_transit(v, a, b, ts, strategies, context);
    path = std::move(r.waypoints);
    return r.found;
  });
}

#if DUALARM_OMPL
namespace ob = ompl::base;
namespace og = ompl::geometric;

// The moving joints as an OMPL state, one subspace each: SO2 without stops, an interval with.
Config config_of(const TransitProblem& p, const ob::State* state) {
  Config c = p.from;
  const auto* s = state->as<ob::CompoundState>();
  for (std::size_t j = 0; j < p.joints.size(); ++j) {
    const TransitJoint& g = p.joints[j];
    const auto k = static_cast<unsigned>(j);
    c.arms[g.arm][g.index] = g.limited ? s->as<ob::RealVectorStateSpace::StateType>(k)->values[0]
                                       : s->as<ob::SO2StateSpace::StateType>(k)->value;
  }
  return c;
}

// Motions as OMPL interpolates them (SO2 the short way), proven by the same Validity.
class ValidityMotions : public ob::MotionValidator {
 public:
  ValidityMotions(const ob::SpaceInformationPtr& si, const TransitProblem& p)
      : ob::MotionValidator(si), p_(p) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Config a = config_of(p_, s1);
    Config b = config_of(p_, s2);
    for (const TransitJoint& g : p_.joints) {
      double& q = b.arms[g.arm][g.index];
      if (!g.limited) q = a.arms[g.arm][g.index] + wrap_angle(q - a.arms[g.arm][g.index]);
    }
    // OMPL's contract, as RRT-Connect's own: s1 is valid already
    return p_.validity.is_free(b) && p_.validity.is_interior_free(a, b);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    if (last_valid.first != nullptr) si_->copyState(last_valid.first, s1);
    last_valid.second = 0.0;
    return false;
  }

 private:
  const TransitProblem& p_;
};

Answer ompl_rrt_connect(const TransitProblem& p, double seconds) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  for (const TransitJoint& g : p.joints) {
    if (g.limited) {
      auto r = std::make_shared<ob::RealVectorStateSpace>(1);
      r->setBounds(g.lo, g.hi);
      space->addSubspace(r, 1.0);
    } else {
      space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    }
  }
  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr si = setup.getSpaceInformation();
  setup.setStateValidityChecker(
      [&p](const ob::State* s) { return p.validity.is_free(config_of(p, s)); });
  si->setMotionValidator(std::make_shared<ValidityMotions>(si, p));
  ob::ScopedState<> start(space);
  ob::ScopedState<> goal(space);
  for (std::size_t j = 0; j < p.joints.size(); ++j) {
    const TransitJoint& g = p.joints[j];
    start[static_cast<unsigned>(j)] = g.limited ? g.from : wrap_angle(g.from);
    goal[static_cast<unsigned>(j)] = g.limited ? g.to : wrap_angle(g.to);
  }
  setup.setStartAndGoalStates(start, goal);
  setup.setPlanner(std::make_shared<og::RRTConnect>(si));
  setup.setup();
  return timed([&](std::vector<Config>& path) {
    const bool found = setup.solve(seconds) == ob::PlannerStatus::EXACT_SOLUTION;
    if (!found) return false;
    for (const ob::State* s : setup.getSolutionPath().getStates()) {
      Config c = config_of(p, s);
      if (!path.empty()) {  // unwrapped, so that the travel is the motion's
        for (const TransitJoint& g : p.joints) {
          if (g.limited) continue;
          const double before = path.back().arms[g.arm][g.index];
          c.arms[g.arm][g.index] = before + wrap_angle(c.arms[g.arm][g.index] - before);
        }
      }
      path.push_back(std::move(c));
    }
    return true;
  });
}
#endif

struct Door {
  std::string name;
  std::vector<Answer> answers;
};

std::string row(const Door& d) {
  std::vector<double> ms;
  std::vector<double> travel;
  int found = 0;
  for (const Answer& a : d.answers) {
    ms.push_back(a.ms);
    if (!a.found) continue;
    ++found;
    travel.push_back(a.travel);
  }
  char line[200];
  const std::string t =
      travel.empty() ? "-" : std::to_string(spread_of(travel).median).substr(0, 6);
  std::snprintf(line, sizeof line, "  %-11s %3d / %-3zu %12.3f %12.3f %11s\n", d.name.c_str(),
                found, d.answers.size(), spread_of(ms).median, percentile_of(ms, 95.0), t.c_str());
  return line;
}

// The medians of two doors over the queries both solved, and their ratio.
std::string versus(const Door& a, const Door& b) {
  std::vector<double> ma;
  std::vector<double> mb;
  for (std::size_t q = 0; q < a.answers.size(); ++q) {
    if (!a.answers[q].found || !b.answers[q].found) continue;
    ma.push_back(a.answers[q].ms);
    mb.push_back(b.answers[q].ms);
  }
  if (ma.empty()) return "  " + a.name + " against " + b.name + ": no query solved by both\n";
  char line[240];
  std::snprintf(line, sizeof line,
                "  on the %zu queries both solved: %s %.3f ms, %s %.3f ms median; %s / %s %.2f\n",
                ma.size(), a.name.c_str(), spread_of(ma).median, b.name.c_str(),
                spread_of(mb).median, b.name.c_str(), a.name.c_str(),
                spread_of(mb).median / std::max(spread_of(ma).median, 1e-9));
  return line;
}

Answer rrt_alone(const TransitProblem& problem, const RrtSettings& rrt, std::uint64_t seed) {
  return timed([&](std::vector<Config>& path) {
    PlanContext context(1, 600.0);
    TransitResult r;
    const bool found = rrt_transit(problem, rrt, seed, context, r);
    path = std::move(r.waypoints);
    return found;
  });
}

void bench_set(const QuerySet& set, const Options& o) {
  const Validity v(set.scene);
  Random rng(derive_seed(o.seed, 1));
  TransitSettings ts;
  ts.max_expansions = o.grid_expansions;
  RrtSettings rrt;
  rrt.max_samples = o.rrt_samples;
  const std::uint64_t rrt_seed = derive_seed(o.seed, 2);
  const std::array<TransitStrategy, 3> paper{straight_transit, shortcut_transit, grid_transit};
  const std::array<TransitStrategy, 3> sampling{straight_transit, shortcut_transit,
                                                rrt_strategy(rrt_seed, rrt)};
  std::vector<Door> doors{{"grid", {}}, {"rrt", {}}, {"rrt alone", {}}};
#if DUALARM_OMPL
  doors.push_back({"ompl alone", {}});
#endif
  for (int q = 0; q < o.queries; ++q) {
    Config a;
    Config b;
    if (!random_free(v, set.scene, rng, a) || !random_free(v, set.scene, rng, b)) break;
    doors[0].answers.push_back(door(v, a, b, ts, paper));
    doors[1].answers.push_back(door(v, a, b, ts, sampling));
    const TransitProblem problem = transit_problem(v, a, b, ts);
    RrtSettings raw = rrt;
    raw.shortcut_trials = 0;
    doors[2].answers.push_back(rrt_alone(problem, raw, rrt_seed));
#if DUALARM_OMPL
    doors[3].answers.push_back(ompl_rrt_connect(problem, o.ompl_seconds));
#endif
  }
  std::cout << set.name << ": " << doors[0].answers.size() << " queries\n"
            << "  door           found    median ms       p95 ms  travel rad\n";
  for (const Door& d : doors) std::cout << row(d);
  std::cout << versus(doors[1], doors[0]);
#if DUALARM_OMPL
  std::cout << versus(doors[2], doors[3]);
#endif
  std::cout << '\n';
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
    } else if (arg == "--ompl-seconds" && has_value) {
      o.ompl_seconds = std::max(0.001, std::atof(argv[++a]));
    } else {
      std::cerr << "usage: dualarm_transit_bench [--queries N] [--seed S] [--grid-expansions N]\n"
                   "                             [--rrt-samples N]\n"
                   "  --queries N          random free pairs per set (default 30)\n"
                   "  --seed S             the queries' and RRT's seed (default 1)\n"
                   "  --grid-expansions N  the grid search's bound per query (default 200000)\n"
                   "  --rrt-samples N      RRT-Connect's bound per query (default 20000)\n"
                   "  --ompl-seconds T     OMPL's time limit per query, when built with it "
                   "(default 1)\n";
      return 2;
    }
  }
#if DUALARM_OMPL
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(derive_seed(o.seed, 3)));
  std::cout << "with OMPL " << OMPL_MAJOR_VERSION << '.' << OMPL_MINOR_VERSION << '.'
            << OMPL_PATCH_VERSION << "'s RRTConnect (seeded, " << o.ompl_seconds
            << " s per query)\n";
#endif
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

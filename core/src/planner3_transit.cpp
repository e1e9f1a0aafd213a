#include "planner3_transit.h"

#include "dualarm/kinematics.h"
#include "planner_run.h"

#include <algorithm>
#include <utility>

namespace dualarm::planner3 {
namespace {

using detail::unwrapped_near;

// Expansions of each one-arm grid search of a transit made in turn (in_turn).
constexpr long kInTurnExpansions = 1'000;
// Expansions of the grid search after the straight motions of a direct transit.
constexpr long kDirectExpansions = 300;
// The wavefront's value at which a transit's effectors count as arrived.
constexpr double kArrivedCells = 2.0;

// A move to an adjacent point of the joint grid: one joint of a moving arm by one step.
struct Move {
  std::size_t arm;
  std::size_t joint;
  double delta;
};

// One RPP of a transit: its path so far, its potential, the work done, and its scratch.
struct ArmRpp {
  TransitRun& run;
  const TransitAim& aim;
  std::vector<Config>& out;  // the path, from `from`
  long& other_arm_hits;
  double u = 0.0;  // the aim's value at out.back()
  long motions = 0;
  int start_cuts = 0;
  std::array<ArmPoints, 2> pts{};
  std::vector<std::pair<double, std::size_t>> order{};
  std::vector<Move> cand{};
  std::vector<double> q{};
  std::vector<std::pair<Config, Config>> blocked{};  // motions that verify found blocked
  std::size_t verified = 1;                          // out's motions before this one are free

  const Problem& p() const { return run.p; }
  bool spent() const { return motions >= run.p.settings.transit_max_motions; }
};

// The moves from `c` within the stops, into rpp.cand; the moves are tried without copying `c`.
void neighbours(ArmRpp& rpp, const Config& c) {
  const double step = rpp.p().settings.transit.step_rad;
  rpp.cand.clear();
  for (std::size_t i = 0; i < 2; ++i) {
    if (!rpp.aim.moving[i]) continue;
    for (std::size_t j = 0; j < 3; ++j) {
      for (const double d : {-step, step}) {
        rpp.q = c.arms[i];
        rpp.q[j] += d;
        if (joints_within_limits(rpp.p().scene.arms[i], rpp.q)) rpp.cand.push_back({i, j, d});
      }
    }
  }
}

Config moved(const Config& c, const Move& m) {
  Config n = c;
  n.arms[m.arm][m.joint] += m.delta;
  return n;
}

// Whether the path may go on to `n`: free, on the start's side of the barrier, and not a motion
// verify found blocked.
bool take(ArmRpp& rpp, const Config& n) {
  ++rpp.motions;
  const CollisionResult r = rpp.p().validity.first_collision(n);

  if (!r.free) {
    if ((r.a.kind == BodyKind::Link && r.b.kind == BodyKind::Link && r.a.arm != r.b.arm)) {
      ++rpp.other_arm_hits;
    }
    return false;
  }
  if (barrier_cuts(rpp.p(), rpp.aim, n) != rpp.start_cuts) return false;
  for (const auto& [a, b] : rpp.blocked) {
    if (a.arms == rpp.out.back().arms && b.arms == n.arms) return false;  // the bar is fixed
  }
  return true;
}

// Whether the motions of the path are free, tested in order from the first not yet tested: a
// blocked one is kept in `blocked`, and the path ends before it. Most transits fail, and their
// motions are never tested: only those of one that arrives (its configurations are, by take).
bool verify(ArmRpp& rpp) {
  std::vector<Config>& out = rpp.out;
  for (; rpp.verified < out.size(); ++rpp.verified) {
    if (!rpp.p().validity.is_interior_free(out[rpp.verified - 1], out[rpp.verified])) {
      rpp.blocked.emplace_back(out[rpp.verified - 1], out[rpp.verified]);
      out.resize(rpp.verified);
      rpp.u = aim_value(rpp.p(), rpp.aim, out.back(), rpp.pts);
      return false;
    }
  }
  return true;
}

// Down motion: to the lowest adjacent point the path may take while one is lower.
void descend(ArmRpp& rpp) {
  const TransitAim& aim = rpp.aim;
  for (;;) {
    if (rpp.spent()) break;
    const Config& at = rpp.out.back();
    neighbours(rpp, at);
    // each arm's share of the potential at `at`: a move changes one arm's
    std::array<double, 2> share{0.0, 0.0};
    for (std::size_t i = 0; i < 2; ++i) {
      if (aim.moving[i]) share[i] = arm_aim(rpp.p(), aim, i, at.arms[i], rpp.pts[i]);
    }
    rpp.order.clear();
    for (std::size_t k = 0; k < rpp.cand.size(); ++k) {
      const Move& m = rpp.cand[k];
      rpp.q = at.arms[m.arm];
      rpp.q[m.joint] += m.delta;
      const double mine = arm_aim(rpp.p(), aim, m.arm, rpp.q, rpp.pts[m.arm]);
      const double v = m.arm == 0 ? mine + share[1] : share[0] + mine;
      if (v < rpp.u) rpp.order.emplace_back(v, k);
    }
    std::stable_sort(rpp.order.begin(), rpp.order.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    bool went = false;
    for (const auto& [v, k] : rpp.order) {
      Config n = moved(rpp.out.back(), rpp.cand[k]);
      if (!take(rpp, n)) continue;
      rpp.out.push_back(std::move(n));
      rpp.u = v;
      went = true;
      break;
    }
    if (!went) break;
  }
}

// Joins `from` to `to` with the arms of `aim` moving, the bar fixed, appended to `out`.
bool join(TransitRun& run, const TransitAim& aim, const Config& from, const Config& to,
          std::vector<Config>& out) {
  TransitSettings ts = join_settings(run.p.settings, kJoinExpansions);
  ts.moving = aim.moving;
  const TransitResult r = plan_transit(run.p.validity, from, to, ts, run.context);
  if (!r.found) return false;
  out.insert(out.end(), r.waypoints.begin() + 1, r.waypoints.end());
  return true;
}

// The arrived path's end joined to a goal: the one nearest it, else those of the scan.
bool join_goal(ArmRpp& rpp) {
  const TransitAim& aim = rpp.aim;
  Config g;
  if (!aim.exact_goal && goal_near(rpp.p(), aim, rpp.out.back(), g) &&
      join(rpp.run, aim, rpp.out.back(), g, rpp.out)) {
    return true;
  }
  // the goals of the scan, nearest first
  for (const std::size_t k : nearest_goals(rpp.p(), aim, rpp.out.back())) {
    const Config to = unwrapped_near(aim.goals[k], rpp.out.back(), rpp.p().scene);
    if (join(rpp.run, aim, rpp.out.back(), to, rpp.out)) return true;
    rpp.motions += 50;
  }
  return false;
}

int walk_length(Random& rng, int max_steps) {
  return 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(max_steps)));
}

// Random walk out of a minimum: moves drawn at random, taken when the path may take them.
void walk(ArmRpp& rpp) {
  const int steps = walk_length(rpp.run.rng, rpp.p().settings.transit_walk_max_steps);
  for (int t = 0; t < steps && !rpp.spent(); ++t) {
    neighbours(rpp, rpp.out.back());
    if (rpp.cand.empty()) break;
    const auto k = static_cast<std::size_t>(rpp.run.rng.below(rpp.cand.size()));
    Config n = moved(rpp.out.back(), rpp.cand[k]);
    if (!take(rpp, n)) continue;
    rpp.out.push_back(std::move(n));
  }
  rpp.u = aim_value(rpp.p(), rpp.aim, rpp.out.back(), rpp.pts);
}

}  // namespace

bool plan_transit_rpp(TransitRun& run, const TransitAim& aim, const Config& from,
                      std::vector<Config>& out, long& other_arm_hits) {
  out.assign(1, from);
  ArmRpp rpp{run, aim, out, other_arm_hits};
  rpp.u = aim_value(run.p, aim, from, rpp.pts);
  rpp.start_cuts = barrier_cuts(run.p, aim, from);
  for (;;) {
    if (!run.context.keep_going(run.progress, "transit search")) return false;
    if (rpp.spent()) return false;
    descend(rpp);
    if (rpp.u <= kArrivedCells * (aim.moving[0] + aim.moving[1])) {
      if (!verify(rpp)) continue;
      if (join_goal(rpp)) return true;
    }
    walk(rpp);
  }
}

bool plan_transit_rpp_to(TransitRun& run, TransitAim& aim, const Config& from, const Config& to,
                         std::vector<Config>& out, long& other_arm_hits) {
  aim.goals.assign(1, to);
  aim.sector = false;
  aim.exact_goal = true;
  // goal_near cannot place the arms on the exact goal; only the goal itself is joined
  for (std::size_t i = 0; i < 2; ++i) {
    aim.target[i] = effector_point(run.p.scene.arms[i], to.arms[i]);
  }
  return plan_transit_rpp(run, aim, from, out, other_arm_hits);
}

TransitStrategy rpp_strategy(const Problem& p, Random& rng, double progress, TransitAim& aim) {
  return [&p, &rng, progress, &aim](const TransitProblem& problem, PlanContext& context,
                                    TransitResult& result) {
    TransitRun run{p, context, rng, progress};
    long other = 0;
    return plan_transit_rpp_to(run, aim, problem.from, problem.to, result.waypoints, other);
  };
}

bool in_turn(TransitRun& run, const TransitAim& aim, const Config& from, std::vector<Config>& out) {
  const Problem& p = run.p;
  if (!p.settings.transit.shortcuts) return false;
  TransitSettings ts = join_settings(p.settings, kInTurnExpansions);
  const std::size_t tries = goals_spread(p);
  for (const std::size_t k : nearest_goals(p, aim, from, tries)) {
    const Config to = unwrapped_near(aim.goals[k], from, p.scene);
    for (const std::size_t first : {std::size_t{0}, std::size_t{1}}) {
      Config mid = from;
      mid.arms[first] = to.arms[first];
      if (!p.validity.is_free(mid)) continue;
      ts.moving = {first == 0, first == 1};
      const TransitResult a = plan_transit(p.validity, from, mid, ts, run.context);
      if (run.stopped()) return false;
      if (!a.found) continue;
      ts.moving = {first == 1, first == 0};
      const TransitResult b = plan_transit(p.validity, a.waypoints.back(), to, ts, run.context);
      if (run.stopped()) return false;
      if (!b.found) continue;
      out = a.waypoints;
      out.insert(out.end(), b.waypoints.begin() + 1, b.waypoints.end());
      return true;
    }
  }
  return false;
}

bool direct(TransitRun& run, const TransitAim& aim, const Config& from, std::vector<Config>& out) {
  const Problem& p = run.p;
  if (!p.settings.transit.shortcuts) return false;
  // Both arms moving (a swap, or the start's grasp once in_turn has failed): straight motions
  // alone. A swap's arms must pass each other, which a short search over their 6 joints seldom
  // finds (docs/decisions.md).
  const bool both = aim.moving[0] && aim.moving[1];
  TransitSettings ts = join_settings(p.settings, both ? 0 : kDirectExpansions);
  ts.moving = aim.moving;
  for (const std::size_t k : nearest_goals(p, aim, from)) {
    const Config to = unwrapped_near(aim.goals[k], from, p.scene);
    const TransitResult r = plan_transit(p.validity, from, to, ts, run.context);
    if (r.found) {
      out = r.waypoints;
      return true;
    }
    if (run.stopped()) return false;
  }
  return false;
}

bool direct_from(TransitRun& run, DirectMemo& memo, const Config& m, int which,
                 const TransitAim& aim, std::vector<Config>& out) {
  std::string key(reinterpret_cast<const char*>(&which), sizeof which);
  const auto add = [&key](double v) { key.append(reinterpret_cast<const char*>(&v), sizeof v); };
  add(m.object.x);
  add(m.object.y);
  add(m.object.theta);
  for (const std::vector<double>& q : m.arms) {
    for (const double v : q) add(v);
  }
  if (const std::vector<Config>* known = memo.find(key)) {
    if (known->empty()) return false;
    out = *known;
    return true;
  }
  const bool found = direct(run, aim, m, out);
  if (run.stopped()) return false;  // an interrupted answer is not kept
  memo.keep(std::move(key), found ? out : std::vector<Config>{});
  return found;
}

}  // namespace dualarm::planner3

#include "dualarm/planner3.h"

#include "dualarm/bar_grid.h"
#include "dualarm/closed_chain.h"
#include "dualarm/detmath.h"
#include "dualarm/geometry.h"
#include "dualarm/kinematics.h"
#include "dualarm/large_buffer.h"
#include "dualarm/random.h"
#include "dualarm/transit.h"
#include "dualarm/validity.h"
#include "planner_run.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace dualarm {
namespace {

// Weight of the grid distance to the goal pose in the bar's potential: it only breaks the ties of
// NF1's whole cells, so that the goal's grid point is the one global minimum.
constexpr double kTieWeight = 1e-3;
// Expansions of the grid search that joins a transit's end to its goal configuration.
constexpr long kJoinExpansions = 3'000;
// Expansions of each one-arm grid search of a transit made in turn (Search::in_turn).
constexpr long kInTurnExpansions = 1'000;
// Expansions of the grid search after the straight motions of a direct transit.
constexpr long kDirectExpansions = 300;
// Rounds of lazy descents of an escape that would win (Search::run), before the last, tested
// as it goes.
constexpr int kLazyRounds = 8;
// The wavefront's value at which a transit's effectors count as arrived.
constexpr double kArrivedCells = 2.0;
// cobj_nf1's value where the bar cannot go: beyond any path's steps
constexpr std::uint16_t kUnreachedSteps = 0xFFFF;
// cobj_nf1's mark, while it runs, of a free point not yet reached
constexpr std::uint16_t kOpenSteps = 0xFFFE;
// The most points of the closed chain's (ix, iy, itheta) grid that bar_potential CobjNf1 takes
// (2 bytes each, and a byte for the bar's grid): 32 M, about 100 MB, well within the wasm
// module's 1 GB; figure-1's grid has 1.45 M.
constexpr std::int64_t kMaxCobjPoints = std::int64_t{1} << 25;

// Planner 3's settings are plan options, the caller's to keep in range (api::check_plan_options);
// the chain's translation step is make_chain3_grid's to refuse.

using detail::unwrapped_near;

double joint_travel(const Config& a, const Config& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < a.arms[i].size(); ++j) d += std::abs(a.arms[i][j] - b.arms[i][j]);
  }
  return d;
}

// bar_potential CobjNf1: NF1 over the closed chain's (ix, iy, itheta) points, in steps
// (kUnreachedSteps where the bar is blocked or cut off), with a blocked border around each slice.
struct CobjField {
  int nx = 0;
  int ny = 0;
  int nt = 0;
  LargeBuffer<std::uint16_t> d;

  bool empty() const { return d.empty(); }
  std::size_t index(int ix, int iy, int itheta) const {
    const auto px = static_cast<std::size_t>(nx) + 2;
    const auto py = static_cast<std::size_t>(ny) + 2;
    return (static_cast<std::size_t>(itheta) * py + static_cast<std::size_t>(iy) + 1) * px +
           static_cast<std::size_t>(ix) + 1;
  }
  std::uint16_t steps(int ix, int iy, int itheta) const { return d[index(ix, iy, itheta)]; }
};

// The potentials: the bar's (NF1 of its two ends towards their goal positions, arbitrated, or
// cobj, NF1 over its own configurations), the arms' and the transits' workspace grid.
struct BarPotential {
  WorkspaceGrid grid{};
  std::vector<std::int32_t> va;
  std::vector<std::int32_t> vb;
  double unreached = 0.0;
  Arbitration rule = Arbitration::MinPlusMax;
  double epsilon = 0.1;
  std::array<int, 3> goal{};  // the goal pose's grid indices (ix, iy, itheta)
  // NF1 of each arm's elbow and wrist towards where a free grasp of the goal pose has them
  // (arm_potential_weight): empty when not used
  std::array<std::vector<std::int32_t>, 2> elbow;
  std::array<std::vector<std::int32_t>, 2> wrist;
  std::vector<std::uint8_t> free_points;  // the grid's cells free of obstacles (radius 0)
  // bar_potential CobjNf1, else empty
  CobjField cobj;

  double value(const std::vector<std::int32_t>& v, const Vec2& at) const {
    return nf1_value(grid, v, at, unreached);
  }
};

// Rasterises segment s into `cells` (set to `value`) by samples a quarter cell apart, so that the
// cells it crosses form a 4-connected chain that the wavefront cannot pass.
void rasterise(const WorkspaceGrid& g, const Segment& s, std::vector<std::uint8_t>& cells,
               std::uint8_t value) {
  const double len = (s.b - s.a).norm();
  const double step = 0.25 * std::min(g.dx, g.dy);
  const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
  for (int k = 0; k <= n; ++k) {
    const Vec2 p = s.a + (static_cast<double>(k) / n) * (s.b - s.a);
    int i = 0;
    int j = 0;
    g.cell_of(p, i, j);
    cells[static_cast<std::size_t>(g.index(i, j))] = value;
  }
}

// Collisions met by a down motion: what chooses the kind of transit at its minimum.
struct Hits {
  long inter_arm = 0;
  long reach = 0;                         // bar moves refused at the minimum for reach or stops
  std::array<long, 2> obstacle{0, 0};     // per arm
  std::array<std::vector<int>, 2> which;  // per arm, the obstacles it hit (distinct, in order)

  void add(const CollisionResult& r) {
    if (r.free) return;
    const BodyRef* link = nullptr;
    const BodyRef* other = nullptr;
    if (r.a.kind == BodyKind::Link) {
      link = &r.a;
      other = &r.b;
    } else if (r.b.kind == BodyKind::Link) {
      link = &r.b;
      other = &r.a;
    }
    if (link == nullptr) return;
    if (other->kind == BodyKind::Link && other->arm != link->arm) {
      ++inter_arm;
    } else if (other->kind == BodyKind::Obstacle) {
      const auto arm = static_cast<std::size_t>(link->arm);
      ++obstacle[arm];
      std::vector<int>& w = which[arm];
      if (std::find(w.begin(), w.end(), other->index) == w.end()) w.push_back(other->index);
    }
  }
};

// A configuration of the search's path and how it was reached from the one before it.
struct Step {
  Chain3Coords coords;
  Config exact;  // a grid point's configuration, or the end of a transit
  Config drawn;  // exact drawn back: its form as a transfer waypoint
  double u = 0.0;
  int transit = -1;      // the transit (index into Search::transits) that led here, or -1: a step
  bool on_grid = false;  // exact is the grid point's own configuration (a step of the grid)
  // a step of a walk taken before its motion was tested (see Search::walk): `from_index` is its
  // place among the adjacent points of the step before it
  bool unchecked = false;
  std::size_t from_index = 0;
};

// What the search has learnt of the grid, kept because down motions and walks come back to the
// same points again and again (every escape from a minimum starts at it, and most descend back
// into it): each point's adjacent points, the potential and collision of a point, and whether
// the transfer step between two adjacent points is free. Each is a function of the grid points
// alone (a point's configuration is the same up to whole turns of the joints without stops,
// which unwrapped_near chooses). Bounded: everything is forgotten when a table is full, so the
// same search makes the same choices whatever it has forgotten, natively and in wasm alike.
class GridMemo {
 public:
  explicit GridMemo(const Chain3Grid& grid)
      : usable_(grid.nx < (1 << 12) && grid.ny < (1 << 12) && grid.n < (1 << 10)) {}

  struct Point {
    bool potential_known = false;
    double u = 0.0;
    bool collision_known = false;
    CollisionResult collision{};  // first_collision's answer
    bool within_limits = false;   // and within_joint_limits's: is_free is both
  };

  // The adjacent points of `c` (chain3_neighbours), or nullptr when the memo is not usable.
  const std::vector<Chain3Coords>* neighbours(const Scene& scene, const Chain3Grid& grid,
                                              const Chain3Coords& c) {
    if (!usable_) return nullptr;
    auto [it, added] = neighbours_.try_emplace(key(c));
    if (added) chain3_neighbours(scene, grid, c, it->second);
    return &it->second;
  }
  Point* point(const Chain3Coords& c) { return usable_ ? &points_[key(c)] : nullptr; }
  // -1 unknown, 0 blocked, 1 free: the step from `from` to its k-th adjacent point
  signed char* step(const Chain3Coords& from, std::size_t k) {
    return usable_ ? &steps_.try_emplace(key(from) * 64 + k, -1).first->second : nullptr;
  }
  // Forgets everything when a table is full; called where no reference into it is held.
  void bound() {
    if (neighbours_.size() > kPoints || points_.size() > kFacts || steps_.size() > kFacts) {
      neighbours_.clear();
      points_.clear();
      steps_.clear();
    }
  }

 private:
  static constexpr std::size_t kPoints = 4'096;  // about 2 KB each
  static constexpr std::size_t kFacts = 131'072;

  // 12 bits each for ix and iy, 10 for itheta and each phi, 2 for the elbows, 1 for the
  // pairing: 57 bits, so that a step's key (times 64, plus the neighbour's index) fits too
  static std::uint64_t key(const Chain3Coords& c) {
    std::uint64_t k = static_cast<std::uint64_t>(c.ix);
    k = (k << 12) | static_cast<std::uint64_t>(c.iy);
    k = (k << 10) | static_cast<std::uint64_t>(c.itheta);
    k = (k << 10) | static_cast<std::uint64_t>(c.iphi[0]);
    k = (k << 10) | static_cast<std::uint64_t>(c.iphi[1]);
    k = (k << 1) | (c.elbow[0] > 0 ? 1u : 0u);
    k = (k << 1) | (c.elbow[1] > 0 ? 1u : 0u);
    return (k << 1) | (c.pairing[0] == 0 ? 0u : 1u);
  }

  bool usable_;
  std::unordered_map<std::uint64_t, std::vector<Chain3Coords>> neighbours_;
  std::unordered_map<std::uint64_t, Point> points_;
  std::unordered_map<std::uint64_t, signed char> steps_;
};

struct TransitPath {
  SegmentKind kind = SegmentKind::TwoArmTransit;
  int arm = -1;
  std::array<int, 2> pairing{0, 1};
  std::vector<Config> waypoints;
};

// What a transit is drawn to: per moving arm, a wavefront towards its grasp point.
struct TransitAim {
  std::array<bool, 2> moving{false, false};
  std::array<Vec2, 2> target{};  // each moving arm's grasp point
  std::array<std::vector<std::int32_t>, 2> wave;
  bool barrier = false;
  Segment barrier_segment{};  // the moving arm may not cross it (one-arm transits)
  int barrier_arm = -1;
  std::vector<Config> goals;  // configurations of the goal region found by the scan
  // one-arm transits: the goal region is the side of the barrier the arm is not on
  double sector_lo = 0.0;  // rad, the last link's direction (from the grasp point) must lie in
  double sector_hi = 0.0;  // [lo, hi] modulo 2 pi
  bool sector = false;
  bool exact_goal = false;  // the region is goals.front() alone (the scene's start or goal)
};

// The joint-range term: the sum over limited joints of ((q - middle) / half range)^2.
double comfort_of(const Scene& scene, const Config& q) {
  double comfort = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    for (std::size_t j = 0; j < q.arms[i].size() && j < arm.limits.size(); ++j) {
      const JointLimit& l = arm.limits[j];
      if (!l.limited || !(l.hi > l.lo)) continue;
      const double x = (q.arms[i][j] - 0.5 * (l.lo + l.hi)) / (0.5 * (l.hi - l.lo));
      comfort += x * x;
    }
  }
  return comfort;
}

bool in_sector(double a, double lo, double hi) {
  const double span = hi - lo;
  double d = std::fmod(a - lo, kTwoPi);
  if (d < 0.0) d += kTwoPi;
  return d <= span;
}

class Search {
 public:
  Search(const Scene& scene, const Planner3Settings& settings, const Chain3Grid& grid,
         const BarPotential& potential, const Validity& validity, PlanContext& context)
      : scene_(scene),
        settings_(settings),
        grid_(grid),
        potential_(potential),
        validity_(validity),
        context_(context),
        rng_(derive_seed(context.seed(), 3)),
        memo_(grid) {}

  std::vector<Step> path;
  std::vector<TransitPath> transits;
  TransitPath start_transit;  // from the scene's start to path[0] (empty when it holds the bar)
  TransitPath goal_transit;   // from the goal pose to the scene's goal
  Config goal_pose_config;    // the configuration at the exact goal pose the transfer ends on
  long minima = 0;
  long escapes_tried = 0;
  long escapes_won = 0;
  long random_walks = 0;
  long transit_attempts = 0;
  long transit_failures = 0;
  long transit_no_goal = 0;
  long transit_no_obstacle = 0;
  long one_arm_blocked_by_other = 0;
  long transit_fallbacks = 0;
  long backtracks = 0;
  long down_steps = 0;
  std::string why_not;  // the last reason the search gave up on something, for the message

  bool stopped() const { return context_.stop_status() != PlanStatus::Solved; }

  // The potential of grid point `c` with configuration `q`: the bar's, plus the joint-range term.
  double potential(const Chain3Coords& c, const Config& q) const {
    const double comfort = comfort_of(scene_, q);
    double arms = 0.0;
    if (!potential_.elbow[0].empty()) {
      ArmPoints p;
      for (std::size_t i = 0; i < 2; ++i) {
        forward_kinematics(scene_.arms[i], q.arms[i], p);
        arms += potential_.value(potential_.elbow[i], p.p[1]) +
                potential_.value(potential_.wrist[i], p.p[2]);
      }
    }
    return bar_potential(c) + settings_.comfort_weight * comfort +
           settings_.arm_potential_weight * arms;
  }

  double bar_potential(const Chain3Coords& c) const {
    if (!potential_.cobj.empty()) {
      // twice the steps: the scale of the two ends' sum, which the other terms' weights assume
      return 2.0 * potential_.cobj.steps(c.ix, c.iy, c.itheta);
    }
    const double x = grid_.origin.x() + (c.ix + 0.5) * grid_.step_m;
    const double y = grid_.origin.y() + (c.iy + 0.5) * grid_.step_m;
    double s = 0.0;
    double co = 0.0;
    dm::sincos(c.itheta * grid_.step_rad, s, co);
    const Segment bar = bar_segment(scene_.object, {x, y, c.itheta * grid_.step_rad}, s, co);
    const double u =
        arbitrate(potential_.rule, potential_.epsilon, potential_.value(potential_.va, bar.a),
                  potential_.value(potential_.vb, bar.b));
    const int n = grid_.n;
    int dt = std::abs(c.itheta - potential_.goal[2]) % n;
    dt = std::min(dt, n - dt);
    return u + kTieWeight *
                   (std::abs(c.ix - potential_.goal[0]) + std::abs(c.iy - potential_.goal[1]) + dt);
  }

  bool at_goal_pose(const Chain3Coords& c) const {
    return c.ix == potential_.goal[0] && c.iy == potential_.goal[1] &&
           c.itheta == potential_.goal[2];
  }

  // The closed chain's motions of one pairing, every waypoint solved exactly
  // (ChainHalfway::BarLed).
  ClosedChain motion(std::array<int, 2> pairing) const { return {scene_, validity_, pairing}; }

  Step make_step(const Chain3Coords& c, const Config& config) const {
    Step s;
    s.coords = c;
    s.exact = config;
    s.drawn = motion(c.pairing).drawn_back(config);
    s.u = potential(c, config);
    return s;
  }

  // The grid point's configuration, unwrapped near `from`; false when not reachable.
  bool grid_config(const Chain3Coords& c, const Config& from, Config& out) const {
    if (!chain3_config(scene_, grid_, c, out)) return false;
    out = unwrapped_near(std::move(out), from, scene_);
    return true;
  }

  // ---- transfers: down motions and random walks on the closed chain's grid ----

  // Down motion from branch.back(): to the lowest free adjacent point while one is lower. The
  // collisions of the points it explores are counted into `hits`.
  void descend(std::vector<Step>& branch, Hits& hits, bool lazy = false) {
    std::vector<Chain3Coords> own;
    std::vector<std::pair<double, std::size_t>> order;
    std::vector<Config> scratch;
    std::vector<Config> configs;
    std::vector<char> solved;
    for (;;) {
      if (!context_.keep_going(progress(), "transfer search")) return;
      memo_.bound();
      const Step& at = branch.back();
      const std::vector<Chain3Coords>& next = neighbours(at.coords, own);
      order.clear();
      configs.resize(next.size());
      solved.assign(next.size(), 0);
      for (std::size_t k = 0; k < next.size(); ++k) {
        GridMemo::Point* known = memo_.point(next[k]);
        if (known != nullptr && known->potential_known) {
          if (known->u < at.u) order.emplace_back(known->u, k);
          continue;
        }
        if (!grid_config(next[k], at.exact, configs[k])) continue;
        solved[k] = 1;
        const double u = potential(next[k], configs[k]);
        if (known != nullptr) {
          known->potential_known = true;
          known->u = u;
        }
        if (u < at.u) order.emplace_back(u, k);
      }
      std::stable_sort(order.begin(), order.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      bool moved = false;
      for (const auto& [u, k] : order) {
        GridMemo::Point* known = memo_.point(next[k]);
        if (known != nullptr && known->collision_known && !known->collision.free) {
          hits.add(known->collision);
          continue;
        }
        Config& c = configs[k];
        if (solved[k] == 0 && !grid_config(next[k], at.exact, c)) continue;
        if (known == nullptr || !known->collision_known) {
          const CollisionResult r = collision_of(c, known);
          if (!r.free) {
            hits.add(r);
            continue;
          }
        }
        if (lazy && at.on_grid) {
          // the memo's verdict when known; else the motion is left untested (see walk)
          const signed char* verdict = memo_.step(at.coords, k);
          if (verdict != nullptr && *verdict == 0) continue;
          Step s = grid_step(next[k], k, c);
          s.unchecked = verdict == nullptr || *verdict < 0;
          branch.push_back(std::move(s));
        } else if (!take_step(branch, next[k], k, c, scratch)) {
          continue;
        }
        ++down_steps;
        moved = true;
        break;
      }
      if (!moved) {
        count_reach(branch.back(), hits);
        return;
      }
    }
  }

  // The first collision of a grid point's configuration `c`, kept in `known` (when not null)
  // with whether `c` is within the joints' limits.
  CollisionResult collision_of(const Config& c, GridMemo::Point* known) const {
    const CollisionResult r = validity_.first_collision(c);
    if (known != nullptr) {
      known->collision_known = true;
      known->collision = r;
      known->within_limits = within_joint_limits(scene_, c);
    }
    return r;
  }

  // The first step of `branch` whose motion from the step before it is not free (after testing
  // the lazy walk's steps in order), or branch.size() when all are.
  std::size_t first_blocked(std::vector<Step>& branch) {
    std::vector<Config> scratch;
    for (std::size_t i = 1; i < branch.size(); ++i) {
      Step& s = branch[i];
      if (!s.unchecked) continue;
      if (!step_is_free(branch[i - 1], s.from_index, s.exact, scratch)) return i;
      s.unchecked = false;
    }
    return branch.size();
  }

  // Whether the transfer step from `at` to its k-th adjacent point, whose configuration is `to`,
  // is free: the memo's verdict when `at` is a grid point's own configuration, else tested (and
  // kept when it is).
  bool step_is_free(const Step& at, std::size_t k, const Config& to, std::vector<Config>& scratch) {
    signed char* known = at.on_grid ? memo_.step(at.coords, k) : nullptr;
    if (known != nullptr && *known >= 0) return *known == 1;
    const bool free = motion(at.coords.pairing).step_free(at.drawn, to, scratch);
    if (known != nullptr) *known = free ? 1 : 0;
    return free;
  }

  // The step to `to`, the k-th adjacent point of the step before it, at its configuration `c`.
  Step grid_step(const Chain3Coords& to, std::size_t k, const Config& c) const {
    Step s = make_step(to, c);
    s.on_grid = true;
    s.from_index = k;
    return s;
  }

  // The adjacent points of `c`: the memo's, else computed into `own`.
  const std::vector<Chain3Coords>& neighbours(const Chain3Coords& c,
                                              std::vector<Chain3Coords>& own) {
    if (const std::vector<Chain3Coords>* known = memo_.neighbours(scene_, grid_, c)) return *known;
    chain3_neighbours(scene_, grid_, c, own);
    return own;
  }

  // The transfer step from branch.back() to its k-th adjacent point `to`, whose configuration `c`
  // is free: appended when the motion is.
  bool take_step(std::vector<Step>& branch, const Chain3Coords& to, std::size_t k, const Config& c,
                 std::vector<Config>& scratch) {
    if (!step_is_free(branch.back(), k, c, scratch)) return false;
    branch.push_back(grid_step(to, k, c));
    return true;
  }

  // The bar moves from `at` (its last links' angles and elbows kept) that would lower the bar's
  // potential but that an arm cannot follow, out of reach or past a joint stop.
  void count_reach(const Step& at, Hits& hits) const {
    const double u = bar_potential(at.coords);
    Chain3Joints j;
    for (int axis = 0; axis < 3; ++axis) {
      for (const int d : {-1, 1}) {
        Chain3Coords n = at.coords;
        if (axis == 0) n.ix += d;
        if (axis == 1) n.iy += d;
        if (axis == 2) n.itheta = (n.itheta + d + grid_.n) % grid_.n;
        if (!chain3_in_grid(grid_, n) || !(bar_potential(n) < u)) continue;
        if (!chain3_joints(scene_, grid_, n, j)) ++hits.reach;
      }
    }
  }

  // Random walk from branch.back(): `steps` tries, each to an adjacent point drawn at random,
  // taken when free (Brownian motion on the grid, background 2.6). With `lazy`, a step's motion
  // is not tested yet (its ends are): most escapes are lost and their walks thrown away, and
  // first_blocked tests the motions of the branch that wins.
  void walk(std::vector<Step>& branch, int steps, bool lazy = false) {
    ++random_walks;
    std::vector<Chain3Coords> own;
    std::vector<Config> scratch;
    for (int t = 0; t < steps; ++t) {
      if (!context_.keep_going(progress(), "transfer search")) return;
      memo_.bound();
      const Step& at = branch.back();
      const std::vector<Chain3Coords>& next = neighbours(at.coords, own);
      if (next.empty()) return;
      const auto k = static_cast<std::size_t>(rng_.below(next.size()));
      GridMemo::Point* known = memo_.point(next[k]);
      if (known != nullptr && known->collision_known &&
          !(known->collision.free && known->within_limits)) {
        continue;
      }
      Config c;
      if (!grid_config(next[k], at.exact, c)) continue;
      if (known == nullptr || !known->collision_known) {
        const CollisionResult r = collision_of(c, known);
        if (!(r.free && within_joint_limits(scene_, c))) continue;
      }
      if (lazy) {
        Step s = grid_step(next[k], k, c);
        s.unchecked = true;
        branch.push_back(std::move(s));
        continue;
      }
      take_step(branch, next[k], k, c, scratch);
    }
  }

  int walk_length(int max_steps) {
    return 1 + static_cast<int>(rng_.below(static_cast<std::uint64_t>(max_steps)));
  }

  // ---- transits ----

  std::vector<std::int32_t> wavefront(const Vec2& source, const Segment* barrier) const {
    const WorkspaceGrid& g = potential_.grid;
    std::vector<std::uint8_t> free = potential_.free_points;
    // the bar (held fixed during a transit) is an obstacle to the arms too
    rasterise(g, bar_segment(scene_.object, path_pose_), free, 0);
    if (barrier != nullptr) rasterise(g, *barrier, free, 0);
    return nf1(g, free, source);
  }

  double aim_value(const TransitAim& aim, const Config& c, std::array<ArmPoints, 2>& pts) const {
    double u = 0.0;
    for (std::size_t i = 0; i < 2; ++i) {
      if (aim.moving[i]) u += arm_aim(aim, i, c.arms[i], pts[i]);
    }
    return u;
  }

  // Moving arm i's share of aim_value, with joints q.
  double arm_aim(const TransitAim& aim, std::size_t i, const std::vector<double>& q,
                 ArmPoints& pts) const {
    forward_kinematics(scene_.arms[i], q, pts);
    return nf1_value(potential_.grid, aim.wave[i], pts.effector(), potential_.unreached);
  }

  // The links of the barrier's arm that cut the barrier: a motion that does not pass through it
  // keeps that number (a link sweeping across the barrier changes it by one), so a transit keeps
  // the number its start has, and the arm can change sides only around the obstacle.
  int barrier_cuts(const TransitAim& aim, const Config& c) const {
    if (!aim.barrier) return 0;
    ArmPoints p;
    forward_kinematics(scene_.arms[static_cast<std::size_t>(aim.barrier_arm)],
                       c.arms[static_cast<std::size_t>(aim.barrier_arm)], p);
    int cuts = 0;
    for (int k = 0; k < p.n; ++k)
      cuts += segments_intersect(p.link(k), aim.barrier_segment) ? 1 : 0;
    return cuts;
  }

  bool in_goal_sector(const TransitAim& aim, const Config& c) const {
    if (!aim.sector) return true;
    const auto arm = static_cast<std::size_t>(aim.barrier_arm);
    const ArmPoints p = forward_kinematics(scene_.arms[arm], c.arms[arm]);
    const Vec2 d = p.p[2] - p.p[3];
    return in_sector(dm::atan2(d.y(), d.x()), aim.sector_lo, aim.sector_hi);
  }

  // The configuration with each moving arm's effector on its target, its last link at the angle
  // it has in `c`, on the branch nearest `c`: where a transit that has arrived ends.
  // (The pairing held after the transit does not change the arms' inverse kinematics.)
  bool goal_near(const TransitAim& aim, const Config& c, std::array<int, 2> /*pairing*/,
                 Config& out) const {
    out = c;
    for (std::size_t i = 0; i < 2; ++i) {
      if (!aim.moving[i]) continue;
      if (!arm_on_point(scene_.arms[i], aim.target[i], redundancy_of(c.arms[i]), c.arms[i],
                        out.arms[i])) {
        return false;
      }
    }
    return in_goal_sector(aim, out) && validity_.is_free(out);
  }

  // The `tries` goals of `aim` nearest `c` by joint travel (transit_goals_tried when 0), nearest
  // first.
  std::vector<std::size_t> nearest_goals(const TransitAim& aim, const Config& c,
                                         std::size_t tries = 0) const {
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t k = 0; k < aim.goals.size(); ++k) {
      near.emplace_back(joint_travel(unwrapped_near(aim.goals[k], c, scene_), c), k);
    }
    std::stable_sort(near.begin(), near.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    if (tries == 0) tries = static_cast<std::size_t>(settings_.transit_goals_tried);
    std::vector<std::size_t> out;
    for (std::size_t t = 0; t < near.size() && t < tries; ++t) out.push_back(near[t].second);
    return out;
  }

  // With transit_shortcuts, a transit from `from` to one of the goals of `aim` (both arms moving)
  // made of two one-arm transits, each a grid search over its arm's 3 joints: one arm goes to the
  // goal's joints, then the other, or the other way round, to the nearest goals first. Far
  // cheaper than a search over the 6 joints together, and enough for the start's grasp, where the
  // arms begin apart (the paper plans every transit by RPP).
  bool in_turn(const TransitAim& aim, const Config& from, std::vector<Config>& out) {
    if (!settings_.transit_shortcuts) return false;
    TransitSettings ts =
        detail::transit_settings(settings_.transit_step_rad, kInTurnExpansions, true);
    const std::size_t tries = 4 * static_cast<std::size_t>(settings_.transit_goals_tried);
    for (const std::size_t k : nearest_goals(aim, from, tries)) {
      const Config to = unwrapped_near(aim.goals[k], from, scene_);
      for (const std::size_t first : {std::size_t{0}, std::size_t{1}}) {
        Config mid = from;
        mid.arms[first] = to.arms[first];
        if (!validity_.is_free(mid)) continue;
        ts.moving = {first == 0, first == 1};
        const TransitResult a = plan_transit(validity_, from, mid, ts, context_);
        if (stopped()) return false;
        if (!a.found) continue;
        ts.moving = {first == 1, first == 0};
        const TransitResult b = plan_transit(validity_, a.waypoints.back(), to, ts, context_);
        if (stopped()) return false;
        if (!b.found) continue;
        out = a.waypoints;
        out.insert(out.end(), b.waypoints.begin() + 1, b.waypoints.end());
        return true;
      }
    }
    return false;
  }

  // With transit_shortcuts, the straight motions (and a short grid search) of plan_transit from
  // `from` to the goals of `aim` nearest it, before any RPP: they cost a few motion checks and
  // often suffice (the paper plans every transit by RPP).
  bool direct(const TransitAim& aim, const Config& from, std::vector<Config>& out) {
    if (!settings_.transit_shortcuts) return false;
    // Both arms moving (a swap, or the start's grasp once in_turn has failed): straight motions
    // alone. A swap's arms must pass each other, which a short search over their 6 joints does
    // not find (figure-1: not once in 162 swaps over 20 seeds).
    const bool both = aim.moving[0] && aim.moving[1];
    TransitSettings ts =
        detail::transit_settings(settings_.transit_step_rad, both ? 0 : kDirectExpansions, true);
    ts.moving = aim.moving;
    for (const std::size_t k : nearest_goals(aim, from)) {
      const Config to = unwrapped_near(aim.goals[k], from, scene_);
      const TransitResult r = plan_transit(validity_, from, to, ts, context_);
      if (r.found) {
        out = r.waypoints;
        return true;
      }
      if (stopped()) return false;
    }
    return false;
  }

  // direct() from a minimum `m` towards the goals of a transit's `aim`, which are a function of m
  // and of `which` (-1 for a swap, else the moving arm and the obstacle of a one-arm transit):
  // the search comes back to the same minima many times, so the answer is kept (bounded).
  bool direct_from(const Config& m, int which, const TransitAim& aim, std::vector<Config>& out) {
    std::string key(reinterpret_cast<const char*>(&which), sizeof which);
    const auto add = [&key](double v) { key.append(reinterpret_cast<const char*>(&v), sizeof v); };
    add(m.object.x);
    add(m.object.y);
    add(m.object.theta);
    for (const std::vector<double>& q : m.arms) {
      for (const double v : q) add(v);
    }
    if (const auto it = direct_memo_.find(key); it != direct_memo_.end()) {
      if (it->second.empty()) return false;
      out = it->second;
      return true;
    }
    if (direct_memo_.size() >= kDirectMemo) direct_memo_.clear();
    const bool found = direct(aim, m, out);
    if (stopped()) return false;  // an interrupted answer is not kept
    direct_memo_.emplace(std::move(key), found ? out : std::vector<Config>{});
    return found;
  }

  // Joins `from` to `to` with the arms of `aim` moving, the bar fixed.
  bool join(const TransitAim& aim, const Config& from, const Config& to, std::vector<Config>& out) {
    TransitSettings ts =
        detail::transit_settings(settings_.transit_step_rad, kJoinExpansions, true);
    ts.moving = aim.moving;
    const TransitResult r = plan_transit(validity_, from, to, ts, context_);
    if (!r.found) return false;
    out.insert(out.end(), r.waypoints.begin() + 1, r.waypoints.end());
    return true;
  }

  // Randomized potential field planning of a transit in the moving arms' joint grid (one or two
  // arms, 3 joints each): down motions along the effectors' wavefronts, random walks at their
  // minima; once arrived, the end joined to a goal configuration (the one nearest, else those the
  // scan found, nearest first). The waypoints begin with `from`; `pairing` is the one held after.
  bool plan_transit_rpp(const TransitAim& aim, const Config& from, std::array<int, 2> pairing,
                        std::vector<Config>& out, long& other_arm_hits) {
    out.assign(1, from);
    std::array<ArmPoints, 2> pts;
    double u = aim_value(aim, from, pts);
    long motions = 0;
    std::vector<std::pair<double, std::size_t>> order;
    const int start_cuts = barrier_cuts(aim, from);
    const double step = settings_.transit_step_rad;
    // The moves to adjacent points of the joint grid (one joint of a moving arm by one step)
    // within the stops, from `c` into `cand`; the moves are tried without copying `c`.
    struct Move {
      std::size_t arm;
      std::size_t joint;
      double delta;
    };
    std::vector<Move> cand;
    std::vector<double> q;
    auto neighbours = [&](const Config& c) {
      cand.clear();
      for (std::size_t i = 0; i < 2; ++i) {
        if (!aim.moving[i]) continue;
        for (std::size_t j = 0; j < 3; ++j) {
          for (const double d : {-step, step}) {
            q = c.arms[i];
            q[j] += d;
            if (joints_within_limits(scene_.arms[i], q)) cand.push_back({i, j, d});
          }
        }
      }
    };
    auto moved = [](const Config& c, const Move& m) {
      Config n = c;
      n.arms[m.arm][m.joint] += m.delta;
      return n;
    };
    std::vector<std::pair<Config, Config>> blocked;  // motions that verify found blocked
    auto take = [&](const Config& n) {
      ++motions;
      const CollisionResult r = validity_.first_collision(n);

      if (!r.free) {
        if ((r.a.kind == BodyKind::Link && r.b.kind == BodyKind::Link && r.a.arm != r.b.arm)) {
          ++other_arm_hits;
        }
        return false;
      }
      if (barrier_cuts(aim, n) != start_cuts) return false;
      for (const auto& [a, b] : blocked) {
        if (a.arms == out.back().arms && b.arms == n.arms) return false;  // the bar is fixed
      }
      return true;
    };
    // Whether the motions of `out` are free, tested in order from the first not yet tested: a
    // blocked one is kept in `blocked`, and `out` ends before it. Most transits fail, and their
    // motions are never tested: only those of one that arrives (its configurations are, by take).
    std::size_t verified = 1;
    auto verify = [&] {
      for (; verified < out.size(); ++verified) {
        if (!validity_.is_interior_free(out[verified - 1], out[verified])) {
          blocked.emplace_back(out[verified - 1], out[verified]);
          out.resize(verified);
          u = aim_value(aim, out.back(), pts);
          return false;
        }
      }
      return true;
    };
    for (;;) {
      if (!context_.keep_going(progress(), "transit search")) return false;
      if (motions >= settings_.transit_max_motions) return false;
      // down motion
      for (;;) {
        if (motions >= settings_.transit_max_motions) break;
        const Config& at = out.back();
        neighbours(at);
        // each arm's share of the potential at `at`: a move changes one arm's
        std::array<double, 2> share{0.0, 0.0};
        for (std::size_t i = 0; i < 2; ++i) {
          if (aim.moving[i]) share[i] = arm_aim(aim, i, at.arms[i], pts[i]);
        }
        order.clear();
        for (std::size_t k = 0; k < cand.size(); ++k) {
          const Move& m = cand[k];
          q = at.arms[m.arm];
          q[m.joint] += m.delta;
          const double mine = arm_aim(aim, m.arm, q, pts[m.arm]);
          const double v = m.arm == 0 ? mine + share[1] : share[0] + mine;
          if (v < u) order.emplace_back(v, k);
        }
        std::stable_sort(order.begin(), order.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        bool went = false;
        for (const auto& [v, k] : order) {
          Config n = moved(out.back(), cand[k]);
          if (!take(n)) continue;
          out.push_back(std::move(n));
          u = v;
          went = true;
          break;
        }
        if (!went) break;
      }
      if (u <= kArrivedCells * (aim.moving[0] + aim.moving[1])) {
        if (!verify()) continue;
        Config g;
        if (!aim.exact_goal && goal_near(aim, out.back(), pairing, g) &&
            join(aim, out.back(), g, out)) {
          return true;
        }
        // the goals of the scan, nearest first
        for (const std::size_t k : nearest_goals(aim, out.back())) {
          const Config to = unwrapped_near(aim.goals[k], out.back(), scene_);
          if (join(aim, out.back(), to, out)) return true;
          motions += 50;
        }
      }
      // random walk out of the minimum
      const int steps = walk_length(settings_.transit_walk_max_steps);
      for (int t = 0; t < steps && motions < settings_.transit_max_motions; ++t) {
        neighbours(out.back());
        if (cand.empty()) break;
        const auto k = static_cast<std::size_t>(rng_.below(cand.size()));
        Config n = moved(out.back(), cand[k]);
        if (!take(n)) continue;
        out.push_back(std::move(n));
      }
      u = aim_value(aim, out.back(), pts);
    }
  }

  // A two-arm transit from `m` (holding the bar with its pairing) to a grasp of the other pairing.
  bool swap_transit(const Step& m, TransitPath& t, Chain3Coords& end_coords) {
    const std::array<int, 2> to{m.coords.pairing[1], m.coords.pairing[0]};
    path_pose_ = m.exact.object;
    const Chain3Scan scan = chain3_scan_pair(scene_, validity_, grid_, m.exact.object, to);
    if (scan.found.empty()) {
      ++transit_no_goal;
      why_not = "a grasp swap's goal region is empty";
      return false;
    }
    TransitAim aim;
    aim.moving = {true, true};
    for (std::size_t i = 0; i < 2; ++i) {
      aim.target[i] = grasp_point(scene_.object, m.exact.object, to[i]);
      aim.wave[i] = wavefront(aim.target[i], nullptr);
    }
    for (const Chain3Found& f : scan.found) aim.goals.push_back(f.config);
    long other = 0;
    if (!direct_from(m.exact, -1, aim, t.waypoints) &&
        !plan_transit_rpp(aim, m.exact, to, t.waypoints, other)) {
      ++transit_failures;
      why_not = "a grasp swap's transit was not found";
      return false;
    }
    t.kind = SegmentKind::TwoArmTransit;
    t.pairing = to;
    return chain3_coords_of(scene_, grid_, t.waypoints.back(), to, end_coords,
                            grasp_tolerance(scene_));
  }

  // A one-arm transit of `arm` around one of the obstacles it hit, chosen at random: the segment
  // from its grasp point G to the obstacle's nearest point P is a barrier it may not cross, and a
  // wavefront from the far side of the barrier draws its effector back to G around the obstacle.
  bool one_arm_transit(const Step& m, std::size_t arm, const std::vector<int>& hit, TransitPath& t,
                       Chain3Coords& end_coords) {
    if (hit.empty()) {
      ++transit_no_obstacle;
      why_not = "no obstacle was hit to go around";
      return false;
    }
    const int obstacle = hit[static_cast<std::size_t>(rng_.below(hit.size()))];
    const std::array<int, 2> pairing = m.coords.pairing;
    path_pose_ = m.exact.object;
    const Vec2 g = grasp_point(scene_.object, m.exact.object, pairing[arm]);
    // P: the obstacle's point nearest G
    const std::vector<Vec2>& poly = scene_.obstacles[static_cast<std::size_t>(obstacle)].polygon;
    Vec2 p = poly.front();
    double best = (p - g).norm();
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Vec2& a = poly[k];
      const Vec2& b = poly[(k + 1) % poly.size()];
      const Vec2 ab = b - a;
      const double len2 = ab.squaredNorm();
      const double s = len2 > 0.0 ? std::clamp((g - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const Vec2 q = a + s * ab;
      if ((q - g).norm() < best) {
        best = (q - g).norm();
        p = q;
      }
    }
    const double cell = std::max(potential_.grid.dx, potential_.grid.dy);
    if (!(best > 1e-3)) {
      ++transit_failures;
      why_not = "an obstacle touches the grasp point: no room for a barrier";
      return false;
    }
    // the sectors about G cut by the barrier and the bar
    const auto angle = [](const Vec2& d) { return dm::atan2(d.y(), d.x()); };
    std::vector<std::pair<double, int>> rays;  // angle, 1 for the barrier
    rays.emplace_back(angle(p - g), 1);
    const Segment bar = bar_segment(scene_.object, m.exact.object);
    for (const Vec2& end : {bar.a, bar.b}) {
      if ((end - g).norm() > 1e-9) rays.emplace_back(angle(end - g), 0);
    }
    std::sort(rays.begin(), rays.end());
    const ArmPoints pts = forward_kinematics(scene_.arms[arm], m.exact.arms[arm]);
    const double link = angle(pts.p[2] - pts.p[3]);
    // the sector holding the last link: between rays k and k+1 (cyclically)
    const std::size_t n = rays.size();
    std::size_t k = n - 1;
    for (std::size_t r = 0; r < n; ++r) {
      const double lo = rays[r].first;
      const double hi = r + 1 < n ? rays[r + 1].first : rays[0].first + kTwoPi;
      if (in_sector(link, lo, hi)) {
        k = r;
        break;
      }
    }
    // the other side of the barrier: the sector beyond whichever bound of k is the barrier
    const std::size_t next = (k + 1) % n;
    std::size_t lo_ray = 0;
    std::size_t hi_ray = 0;
    if (rays[next].second == 1) {
      lo_ray = next;
      hi_ray = (next + 1) % n;
    } else if (rays[k].second == 1) {
      lo_ray = (k + n - 1) % n;
      hi_ray = k;
    } else {
      ++transit_failures;
      why_not = "the barrier does not bound the arm's side";
      return false;
    }
    TransitAim aim;
    aim.moving[arm] = true;
    aim.target[arm] = g;
    aim.sector = true;
    aim.sector_lo = rays[lo_ray].first;
    aim.sector_hi = rays[hi_ray].first;
    if (aim.sector_hi <= aim.sector_lo) aim.sector_hi += kTwoPi;
    const double mid = 0.5 * (aim.sector_lo + aim.sector_hi);
    const double half = 0.5 * (aim.sector_hi - aim.sector_lo);
    double s = 0.0;
    double c = 0.0;
    dm::sincos(mid, s, c);
    double sin_half = 0.0;
    double cos_half = 0.0;
    dm::sincos(std::min(half, 0.5 * kPi), sin_half, cos_half);
    const double r = std::min(10.0, 2.0 / std::max(sin_half, 0.2)) * cell;
    const Segment barrier{g, p};
    aim.wave[arm] = wavefront(g + r * Vec2{c, s}, &barrier);
    aim.barrier = true;
    aim.barrier_arm = static_cast<int>(arm);
    const Vec2 u = (p - g) / best;
    aim.barrier_segment = {g + std::min(1.5 * cell, 0.5 * best) * u, p};
    // the goal region exists: the 1-D cross-section, on the far side of the barrier
    const Chain3Scan scan =
        chain3_scan_arm(scene_, validity_, grid_, m.exact, static_cast<int>(arm), pairing[arm]);
    for (const Chain3Found& f : scan.found) {
      if (in_goal_sector(aim, f.config)) aim.goals.push_back(f.config);
    }
    if (aim.goals.empty()) {
      ++transit_no_goal;
      why_not = "a one-arm transit's goal region (beyond its barrier) is empty";
      return false;
    }
    long other = 0;
    if (!direct_from(m.exact, static_cast<int>(arm) * 1024 + obstacle, aim, t.waypoints) &&
        !plan_transit_rpp(aim, m.exact, pairing, t.waypoints, other)) {
      ++transit_failures;
      if (other > 0) ++one_arm_blocked_by_other;
      why_not = "a one-arm transit around its barrier was not found";
      return false;
    }
    t.kind = SegmentKind::OneArmTransit;
    t.arm = static_cast<int>(arm);
    t.pairing = pairing;
    return chain3_coords_of(scene_, grid_, t.waypoints.back(), pairing, end_coords,
                            grasp_tolerance(scene_));
  }

  // A transit from the minimum `m`, of the kind the down motion's collisions choose, appended to
  // `branch` (which holds m) as a step; false when none was found.
  bool transit(std::vector<Step>& branch, const Hits& hits) {
    ++transit_attempts;
    const Step m = branch.back();
    TransitPath t;
    Chain3Coords end;
    bool ok = false;
    const long obstacles = hits.obstacle[0] + hits.obstacle[1];
    const long swap_votes = hits.inter_arm + (settings_.reach_votes_swap ? hits.reach : 0);
    const std::size_t arm = hits.obstacle[1] > hits.obstacle[0] ? 1 : 0;
    const bool swap = swap_votes > obstacles;
    const long aimless = transit_no_goal + transit_no_obstacle;
    ok = swap ? swap_transit(m, t, end) : one_arm_transit(m, arm, hits.which[arm], t, end);
    if (!ok && settings_.transit_fallback && !stopped() &&
        transit_no_goal + transit_no_obstacle > aimless) {
      // the chosen kind had nothing to aim at: the other kind
      ++transit_fallbacks;
      ok = swap ? one_arm_transit(m, arm, hits.which[arm], t, end) : swap_transit(m, t, end);
    }
    if (!ok) return false;
    // the transfer before it ends exactly at m, the one after it begins exactly at its end
    std::vector<Config> scratch{m.drawn};
    if (!motion(m.coords.pairing).append(m.exact, scratch, ChainEnd::Exact)) return false;
    Step s;
    s.coords = end;
    s.exact = t.waypoints.back();
    s.drawn = motion(end.pairing).drawn_back(s.exact);
    if (!leaves_exactly(s)) return false;
    s.u = potential(end, s.exact);
    s.transit = static_cast<int>(transits.size());
    transits.push_back(std::move(t));
    branch.push_back(std::move(s));
    return true;
  }

  // ---- the search ----

  // The goal reached by the path's last point: a transfer to the exact goal pose, then a
  // two-arm transit to the scene's goal configuration.
  bool finish() {
    const Step& at = path.back();
    const ClosedChain m = motion(at.coords.pairing);
    // the last links' angles of `at`, else the nearest others within 3 steps: the exact pose is
    // up to half a step from the grid's, where the same angles may touch an obstacle
    std::vector<std::array<int, 2>> offsets;
    for (int a = -3; a <= 3; ++a) {
      for (int b = -3; b <= 3; ++b) offsets.push_back({a, b});
    }
    std::stable_sort(offsets.begin(), offsets.end(), [](const auto& x, const auto& y) {
      return std::abs(x[0]) + std::abs(x[1]) < std::abs(y[0]) + std::abs(y[1]);
    });
    Config c;
    bool reached = false;
    std::vector<Config> scratch;
    for (const auto& off : offsets) {
      c = at.exact;
      c.object = scene_.goal.object;
      c.object.theta = nearest_equivalent(c.object.theta, at.exact.object.theta);
      bool solved = true;
      for (std::size_t i = 0; i < 2 && solved; ++i) {
        const Vec2 g = grasp_point(scene_.object, c.object, at.coords.pairing[i]);
        Redundancy r = redundancy_of(at.exact.arms[i]);
        r.phi[0] += off[i] * grid_.step_rad;
        solved = arm_on_point(scene_.arms[i], g, r, at.exact.arms[i], c.arms[i]);
      }
      if (!solved || !validity_.is_free(c)) continue;
      scratch.assign(1, at.drawn);
      if (m.append(c, scratch) && m.append(c, scratch, ChainEnd::Exact)) {
        reached = true;
        break;
      }
    }
    if (!reached) return false;
    path_pose_ = c.object;
    TransitAim aim;
    aim.moving = {true, true};
    const Config goal = unwrapped_near(scene_.goal, c, scene_);
    for (std::size_t i = 0; i < 2; ++i) {
      aim.target[i] = effector_point(scene_.arms[i], goal.arms[i]);
      aim.wave[i] = wavefront(aim.target[i], nullptr);
    }
    TransitPath t;
    TransitSettings ts =
        detail::transit_settings(settings_.transit_step_rad, kJoinExpansions, true);
    const TransitResult direct = plan_transit(validity_, c, goal, ts, context_);
    if (direct.found) {
      t.waypoints = direct.waypoints;
    } else {
      aim.goals.push_back(goal);
      long other = 0;
      // the goal configuration is the only one of its region
      if (!plan_transit_rpp_to(aim, c, goal, t.waypoints, other)) {
        return false;
      }
    }
    goal_pose_config = c;
    goal_transit = std::move(t);
    return true;
  }

  // RPP towards one configuration (the scene's start or goal transit): arrived means joined.
  bool plan_transit_rpp_to(TransitAim& aim, const Config& from, const Config& to,
                           std::vector<Config>& out, long& other) {
    aim.goals.assign(1, to);
    aim.sector = false;
    aim.exact_goal = true;
    // goal_near cannot place the arms on the exact goal; only the goal itself is joined
    for (std::size_t i = 0; i < 2; ++i) aim.target[i] = effector_point(scene_.arms[i], to.arms[i]);
    return plan_transit_rpp(aim, from, {0, 1}, out, other);
  }

  // Whether a transfer can begin at `s` exactly: its first motion, to s drawn back, is free.
  bool leaves_exactly(const Step& s) const {
    std::vector<Config> scratch{s.exact};
    return motion(s.coords.pairing).append(s.exact, scratch);
  }

  // The first grasp: from the scene's start, a two-arm transit to a free grasp configuration of
  // the start pose (pairing {0, 1} first), or none when the start holds the bar already.
  bool begin() {
    const Config& s = scene_.start;
    for (const std::array<int, 2> p : {std::array<int, 2>{0, 1}, std::array<int, 2>{1, 0}}) {
      Chain3Coords c;
      if (chain3_coords_of(scene_, grid_, s, p, c, grasp_tolerance(scene_)) &&
          leaves_exactly(make_step(c, s))) {
        path.push_back(make_step(c, s));
        return true;
      }
    }
    path_pose_ = s.object;
    for (const std::array<int, 2> p : {std::array<int, 2>{0, 1}, std::array<int, 2>{1, 0}}) {
      const Chain3Scan scan = chain3_scan_pair(scene_, validity_, grid_, s.object, p);
      if (scan.found.empty()) continue;
      TransitAim aim;
      aim.moving = {true, true};
      for (std::size_t i = 0; i < 2; ++i) {
        aim.target[i] = grasp_point(scene_.object, s.object, p[i]);
        aim.wave[i] = wavefront(aim.target[i], nullptr);
      }
      for (const Chain3Found& f : scan.found) aim.goals.push_back(f.config);
      std::vector<Config> w;
      long other = 0;
      bool found = in_turn(aim, s, w) || direct(aim, s, w) || plan_transit_rpp(aim, s, p, w, other);
      // then goals spread over the whole cross-section, each with a longer grid search
      TransitSettings ts =
          detail::transit_settings(settings_.transit_step_rad, kJoinExpansions, true);
      const std::size_t spread = 4 * static_cast<std::size_t>(settings_.transit_goals_tried);
      const std::size_t stride = std::max<std::size_t>(1, aim.goals.size() / spread);
      for (std::size_t k = 0; !found && k < aim.goals.size() && !stopped(); k += stride) {
        const TransitResult r =
            plan_transit(validity_, s, unwrapped_near(aim.goals[k], s, scene_), ts, context_);
        if (r.found) {
          w = r.waypoints;
          found = true;
        }
      }
      if (stopped()) return false;
      if (!found) continue;
      Chain3Coords c;
      if (!chain3_coords_of(scene_, grid_, w.back(), p, c, grasp_tolerance(scene_)) ||
          !leaves_exactly(make_step(c, w.back()))) {
        continue;
      }
      start_transit.kind = SegmentKind::TwoArmTransit;
      start_transit.pairing = p;
      start_transit.waypoints = std::move(w);
      path.push_back(make_step(c, start_transit.waypoints.back()));
      return true;
    }
    why_not = "no free grasp of the start pose could be reached from the start";
    return false;
  }

  // RPP over the closed chain's grid (the paper's loop, background 2.6). True when the path's
  // last point is the goal pose and finish() has joined the goal.
  bool run() {
    u_start_ = path.front().u;
    Hits hits;
    descend(path, hits);
    for (;;) {
      if (stopped()) return false;
      ++minima;
      const Step& m = path.back();
      if (at_goal_pose(m.coords)) {
        if (finish()) return true;
        if (stopped()) return false;
      }
      if (minima >= settings_.max_minima) {
        why_not = "no path after " + std::to_string(minima) + " local minima (max_minima)";
        return false;
      }
      bool won = false;
      for (int attempt = 0; attempt < settings_.escape_attempts && !won; ++attempt) {
        ++escapes_tried;
        std::vector<Step> branch{path.back()};
        Hits next_hits;
        const double draw = rng_.unit();
        if (draw < settings_.walk_probability) {
          walk(branch, walk_length(settings_.walk_max_steps), true);
        } else if (!transit(branch, hits)) {
          if (stopped()) return false;
          continue;
        }
        descend(branch, next_hits, true);
        if (stopped()) return false;
        // The lazy walk's and descent's motions, once the escape would win: a blocked one ends the
        // branch, which descends again (the memo keeps the verdict, so the descent goes another
        // way); the last round tests every motion as it goes.
        for (int round = 1; branch.back().u < path.back().u; ++round) {
          const std::size_t b = first_blocked(branch);
          if (b == branch.size()) break;
          branch.resize(b);
          next_hits = Hits{};
          descend(branch, next_hits, round < kLazyRounds);
          if (stopped()) return false;
        }
        if (branch.back().u < path.back().u) {
          path.insert(path.end(), branch.begin() + 1, branch.end());
          hits = std::move(next_hits);
          ++escapes_won;
          won = true;
        }
      }
      if (won) continue;
      // random backtracking to a configuration of the current path
      ++backtracks;
      const auto b = static_cast<std::size_t>(rng_.below(path.size()));
      path.resize(b + 1);
      walk(path, walk_length(settings_.walk_max_steps));
      hits = Hits{};
      descend(path, hits);
    }
  }

  double progress() const {
    if (path.empty() || !(u_start_ > 0.0)) return 0.0;
    return std::clamp(0.9 * (1.0 - path.back().u / u_start_), 0.0, 0.9);
  }

 private:
  const Scene& scene_;
  const Planner3Settings& settings_;
  const Chain3Grid& grid_;
  const BarPotential& potential_;
  const Validity& validity_;
  PlanContext& context_;
  Random rng_;
  GridMemo memo_;
  // direct_from's answers (empty: none found)
  static constexpr std::size_t kDirectMemo = 256;
  std::unordered_map<std::string, std::vector<Config>> direct_memo_;
  Pose path_pose_{};  // the bar's pose during the transit being planned
  double u_start_ = 0.0;
};

// ---- smoothing ----

double travel(const std::vector<Config>& w) {
  double d = 0.0;
  for (std::size_t k = 1; k < w.size(); ++k) d += joint_travel(w[k - 1], w[k]);
  return d;
}

// The shortcuts (i, j) refused since the path last changed. A shortcut's test depends only on its
// two ends, so a pair drawn again is refused without testing it again: the same plan, without
// testing, say, a three-point path's one shortcut once per trial.
class RefusedShortcuts {
 public:
  bool has(std::size_t i, std::size_t j) const {
    return std::find(pairs_.begin(), pairs_.end(), std::pair{i, j}) != pairs_.end();
  }
  void add(std::size_t i, std::size_t j) { pairs_.emplace_back(i, j); }
  void clear() { pairs_.clear(); }

 private:
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
};

// Random shortcuts of a path: `free(i, j)` replaces the points between i and j by the shortcut
// when it is possible.
// A stop of the context ends the trials early (the caller asks the context afterwards).
template <typename Free>
void smooth_path(std::vector<Config>& w, int trials, Random& rng, PlanContext& context,
                 const Free& free) {
  RefusedShortcuts refused;
  for (int t = 0; t < trials && w.size() > 2; ++t) {
    if (!context.keep_going(0.92, "smoothing")) return;
    const auto i = static_cast<std::size_t>(rng.below(w.size() - 2));
    const auto j = i + 2 + static_cast<std::size_t>(rng.below(w.size() - i - 2));
    if (refused.has(i, j)) continue;
    if (!free(i, j)) {
      refused.add(i, j);
      continue;
    }
    w.erase(w.begin() + static_cast<std::ptrdiff_t>(i) + 1,
            w.begin() + static_cast<std::ptrdiff_t>(j));
    refused.clear();
  }
}

// Random shortcuts of a transit: a straight motion between two of its waypoints replaces those
// between when free.
void smooth_transit(const Validity& validity, std::vector<Config>& w, int trials, Random& rng,
                    PlanContext& context) {
  smooth_path(w, trials, rng, context,
              [&](std::size_t i, std::size_t j) { return validity.is_motion_free(w[i], w[j]); });
}

// Random shortcuts of a transfer's points (exact configurations of one pairing): the closed
// chain's motion between two of them replaces the points between when it is possible.
void smooth_transfer(const ClosedChain& m, std::vector<Config>& pts, int trials, Random& rng,
                     PlanContext& context) {
  std::vector<Config> scratch;
  smooth_path(pts, trials, rng, context, [&](std::size_t i, std::size_t j) {
    return m.step_free(m.drawn_back(pts[i]), pts[j], scratch);
  });
}

// The transfer's waypoints through `pts` (exact, one pairing): exact at both ends, drawn back
// between, densified by the closed chain.
bool transfer_waypoints(const ClosedChain& m, const std::vector<Config>& pts,
                        std::vector<Config>& out) {
  out.assign(1, pts.front());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (!m.append(pts[k], out)) return false;
  }
  return m.append(pts.back(), out, ChainEnd::Exact);
}

// NF1 over the bar's configuration grid: breadth-first steps from the goal's point through the
// points where the bar is free, each of x, y and theta (which wraps) one step either way, front
// by front; kUnreachedSteps where the bar is blocked or cut off from the goal. Polls the context
// every 65536 points (a stop leaves `stopped` set and the field unfinished).
CobjField cobj_nf1(const BarGrid& bars, const std::array<int, 3>& goal, PlanContext& context,
                   bool& stopped) {
  CobjField f;
  f.nx = bars.spec.nx;
  f.ny = bars.spec.ny;
  f.nt = bars.spec.ntheta;
  const std::size_t px = static_cast<std::size_t>(f.nx) + 2;
  const std::size_t slice = px * (static_cast<std::size_t>(f.ny) + 2);
  // the border rows and columns are blocked: x and y steps need no bounds test
  f.d.assign(slice * static_cast<std::size_t>(f.nt), kUnreachedSteps);
  for (int k = 0; k < f.nt; ++k) {
    for (int j = 0; j < f.ny; ++j) {
      const std::uint8_t* in = bars.free.data() + bars.index(0, j, k);
      std::uint16_t* out = f.d.data() + f.index(0, j, k);
      for (int i = 0; i < f.nx; ++i) out[i] = in[i] != 0 ? kOpenSteps : kUnreachedSteps;
    }
  }
  // kMaxCobjPoints keeps every index within 32 bits
  const auto last = static_cast<std::uint32_t>(slice * static_cast<std::size_t>(f.nt - 1));
  const auto up = static_cast<std::uint32_t>(slice);
  const auto row = static_cast<std::uint32_t>(px);
  std::vector<std::uint32_t> front;
  std::vector<std::uint32_t> next;
  std::uint16_t steps = 0;
  const auto visit = [&](std::uint32_t u) {
    if (f.d[u] != kOpenSteps) return;
    f.d[u] = steps;
    next.push_back(u);
  };
  visit(static_cast<std::uint32_t>(f.index(goal[0], goal[1], goal[2])));
  std::uint32_t work = 0;
  while (!next.empty() && steps + 1 < kOpenSteps) {
    front.swap(next);
    next.clear();
    ++steps;
    for (const std::uint32_t u : front) {
      if ((++work & 0xFFFF) == 0 && !context.keep_going(0.0, "potential")) {
        stopped = true;
        return f;
      }
      visit(u - 1);
      visit(u + 1);
      visit(u - row);
      visit(u + row);
      visit(u >= up ? u - up : u + last);
      visit(u < last ? u + up : u - last);
    }
  }
  std::replace(f.d.begin(), f.d.end(), kOpenSteps, kUnreachedSteps);
  return f;
}

}  // namespace

Plan plan_planner3(const Scene& scene, const Planner3Settings& settings, PlanContext& context) {
  detail::PlanRun run(scene, "planner3", context);
  Plan& plan = run.plan();
  const Chain3Grid grid = make_chain3_grid(scene, settings.chain);
  if (grid.status == PlanStatus::InvalidScene) {
    return run.finish(PlanStatus::InvalidScene, "planner 3: " + grid.message);
  }
  const Validity validity(scene, {}, kPlannerProof);
  const TransitSettings arms_only =
      detail::transit_settings(settings.transit_step_rad, 200'000, true);
  switch (run.transit_arms_only(validity, arms_only)) {
    case detail::PlanRun::ArmsOnly::Found:
      return run.certify();
    case detail::PlanRun::ArmsOnly::Stopped:
      return run.stopped("transit search");
    case detail::PlanRun::ArmsOnly::NotFound:
    case detail::PlanRun::ArmsOnly::NotApplicable:
      break;
  }
  if (!validity.is_free(scene.start)) {
    return run.finish(PlanStatus::Failed, "the start configuration is not free");
  }
  if (!validity.is_free(scene.goal)) {
    return run.finish(PlanStatus::Failed, "the goal configuration is not free");
  }

  // the bar's potential
  if (!context.keep_going(0.0, "potential")) return run.stopped("potential");
  const double t_pot = context.elapsed_ms();
  BarPotential potential;
  {
    const Vec2 size = scene.workspace.hi - scene.workspace.lo;
    const double longer = std::max(size.x(), size.y());
    const int nx =
        std::max(4, static_cast<int>(std::lround(settings.potential_grid * size.x() / longer)));
    const int ny =
        std::max(4, static_cast<int>(std::lround(settings.potential_grid * size.y() / longer)));
    potential.grid = make_workspace_grid(scene, nx, ny);
    const auto keep_going = [&] { return context.keep_going(0.0, "potential"); };
    if (settings.bar_potential == Planner3Settings::BarPotentialKind::ControlPoints) {
      const std::vector<std::uint8_t> free =
          point_free_bitmap(scene, potential.grid, scene.object.radius, keep_going);
      if (free.empty()) return run.stopped("potential");
      const Segment goal_ends = bar_segment(scene.object, scene.goal.object);
      potential.va = nf1(potential.grid, free, goal_ends.a);
      potential.vb = nf1(potential.grid, free, goal_ends.b);
    }
    potential.unreached = static_cast<double>(nx) * ny + 1.0;
    potential.free_points = point_free_bitmap(scene, potential.grid, 0.0, keep_going);
    if (potential.free_points.empty()) return run.stopped("potential");
    potential.rule = settings.arbitration;
    potential.epsilon = settings.arbitration_epsilon;
    const Pose& g = scene.goal.object;
    potential.goal = {
        std::clamp(static_cast<int>(std::lround((g.x - grid.origin.x()) / grid.step_m - 0.5)), 0,
                   grid.nx - 1),
        std::clamp(static_cast<int>(std::lround((g.y - grid.origin.y()) / grid.step_m - 0.5)), 0,
                   grid.ny - 1),
        (static_cast<int>(std::lround(wrap_angle(g.theta) / grid.step_rad)) % grid.n + grid.n) %
            grid.n};
  }
  if (settings.bar_potential == Planner3Settings::BarPotentialKind::CobjNf1) {
    const std::int64_t points = std::int64_t{grid.nx} * grid.ny * grid.n;
    if (points > kMaxCobjPoints) {
      return run.finish(PlanStatus::Failed,
                        "planner 3: bar_potential cobj_nf1 needs the bar's grid of " +
                            std::to_string(grid.nx) + " x " + std::to_string(grid.ny) + " x " +
                            std::to_string(grid.n) + " = " + std::to_string(points) +
                            " points, and takes at most " + std::to_string(kMaxCobjPoints) +
                            "; choose bar_potential control_points, or fewer "
                            "cgrasp_cells_per_turn");
    }
    BarGridSpec spec;
    spec.nx = grid.nx;
    spec.ny = grid.ny;
    spec.ntheta = grid.n;
    spec.cell_m = grid.step_m;
    const BarGrid bars =
        build_bar_grid(scene, spec, [&] { return context.keep_going(0.0, "potential"); });
    if (bars.stopped) return run.stopped("potential");
    bool stopped = false;
    potential.cobj = cobj_nf1(bars, potential.goal, context, stopped);
    if (stopped) return run.stopped("potential");
  }
  if (settings.arm_potential_weight > 0.0) {
    // the arms' targets: the free grasp of the goal pose (either pairing) with the most
    // comfortable joints, by the scan of its cross-section
    const Validity v(scene, {}, kPlannerProof);
    double best = 0.0;
    const Config* chosen = nullptr;
    std::array<Chain3Scan, 2> scans;
    std::size_t k = 0;
    for (const std::array<int, 2> p : {std::array<int, 2>{0, 1}, std::array<int, 2>{1, 0}}) {
      scans[k] = chain3_scan_pair(scene, v, grid, scene.goal.object, p);
      for (const Chain3Found& f : scans[k].found) {
        const double c = comfort_of(scene, f.config);
        if (chosen == nullptr || c < best) {
          best = c;
          chosen = &f.config;
        }
      }
      ++k;
    }
    if (chosen != nullptr) {
      for (std::size_t i = 0; i < 2; ++i) {
        const ArmPoints p = forward_kinematics(scene.arms[i], chosen->arms[i]);
        potential.elbow[i] = nf1(potential.grid, potential.free_points, p.p[1]);
        potential.wrist[i] = nf1(potential.grid, potential.free_points, p.p[2]);
      }
    }
  }
  plan.stats["potential_ms"] = context.elapsed_ms() - t_pot;

  // the search
  const double t_search = context.elapsed_ms();
  Search search(scene, settings, grid, potential, validity, context);
  const bool began = search.begin();
  const bool found = began && search.run();
  plan.stats["search_ms"] = context.elapsed_ms() - t_search;
  plan.stats["minima"] = static_cast<double>(search.minima);
  plan.stats["escapes_tried"] = static_cast<double>(search.escapes_tried);
  plan.stats["escapes_won"] = static_cast<double>(search.escapes_won);
  plan.stats["random_walks"] = static_cast<double>(search.random_walks);
  plan.stats["transit_attempts"] = static_cast<double>(search.transit_attempts);
  plan.stats["transit_failures"] = static_cast<double>(search.transit_failures);
  plan.stats["transit_no_goal"] = static_cast<double>(search.transit_no_goal);
  plan.stats["transit_no_obstacle"] = static_cast<double>(search.transit_no_obstacle);
  plan.stats["one_arm_blocked_by_other"] = static_cast<double>(search.one_arm_blocked_by_other);
  plan.stats["transit_fallbacks"] = static_cast<double>(search.transit_fallbacks);
  plan.stats["backtracks"] = static_cast<double>(search.backtracks);
  plan.stats["down_steps"] = static_cast<double>(search.down_steps);
  if (search.stopped()) return run.stopped(began ? "transfer search" : "start transit");
  if (!found) {
    std::string m = "planner 3 found no path: ";
    m += search.why_not.empty() ? std::string("the search gave up") : search.why_not;
    return run.finish(PlanStatus::Failed, m);
  }

  // smoothing and the plan's segments
  if (!context.keep_going(0.92, "smoothing")) return run.stopped("smoothing");
  const double t_smooth = context.elapsed_ms();
  Random rng(derive_seed(context.seed(), 4));
  long transits_one = 0;
  long transits_two = 0;
  double before = 0.0;
  double after = 0.0;
  auto add_transit = [&](TransitPath t) {
    before += travel(t.waypoints);
    smooth_transit(validity, t.waypoints, settings.smoothing_trials, rng, context);
    after += travel(t.waypoints);
    PlanSegment seg;
    seg.kind = t.kind;
    seg.arm = t.kind == SegmentKind::OneArmTransit ? t.arm : -1;
    seg.pairing = t.pairing;
    seg.waypoints = std::move(t.waypoints);
    if (seg.waypoints.size() < 2) seg.waypoints.push_back(seg.waypoints.back());
    plan.segments.push_back(std::move(seg));
  };
  auto add_transfer = [&](std::vector<Config> pts, std::array<int, 2> pairing) {
    if (pts.size() < 2) return true;
    const ClosedChain m{scene, validity, pairing};
    before += travel(pts);
    smooth_transfer(m, pts, settings.smoothing_trials, rng, context);
    after += travel(pts);
    PlanSegment seg;
    seg.kind = SegmentKind::Transfer;
    seg.pairing = pairing;
    if (!transfer_waypoints(m, pts, seg.waypoints)) return false;
    plan.segments.push_back(std::move(seg));
    return true;
  };
  if (search.start_transit.waypoints.size() >= 2) add_transit(search.start_transit);
  std::vector<Config> pts;
  std::array<int, 2> pairing = search.path.front().coords.pairing;
  bool ok = true;
  for (const Step& s : search.path) {
    if (s.transit >= 0) {
      ok = ok && add_transfer(pts, pairing);
      TransitPath& t = search.transits[static_cast<std::size_t>(s.transit)];
      (t.kind == SegmentKind::OneArmTransit ? transits_one : transits_two) += 1;
      add_transit(t);
      pts.clear();
      pairing = s.coords.pairing;
    }
    pts.push_back(s.exact);
  }
  pts.push_back(search.goal_pose_config);
  ok = ok && add_transfer(pts, pairing);
  add_transit(search.goal_transit);
  if (context.stop_status() != PlanStatus::Solved) return run.stopped("smoothing");
  plan.stats["smoothing_ms"] = context.elapsed_ms() - t_smooth;
  plan.stats["smoothing_gain"] = before > 0.0 ? 1.0 - after / before : 0.0;
  plan.stats["transits_one_arm"] = static_cast<double>(transits_one);
  plan.stats["transits_two_arm"] = static_cast<double>(transits_two);
  if (!ok) {
    plan.segments.clear();
    return run.finish(PlanStatus::Failed, "planner 3: a smoothed transfer could not be rebuilt");
  }
  return run.certify();
}

}  // namespace dualarm

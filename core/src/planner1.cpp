#include "dualarm/planner1.h"

#include "dualarm/bar_grid.h"
#include "dualarm/check.h"
#include "dualarm/closed_chain.h"
#include "dualarm/detmath.h"
#include "dualarm/kinematics.h"
#include "dualarm/transit.h"
#include "dualarm/validity.h"
#include "dualarm/workspace_potential.h"
#include "planner_run.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <queue>
#include <string>
#include <vector>

namespace dualarm {
namespace {

// Grasp types, as the paper names them: pairing x elbow posture of arm 1 x posture of arm 2. Type t
// has pairing bit t >> 2 (0: arm 1 holds G1, 1: arm 1 holds G2), then arm 1's elbow bit, then arm
// 2's (0: elbow +1, 1: elbow -1): the order of grasp_configurations, so ties go the same way.
constexpr int kTypes = 8;
constexpr double kMaxGridCells = 2.0e8;  // the C_obj grid's cells, a byte each
using TypeMask = std::uint8_t;

int pairing_bit(int type) {
  return type >> 2;
}
int elbow_bit(int type, int arm) {
  return arm == 0 ? (type >> 1) & 1 : type & 1;
}
// The grasp point arm `arm` holds in type `type`.
int held_point(int type, int arm) {
  return arm == 0 ? pairing_bit(type) : 1 - pairing_bit(type);
}
std::array<int, 2> pairing_of(int type) {
  return {held_point(type, 0), held_point(type, 1)};
}
bool has_type(TypeMask mask, int type) {
  return ((mask >> type) & 1) != 0;
}

// A grasp point nearer than this to a base of equal links leaves the shoulder angle undefined.
constexpr double kMinReach = 1e-9;  // m

using detail::number_text;

std::string arm_label(const Scene& scene, int i) {
  const std::string& name = scene.arms[static_cast<std::size_t>(i)].name;
  std::string label = "arm ";
  if (name.empty()) {
    label += std::to_string(i + 1);
  } else {
    label += "'";
    label += name;
    label += "'";
  }
  return label;
}

using detail::pose_text;

// The paper's two assumptions, and the 2-link arms its inverse kinematics needs.
std::optional<std::string> broken_assumption(const Scene& scene) {
  if (scene.arms_layer != ArmsLayer::Above) {
    return std::string(
        "planner 1 needs arms_layer \"above\" (the arms move above the bar's plane); this scene "
        "has \"same\"");
  }
  for (int i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[static_cast<std::size_t>(i)];
    if (arm.joints() != 2) {
      std::string m = "planner 1 needs two 2-link arms; ";
      m += arm_label(scene, i);
      m += " has ";
      m += std::to_string(arm.joints());
      m += " links";
      return m;
    }
  }
  for (int i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[static_cast<std::size_t>(i)];
    for (std::size_t j = 0; j < arm.limits.size(); ++j) {
      if (!arm.limits[j].limited) continue;
      std::string m = "planner 1 needs joints without stops; ";
      m += arm_label(scene, i);
      m += " joint ";
      m += std::to_string(j + 1);
      m += " is limited to [";
      m += number_text(arm.limits[j].lo);
      m += ", ";
      m += number_text(arm.limits[j].hi);
      m += "]";
      return m;
    }
  }
  return std::nullopt;
}

std::string grid_text(const Planner1Settings& s) {
  std::string t = std::to_string(s.grid_x);
  t += "x";
  t += std::to_string(s.grid_y);
  t += "x";
  t += std::to_string(s.grid_theta);
  return t;
}

// A grid the planner cannot hold (docs/api.md, option grid): refused as invalid_scene.
std::optional<std::string> bad_grid(const Planner1Settings& s) {
  const double cells = static_cast<double>(s.grid_x) * s.grid_y * s.grid_theta;
  if (s.grid_x >= 1 && s.grid_y >= 1 && s.grid_theta >= 3 && cells <= kMaxGridCells) return {};
  char count[32];
  std::snprintf(count, sizeof count, "%.0f", cells);
  return "grid " + grid_text(s) + " has " + count +
         " cells; planner 1 needs at least 1x1x3 and at most 2e8 (200000000) cells";
}

// The plan options among the settings are the caller's to keep in range
// (api::check_plan_options); the rest are asserted here.
void assert_settings([[maybe_unused]] const Planner1Settings& s) {
  assert(s.max_bar_expansions >= 1 && s.transit_max_expansions >= 1);
}

// What the grasp-type tests need of the arms, computed once per run.
struct ArmsModel {
  std::array<Vec2, 2> base{};
  std::array<double, 2> l1{};
  std::array<double, 2> l2{};
  std::array<double, 2> inner2{};  // m^2, squared inner radius of the reachable annulus
  std::array<double, 2> outer2{};  // m^2, squared outer radius
  double min_clearance = 0.0;      // m, kept between the arms at a grasp configuration
  double close2 = 0.0;             // m^2, squared largest elbow motion of one step
  double max_chord = 0.0;          // chord on the unit circle of the largest link turn of one step
  double clearance_cap = 0.0;      // m, more than both arms' largest travel in one step
  std::array<Vec2, 2> grasp_local{};  // m, grasp points in the bar frame
  // the validity whose fast path measures the arms' clearance
  const Validity* validity = nullptr;
};

// An upper bound of the angle between two unit vectors a chord c apart: 2 asin(c / 2) <=
// c / sqrt(1 - c^2 / 4), tight for small steps and free of trigonometry.
double turn_bound(double chord) {
  return chord / std::sqrt(1.0 - 0.25 * chord * chord);
}

// step_m: the grid increments dx, dy (m) and dtheta (rad).
ArmsModel make_arms_model(const Scene& scene, const Validity& validity,
                          const Planner1Settings& settings, const std::array<double, 3>& step_m) {
  const double cell_m = std::min(step_m[0], step_m[1]);
  ArmsModel m;
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    m.base[i] = arm.base;
    m.l1[i] = arm.links[0];
    m.l2[i] = arm.links[1];
    const double inner = std::abs(m.l1[i] - m.l2[i]);
    const double outer = m.l1[i] + m.l2[i];
    m.inner2[i] = inner * inner;
    m.outer2[i] = outer * outer;
  }
  m.validity = &validity;
  m.min_clearance = settings.arm_clearance_m;
  const double close = settings.closeness_cells * cell_m;
  m.close2 = close * close;
  m.max_chord = 2.0 * dm::sin(0.5 * std::min(settings.closeness_max_turn_rad, kPi));
  m.grasp_local = scene.object.grasp_points;
  // Largest travel of the arms in one step: the elbow moves at most `close`, the effector at
  // most the grasp point's largest travel in a step or a join (one cell per axis).
  const double grasp_reach = std::max(m.grasp_local[0].norm(), m.grasp_local[1].norm());
  const double grasp_step = step_m[0] + step_m[1] + grasp_reach * step_m[2];
  m.clearance_cap = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    const double chord1 = std::min(m.max_chord, close / m.l1[i]);
    const double chord2 = std::min(m.max_chord, (close + grasp_step) / m.l2[i]);
    m.clearance_cap += m.l1[i] * turn_bound(chord1) + m.l2[i] * turn_bound(chord2);
  }
  m.clearance_cap = std::max(1.01 * m.clearance_cap, m.min_clearance) + 1e-6;
  return m;
}

// The grasp configurations at one bar pose, by elbow points: enough for the type tests, and the
// joint values follow from them (grasp_joints). Computed with +, *, / and sqrt only. The arms'
// clearance of a type is computed when a test first needs it (present_types).
struct GraspSet {
  TypeMask reach = 0;    // types whose grasp points both arms reach
  TypeMask known = 0;    // types whose clearance is computed
  TypeMask present = 0;  // known types whose arms keep apart: grasp configurations of the paper
  std::array<Vec2, 2> grasp{};                                // m, world grasp points G1, G2
  std::array<std::array<bool, 2>, 2> reachable{};             // [arm][grasp point]
  std::array<std::array<std::array<Vec2, 2>, 2>, 2> elbow{};  // m, [arm][grasp point][elbow bit]
  std::array<double, kTypes> clearance{};  // m, between the arms, for present types
};

// The range of the arms' clearances the type tests need.
ClearanceRange clearance_range(const ArmsModel& m) {
  return {m.min_clearance, m.clearance_cap};
}

void compute_grasp_set(const ArmsModel& m, const Vec2& mid, double c, double s, GraspSet& out) {
  for (std::size_t j = 0; j < 2; ++j) {
    const Vec2& g = m.grasp_local[j];
    out.grasp[j] = Vec2{mid.x() + c * g.x() - s * g.y(), mid.y() + s * g.x() + c * g.y()};
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const double l1 = m.l1[i];
    const double l2 = m.l2[i];
    for (std::size_t j = 0; j < 2; ++j) {
      const Vec2 v = out.grasp[j] - m.base[i];
      const double d2 = v.squaredNorm();
      out.reachable[i][j] = d2 >= m.inner2[i] && d2 <= m.outer2[i] && d2 >= kMinReach * kMinReach;
      if (!out.reachable[i][j]) continue;
      // The elbow is on the base-target line at a from the base, and h off it on either side.
      const double d = std::sqrt(d2);
      const double a = (d2 + l1 * l1 - l2 * l2) / (2.0 * d);
      const double h = std::sqrt(std::max(0.0, l1 * l1 - a * a));
      const Vec2 u = v / d;
      const Vec2 n{-u.y(), u.x()};
      // Elbow +1 (q2 >= 0) turns link 2 counterclockwise from link 1: its elbow is right of the
      // line. At a singularity both coincide and both types stay, since both continue from it.
      out.elbow[i][j][0] = m.base[i] + a * u - h * n;
      out.elbow[i][j][1] = m.base[i] + a * u + h * n;
    }
  }
  out.reach = 0;
  out.known = 0;
  out.present = 0;
  for (int t = 0; t < kTypes; ++t) {
    if (out.reachable[0][static_cast<std::size_t>(held_point(t, 0))] &&
        out.reachable[1][static_cast<std::size_t>(held_point(t, 1))]) {
      out.reach = static_cast<TypeMask>(out.reach | (1u << t));
    }
  }
}

// Is type t, which the arms reach, a grasp configuration of the set (the arms apart)?
bool is_present(const ArmsModel& m, GraspSet& set, int t) {
  const TypeMask bit = static_cast<TypeMask>(1u << t);
  if ((set.known & bit) == 0) {
    const std::size_t j0 = static_cast<std::size_t>(held_point(t, 0));
    const std::size_t j1 = static_cast<std::size_t>(held_point(t, 1));
    const Vec2& e0 = set.elbow[0][j0][static_cast<std::size_t>(elbow_bit(t, 0))];
    const Vec2& e1 = set.elbow[1][j1][static_cast<std::size_t>(elbow_bit(t, 1))];
    const double clearance = m.validity->two_link_clearance(
        {e0, e1}, {set.grasp[j0], set.grasp[j1]}, clearance_range(m));
    set.known = static_cast<TypeMask>(set.known | bit);
    if (clearance > m.min_clearance) {
      set.present = static_cast<TypeMask>(set.present | bit);
      set.clearance[static_cast<std::size_t>(t)] = clearance;
    }
  }
  return (set.present & bit) != 0;
}

// The types of `wanted` that are grasp configurations of the set (reached, arms apart).
TypeMask present_types(const ArmsModel& m, GraspSet& set, TypeMask wanted) {
  for (int t = 0; t < kTypes; ++t) {
    if (has_type(static_cast<TypeMask>(wanted & set.reach), t)) is_present(m, set, t);
  }
  return static_cast<TypeMask>(wanted & set.present);
}

void compute_grasp_set(const ArmsModel& m, const Pose& pose, GraspSet& out) {
  double s = 0.0;
  double c = 0.0;
  dm::sincos(pose.theta, s, c);
  compute_grasp_set(m, Vec2{pose.x, pose.y}, c, s, out);
}

// Both arms' link directions at the grasp configuration of type `type`.
TwoLinkDirections directions_of(const ArmsModel& m, const GraspSet& set, int type) {
  TwoLinkDirections d;
  for (std::size_t i = 0; i < 2; ++i) {
    const std::size_t j = static_cast<std::size_t>(held_point(type, static_cast<int>(i)));
    const Vec2& e = set.elbow[i][j][static_cast<std::size_t>(elbow_bit(type, static_cast<int>(i)))];
    d.link1[i] = (e - m.base[i]) / m.l1[i];
    d.link2[i] = (set.grasp[j] - e) / m.l2[i];
  }
  return d;
}

// Halvings of a step's motion when its end clearances alone do not prove it free.
constexpr int kMotionDepth = 3;

// The types among `candidates` present at a and b whose grasp configurations are close (the
// paper: each elbow moves about one translational increment or less; here also each link turns
// at most closeness_max_turn_rad) and whose straight joint motion a -> b is free of collision
// between the arms (the validity's two_link_motion_clear).
TypeMask continuing_types(const ArmsModel& m, GraspSet& a, GraspSet& b, TypeMask candidates) {
  const TypeMask both = static_cast<TypeMask>(a.reach & b.reach & candidates);
  TypeMask out = 0;
  for (int t = 0; t < kTypes; ++t) {
    if (!has_type(both, t)) continue;
    double travel = 0.0;  // m, both arms: a bound on the travel of any point of their links
    bool close = true;
    for (std::size_t i = 0; i < 2 && close; ++i) {
      const std::size_t j = static_cast<std::size_t>(held_point(t, static_cast<int>(i)));
      const std::size_t e = static_cast<std::size_t>(elbow_bit(t, static_cast<int>(i)));
      const Vec2& ea = a.elbow[i][j][e];
      const Vec2& eb = b.elbow[i][j][e];
      const double de2 = (eb - ea).squaredNorm();
      if (de2 > m.close2) {
        close = false;
        break;
      }
      const double chord1 = std::sqrt(de2) / m.l1[i];
      const double chord2 = ((b.grasp[j] - eb) - (a.grasp[j] - ea)).norm() / m.l2[i];
      if (chord1 > m.max_chord || chord2 > m.max_chord) {
        close = false;
        break;
      }
      travel += m.l1[i] * turn_bound(chord1) + m.l2[i] * turn_bound(chord2);
    }
    // clearances are clipped at the cap, which no step's travel reaches
    if (!close || travel >= m.clearance_cap) continue;
    if (!is_present(m, a, t) || !is_present(m, b, t)) continue;
    const std::size_t ti = static_cast<std::size_t>(t);
    const double ca = a.clearance[ti];
    const double cb = b.clearance[ti];
    if (ca + cb > travel ||
        m.validity->two_link_motion_clear(directions_of(m, a, t), ca, directions_of(m, b, t), cb,
                                          travel, kMotionDepth, clearance_range(m))) {
      out = static_cast<TypeMask>(out | (1u << t));
    }
  }
  return out;
}

using ArmJoints = std::array<std::array<double, 2>, 2>;  // rad, per arm {q1, q2}

// Joint values of type t, from its elbow points; each near `reference` modulo 2 pi when given.
ArmJoints grasp_joints(const ArmsModel& m, const GraspSet& set, int type,
                       const ArmJoints* reference) {
  ArmJoints q{};
  for (std::size_t i = 0; i < 2; ++i) {
    const std::size_t j = static_cast<std::size_t>(held_point(type, static_cast<int>(i)));
    const Vec2& e = set.elbow[i][j][static_cast<std::size_t>(elbow_bit(type, static_cast<int>(i)))];
    const Vec2 link1 = e - m.base[i];
    const Vec2 link2 = set.grasp[j] - e;
    const double q1 = dm::atan2(link1.y(), link1.x());
    const double q2 = wrap_angle(dm::atan2(link2.y(), link2.x()) - q1);
    q[i] = {q1, q2};
    if (reference != nullptr) {
      for (std::size_t k = 0; k < 2; ++k) q[i][k] = nearest_equivalent(q[i][k], (*reference)[i][k]);
    }
  }
  return q;
}

ArmJoints joints_of(const Config& c) {
  return {std::array<double, 2>{c.arms[0][0], c.arms[0][1]},
          std::array<double, 2>{c.arms[1][0], c.arms[1][1]}};
}

Config make_config(const ArmJoints& q, const Pose& pose) {
  Config c;
  for (std::size_t i = 0; i < 2; ++i) c.arms[i] = {q[i][0], q[i][1]};
  c.object = pose;
  return c;
}

// The types of `candidates` continuing from exact-pose set a to set b (a join between an off-grid
// pose and a cell, longer than a grid step and not along one axis, so not covered by the grid's
// margin): close as above, and the whole straight motion sampled by the validity seam.
TypeMask joining_types(const ArmsModel& m, const Validity& validity, GraspSet& a, const Pose& pa,
                       GraspSet& b, const Pose& pb, TypeMask candidates) {
  const TypeMask close = continuing_types(m, a, b, candidates);
  TypeMask out = 0;
  for (int t = 0; t < kTypes; ++t) {
    if (!has_type(close, t)) continue;
    const ArmJoints qa = grasp_joints(m, a, t, nullptr);
    const ArmJoints qb = grasp_joints(m, b, t, &qa);
    if (validity.is_motion_free(make_config(qa, pa), make_config(qb, pb))) {
      out = static_cast<TypeMask>(out | (1u << t));
    }
  }
  return out;
}

// U over the bar grid: NF1 of the control points A and B combined by the arbitration function.
struct BarPotential {
  WorkspaceGrid grid{};
  std::vector<std::int32_t> va;
  std::vector<std::int32_t> vb;
  double unreached = 0.0;  // the value standing for kUnreached: explored last, not excluded
  double half_length = 0.0;
  Arbitration rule = Arbitration::MinPlusMax;
  double epsilon = 0.1;
};

double control_value(const BarPotential& p, const std::vector<std::int32_t>& v, const Vec2& at) {
  return nf1_value(p.grid, v, at, p.unreached);
}

double potential_at(const BarPotential& p, const Vec2& mid, double c, double s) {
  const Vec2 half{p.half_length * c, p.half_length * s};
  return arbitrate(p.rule, p.epsilon, control_value(p, p.va, mid - half),
                   control_value(p, p.vb, mid + half));
}

// One accepted cell of the bar search.
struct Node {
  std::int32_t i = 0;
  std::int32_t j = 0;
  std::int32_t k = 0;
  std::int32_t parent = -1;  // node index; -1 for a cell joined to the exact start pose
  TypeMask types = 0;        // the types associated with the cell
};

struct QueueEntry {
  double u = 0.0;
  std::uint64_t order = 0;  // insertion order breaks ties
  std::int32_t node = 0;
};

struct Later {
  bool operator()(const QueueEntry& a, const QueueEntry& b) const {
    if (a.u != b.u) return a.u > b.u;
    return a.order > b.order;
  }
};

// The types with which each reached cell was accepted, by grid index: open addressing with
// linear probing, so a run touches memory in proportion to the cells it reaches, not to the grid
// (fresh pages are costly). Never iterated. Growing rehashes every cell reached (millions at
// 512 x 512 x 720, a few hundred milliseconds), so it polls the context; a stop there leaves the
// table abandoned, every cell seen, and the search stops at its next poll.
class CellTypes {
 public:
  explicit CellTypes(PlanContext& context) : slots_(1u << 12), context_(context) {}

  TypeMask get(std::int64_t cell) const {
    if (abandoned_) return 0xFF;
    for (std::size_t at = slot(cell);; at = (at + 1) & (slots_.size() - 1)) {
      if (slots_[at].cell == cell) return slots_[at].types;
      if (slots_[at].cell == kEmpty) return 0;
    }
  }
  void add(std::int64_t cell, TypeMask types) {
    if (abandoned_) return;
    if (2 * (size_ + 1) > slots_.size() && !grow()) return;
    std::size_t at = slot(cell);
    while (slots_[at].cell != kEmpty && slots_[at].cell != cell) {
      at = (at + 1) & (slots_.size() - 1);
    }
    if (slots_[at].cell == kEmpty) ++size_;
    slots_[at].cell = cell;
    slots_[at].types = static_cast<TypeMask>(slots_[at].types | types);
  }
  std::size_t size() const { return size_; }

 private:
  static constexpr std::int64_t kEmpty = -1;
  struct Slot {
    std::int64_t cell = kEmpty;
    TypeMask types = 0;
  };
  std::size_t slot(std::int64_t cell) const {
    // Fibonacci hashing: the top bits of the product spread neighbouring cells apart
    const std::uint64_t h = static_cast<std::uint64_t>(cell) * 0x9E3779B97F4A7C15ull;
    return static_cast<std::size_t>(h >> 20) & (slots_.size() - 1);
  }
  // False when the context said stop during the rehash.
  bool grow() {
    std::vector<Slot> old(slots_.size() * 2);
    old.swap(slots_);
    size_ = 0;
    for (std::size_t i = 0; i < old.size(); ++i) {
      if ((i & 0xFFFF) == 0xFFFF && !context_.keep_going(0.25, "bar search")) {
        abandoned_ = true;
        return false;
      }
      if (old[i].cell != kEmpty) add(old[i].cell, old[i].types);
    }
    return true;
  }
  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  PlanContext& context_;
  bool abandoned_ = false;
};

// Recently computed grasp sets by cell, direct-mapped: a cell is tested from several neighbours
// and expanded later, and its arms' clearances are the costly part. A slot holds one cell; a
// miss recomputes, so the cache changes no result.
class GraspCache {
 public:
  static constexpr std::size_t kSlots = 2048;
  GraspCache() : cells_(kSlots, -1), sets_(kSlots) {}

  // The slot of `cell`, filled by `compute` on a miss. Valid until the next call.
  template <class Compute>
  GraspSet& get(std::int64_t cell, Compute&& compute) {
    const std::size_t at = slot(cell);
    if (cells_[at] != cell) {
      cells_[at] = cell;
      compute(sets_[at]);
    }
    return sets_[at];
  }
  void put(std::int64_t cell, const GraspSet& set) {
    const std::size_t at = slot(cell);
    cells_[at] = cell;
    sets_[at] = set;
  }

 private:
  static std::size_t slot(std::int64_t cell) {
    const std::uint64_t h = static_cast<std::uint64_t>(cell) * 0x9E3779B97F4A7C15ull;
    return static_cast<std::size_t>(h >> 40) & (kSlots - 1);
  }
  std::vector<std::int64_t> cells_;
  std::vector<GraspSet> sets_;
};

struct CellRef {
  int i = 0;
  int j = 0;
  int k = 0;
};

// The grid cells around an off-grid pose: the corners of its grid box, nearest first (in grid
// steps), ties by cell index.
std::vector<CellRef> surrounding_cells(const BarGrid& g, const Pose& p) {
  const double fx = (p.x - g.origin.x()) / g.dx - 0.5;
  const double fy = (p.y - g.origin.y()) / g.dy - 0.5;
  const double th = p.theta - kTwoPi * std::floor(p.theta / kTwoPi);  // [0, 2 pi]
  const double fk = th / g.dtheta;
  const int i0 = static_cast<int>(std::floor(fx));
  const int j0 = static_cast<int>(std::floor(fy));
  const int k0 = static_cast<int>(std::floor(fk));
  struct Candidate {
    double d2 = 0.0;
    std::int64_t index = 0;
    CellRef c{};
  };
  std::vector<Candidate> found;
  for (int di = 0; di < 2; ++di) {
    for (int dj = 0; dj < 2; ++dj) {
      for (int dk = 0; dk < 2; ++dk) {
        const int i = std::clamp(i0 + di, 0, g.spec.nx - 1);
        const int j = std::clamp(j0 + dj, 0, g.spec.ny - 1);
        const int k = ((k0 + dk) % g.spec.ntheta + g.spec.ntheta) % g.spec.ntheta;
        const double ex = fx - i;
        const double ey = fy - j;
        const double ek = fk - (k0 + dk);
        const Candidate cand{ex * ex + ey * ey + ek * ek, g.index(i, j, k), CellRef{i, j, k}};
        const bool seen = std::any_of(found.begin(), found.end(),
                                      [&](const Candidate& f) { return f.index == cand.index; });
        if (!seen) found.push_back(cand);
      }
    }
  }
  std::sort(found.begin(), found.end(), [](const Candidate& a, const Candidate& b) {
    if (a.d2 != b.d2) return a.d2 < b.d2;
    return a.index < b.index;
  });
  std::vector<CellRef> out;
  out.reserve(found.size());
  for (const Candidate& f : found) out.push_back(f.c);
  return out;
}

// A cell's pose with theta = k dtheta moved by whole turns to be nearest to `theta_ref`.
Pose cell_pose(const BarGrid& g, const CellRef& c, double theta_ref) {
  Pose p = g.pose(c.i, c.j, c.k);
  p.theta = nearest_equivalent(p.theta, theta_ref);
  return p;
}

// Everything the bar search returns.
struct BarPath {
  std::vector<Pose> poses;      // exact start, cells..., exact goal (theta unwrapped)
  std::vector<GraspSet> sets;   // their grasp sets, computed as the search did
  std::vector<TypeMask> joins;  // types continuing start -> first cell and last cell -> goal
  long expanded = 0;
  long accepted = 0;
};

enum class SearchEnd { Found, Exhausted, Bounded, Stopped };

struct Search {
  const Scene& scene;
  const Planner1Settings& settings;
  const BarGrid& grid;
  const BarPotential& potential;
  const ArmsModel& arms;
  const Validity& validity;
  PlanContext& context;
  double fraction_from = 0.0;
  double fraction_to = 1.0;
};

// The paper's bar search: best first on U from the cells joined to the start, a free neighbour
// accepted only when a type associated with the current cell continues to it; accepted cells
// take all their types (or, without regrasps, only those continuing), and the search stops at a
// cell joined to the goal.
SearchEnd search_bar_path(const Search& s, BarPath& out) {
  const BarGrid& g = s.grid;
  const int nx = g.spec.nx;
  const int ny = g.spec.ny;
  const int nt = g.spec.ntheta;
  const Pose& start = s.scene.start.object;
  const Pose& goal = s.scene.goal.object;

  // sin and cos of every grid orientation, and the cell centres
  std::vector<double> cos_k(static_cast<std::size_t>(nt));
  std::vector<double> sin_k(static_cast<std::size_t>(nt));
  for (int k = 0; k < nt; ++k) {
    dm::sincos(k * g.dtheta, sin_k[static_cast<std::size_t>(k)],
               cos_k[static_cast<std::size_t>(k)]);
  }
  auto centre = [&](int i, int j) {
    return Vec2{g.origin.x() + (i + 0.5) * g.dx, g.origin.y() + (j + 0.5) * g.dy};
  };
  auto cell_set = [&](const Node& n, GraspSet& set) {
    compute_grasp_set(s.arms, centre(n.i, n.j), cos_k[static_cast<std::size_t>(n.k)],
                      sin_k[static_cast<std::size_t>(n.k)], set);
  };
  auto cell_u = [&](const Node& n) {
    return potential_at(s.potential, centre(n.i, n.j), cos_k[static_cast<std::size_t>(n.k)],
                        sin_k[static_cast<std::size_t>(n.k)]);
  };

  GraspSet start_set;
  compute_grasp_set(s.arms, start, start_set);
  GraspSet goal_set;
  compute_grasp_set(s.arms, goal, goal_set);

  // With regrasps a cell is accepted once, with all its types; without, once per type, since
  // each type reaching it continues differently.
  CellTypes visited(s.context);
  const bool regrasps = s.settings.allow_regrasps;
  std::vector<std::int64_t> goal_cells;  // the cells that may join the goal
  for (const CellRef& c : surrounding_cells(g, goal)) goal_cells.push_back(g.index(c.i, c.j, c.k));

  std::vector<Node> nodes;
  nodes.reserve(1u << 14);
  std::vector<TypeMask> root_joins;  // per root node, the types joining it to the start
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, Later> open;
  std::uint64_t order = 0;
  std::int32_t goal_node = -1;
  TypeMask goal_join = 0;
  GraspSet current;
  GraspSet next;
  GraspCache cache;

  // Accepts a cell: marks it, queues it, and tells whether it ends the search at the goal.
  auto accept = [&](const Node& n, GraspSet& set) {
    const std::int64_t cell = g.index(n.i, n.j, n.k);
    visited.add(cell, regrasps ? TypeMask{0xFF} : n.types);
    const std::int32_t id = static_cast<std::int32_t>(nodes.size());
    nodes.push_back(n);
    open.push({cell_u(n), order++, id});
    if (std::find(goal_cells.begin(), goal_cells.end(), cell) == goal_cells.end()) return false;
    const Pose pc = g.pose(n.i, n.j, n.k);
    const Pose pg{goal.x, goal.y, nearest_equivalent(goal.theta, pc.theta)};
    const TypeMask join = joining_types(s.arms, s.validity, set, pc, goal_set, pg, n.types);
    if (join == 0) return false;
    goal_node = id;
    goal_join = join;
    return true;
  };

  if (present_types(s.arms, start_set, 0xFF) == 0 || present_types(s.arms, goal_set, 0xFF) == 0) {
    return SearchEnd::Exhausted;
  }

  // roots: the free cells around the start that the start joins
  for (const CellRef& c : surrounding_cells(g, start)) {
    if (!g.is_free(c.i, c.j, c.k)) continue;
    Node n{c.i, c.j, c.k, -1, 0};
    cell_set(n, next);
    const Pose pc = cell_pose(g, c, start.theta);
    const TypeMask join =
        joining_types(s.arms, s.validity, start_set, start, next, pc, start_set.present);
    if (join == 0) continue;
    n.types = regrasps ? next.reach : join;
    root_joins.push_back(join);
    if (accept(n, next)) break;
  }

  const double u_start = open.empty() ? 1.0 : std::max(1.0, open.top().u);
  SearchEnd end = SearchEnd::Exhausted;
  if (goal_node >= 0) end = SearchEnd::Found;
  while (end != SearchEnd::Found && !open.empty()) {
    const QueueEntry top = open.top();
    open.pop();
    const double fraction = std::clamp(1.0 - top.u / u_start, 0.0, 1.0);
    if (!s.context.keep_going(s.fraction_from + (s.fraction_to - s.fraction_from) * fraction,
                              "bar search")) {
      end = SearchEnd::Stopped;
      break;
    }
    if (out.expanded >= s.settings.max_bar_expansions) {
      end = SearchEnd::Bounded;
      break;
    }
    ++out.expanded;
    const Node cur = nodes[static_cast<std::size_t>(top.node)];
    const std::int64_t cur_cell = g.index(cur.i, cur.j, cur.k);
    current = cache.get(cur_cell, [&](GraspSet& set) { cell_set(cur, set); });
    // the 6 neighbours, in a fixed order: +x, -x, +y, -y, +theta, -theta (theta wraps)
    const std::array<std::array<int, 3>, 6> steps{
        {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
    for (const auto& d : steps) {
      const int i = cur.i + d[0];
      const int j = cur.j + d[1];
      if (i < 0 || i >= nx || j < 0 || j >= ny) continue;
      int k = cur.k + d[2];
      if (k < 0) k += nt;
      if (k >= nt) k -= nt;
      const std::int64_t at = g.index(i, j, k);
      if (g.free[static_cast<std::size_t>(at)] == 0) continue;
      const TypeMask seen = visited.get(at);
      if (seen == 0xFF) continue;
      Node n{i, j, k, top.node, 0};
      GraspSet& near = cache.get(at, [&](GraspSet& set) { cell_set(n, set); });
      const TypeMask cont =
          continuing_types(s.arms, current, near, static_cast<TypeMask>(cur.types & ~seen));
      if (cont == 0) continue;
      // with regrasps: all the types the arms reach; presence is settled when tested
      n.types = regrasps ? near.reach : cont;
      if (accept(n, near)) {
        end = SearchEnd::Found;
        break;
      }
    }
    cache.put(cur_cell, current);  // with the clearances its tests computed
  }
  out.accepted = static_cast<long>(visited.size());
  if (end != SearchEnd::Found) return end;

  // the path by parents, from the start
  std::vector<std::int32_t> chain;
  for (std::int32_t id = goal_node; id >= 0; id = nodes[static_cast<std::size_t>(id)].parent) {
    chain.push_back(id);
  }
  std::reverse(chain.begin(), chain.end());
  const std::int32_t root = chain.front();
  out.poses.clear();
  out.sets.clear();
  out.poses.push_back(start);
  out.sets.push_back(start_set);
  double theta = start.theta;
  for (std::int32_t id : chain) {
    const Node& n = nodes[static_cast<std::size_t>(id)];
    const Pose p = cell_pose(g, CellRef{n.i, n.j, n.k}, theta);
    theta = p.theta;
    out.poses.push_back(p);
    cell_set(n, next);
    out.sets.push_back(next);
  }
  out.poses.push_back(Pose{goal.x, goal.y, nearest_equivalent(goal.theta, theta)});
  out.sets.push_back(goal_set);
  out.joins = {root_joins[static_cast<std::size_t>(root)], goal_join};
  return SearchEnd::Found;
}

// One stretch of the bar path held with one grasp type: poses from..to.
struct Run {
  int type = 0;
  int from = 0;
  int to = 0;
};

// The paper's post-processing: from the first configuration, the type with the longest run of
// continuation (ties: lowest type); at its end, the longest run among the types continuing from
// there, and so on. Greedy farthest reach, which minimises the number of regrasps.
std::vector<Run> runs_to_ends(const std::vector<TypeMask>& continues) {
  const int steps = static_cast<int>(continues.size());
  // reach[i][t]: how many steps from pose i type t continues
  std::vector<std::array<int, kTypes>> reach(static_cast<std::size_t>(steps) + 1);
  reach[static_cast<std::size_t>(steps)].fill(0);
  for (int i = steps - 1; i >= 0; --i) {
    for (int t = 0; t < kTypes; ++t) {
      const std::size_t ii = static_cast<std::size_t>(i);
      const std::size_t ti = static_cast<std::size_t>(t);
      reach[ii][ti] = has_type(continues[ii], t) ? 1 + reach[ii + 1][ti] : 0;
    }
  }
  std::vector<Run> runs;
  int at = 0;
  while (at < steps) {
    int best = -1;
    int best_len = 0;
    for (int t = 0; t < kTypes; ++t) {
      const int len = reach[static_cast<std::size_t>(at)][static_cast<std::size_t>(t)];
      if (len > best_len) {
        best = t;
        best_len = len;
      }
    }
    if (best < 0) return {};  // a step no type continues: not a path of the search
    runs.push_back({best, at, at + best_len});
    at += best_len;
  }
  return runs;
}

// How far apart the grasp configurations of types a and b of a set are: the sum over the links of
// the chords their directions move on the unit circle (about the joint travel, in rad).
double types_apart(const ArmsModel& m, const GraspSet& set, int a, int b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    const int arm = static_cast<int>(i);
    const std::size_t ja = static_cast<std::size_t>(held_point(a, arm));
    const std::size_t jb = static_cast<std::size_t>(held_point(b, arm));
    const Vec2& ea = set.elbow[i][ja][static_cast<std::size_t>(elbow_bit(a, arm))];
    const Vec2& eb = set.elbow[i][jb][static_cast<std::size_t>(elbow_bit(b, arm))];
    sum +=
        (eb - ea).norm() / m.l1[i] + ((set.grasp[jb] - eb) - (set.grasp[ja] - ea)).norm() / m.l2[i];
  }
  return sum;
}

// A change of grasp at path pose `pose` from type `from` to type `to`; -1 stands for the scene's
// start arms (as `from`, at pose 0) and for its goal arms (as `to`, at the last pose).
struct Switch {
  int pose = 0;
  int from = -1;
  int to = -1;
  bool operator==(const Switch&) const = default;
};

// The same fewest regrasps, each placed where its transit is easy: a regrasp from type a to b at
// a pose costs (1 + how far apart they are) / (the smaller of their clearances), and dynamic
// programming over (step, type) minimises (regrasps, total cost). Long, narrow transits are the
// slow ones to search. `forbidden` switches (transits found impossible) are never chosen.
std::vector<Run> runs_with_room(const ArmsModel& m, const std::vector<TypeMask>& continues,
                                const std::vector<GraspSet>& sets,
                                const std::vector<Switch>& forbidden) {
  const std::size_t steps = continues.size();
  auto allowed = [&](int pose, int from, int to) {
    return std::find(forbidden.begin(), forbidden.end(), Switch{pose, from, to}) == forbidden.end();
  };
  struct Cost {
    int regrasps = 0;
    double narrowness = 0.0;  // summed over the regrasps
    int previous = -1;        // the type on the step before, -1 for the first step
    bool reached = false;
  };
  auto better = [](const Cost& a, const Cost& b) {
    if (!b.reached) return a.reached;
    if (!a.reached) return false;
    if (a.regrasps != b.regrasps) return a.regrasps < b.regrasps;
    return a.narrowness < b.narrowness;
  };
  // best[i][t]: steps 0..i, with step i held by type t
  std::vector<std::array<Cost, kTypes>> best(steps);
  for (int t = 0; t < kTypes; ++t) {
    if (has_type(continues[0], t) && allowed(0, -1, t)) {
      best[0][static_cast<std::size_t>(t)] = {0, 0.0, -1, true};
    }
  }
  for (std::size_t i = 1; i < steps; ++i) {
    const GraspSet& at = sets[i];  // the pose between steps i-1 and i
    for (int t = 0; t < kTypes; ++t) {
      if (!has_type(continues[i], t)) continue;
      const std::size_t ti = static_cast<std::size_t>(t);
      Cost& cell = best[i][ti];
      // keeping the type first, so that a tie keeps it; then the others in type order
      if (best[i - 1][ti].reached)
        cell = {best[i - 1][ti].regrasps, best[i - 1][ti].narrowness, t, true};
      for (int u = 0; u < kTypes; ++u) {
        const std::size_t ui = static_cast<std::size_t>(u);
        if (u == t || !best[i - 1][ui].reached || !allowed(static_cast<int>(i), u, t)) continue;
        const double room = std::max(std::min(at.clearance[ti], at.clearance[ui]), 1e-3);
        const double cost = (1.0 + types_apart(m, at, u, t)) / room;
        const Cost c{best[i - 1][ui].regrasps + 1, best[i - 1][ui].narrowness + cost, u, true};
        if (better(c, cell)) cell = c;
      }
    }
  }
  int type = -1;
  for (int t = 0; t < kTypes; ++t) {
    const Cost& c = best[steps - 1][static_cast<std::size_t>(t)];
    if (!allowed(static_cast<int>(steps), t, -1)) continue;
    if (c.reached && (type < 0 || better(c, best[steps - 1][static_cast<std::size_t>(type)]))) {
      type = t;
    }
  }
  if (type < 0) return {};
  // back from the last step, one run per stretch of one type
  std::vector<Run> runs;
  int end = static_cast<int>(steps);
  for (int i = static_cast<int>(steps) - 1; i >= 0; --i) {
    const int previous = best[static_cast<std::size_t>(i)][static_cast<std::size_t>(type)].previous;
    if (previous != type) {
      runs.push_back({type, i, end});
      end = i;
      type = previous;
    }
  }
  std::reverse(runs.begin(), runs.end());
  return runs;
}

// The closed chain of a grasp type along the bar path: its halfway configurations from the
// type's elbow points (grasp_joints), as the grid's are. Its motions are not tested: the grid's
// steps are proven free by the arms' clearance (motion_clear), the arms above cannot touch the
// bar (so nothing is drawn back), and the checker certifies the plan.
ClosedChain transfer_chain(const Scene& scene, const ArmsModel& m, const Validity& validity,
                           int type) {
  ClosedChainSettings settings;
  settings.halfway = ChainHalfway::Custom;
  // a quarter of the gripper length, leaving room for the checker's own sampling between
  settings.closure_fraction = 0.25;
  settings.max_densify_depth = 8;  // at most 2^8 pieces per grid step
  settings.check_motions = false;
  settings.refuse_open = false;
  settings.draw_back = false;
  auto solve = [&m, type](const Config& a, const Config& b, Config& mid) {
    const Pose pose = halfway_pose(a, b);
    GraspSet set;
    compute_grasp_set(m, pose, set);
    const std::size_t j0 = static_cast<std::size_t>(held_point(type, 0));
    const std::size_t j1 = static_cast<std::size_t>(held_point(type, 1));
    if (!set.reachable[0][j0] || !set.reachable[1][j1]) return false;
    const ArmJoints qa = joints_of(a);
    mid = make_config(grasp_joints(m, set, type, &qa), pose);
    return true;
  };
  return {scene, validity, pairing_of(type), settings, solve};
}

// What building the segments along the runs found.
struct Assembly {
  bool ok = false;
  Switch failed{};      // the change of grasp whose transit was not found
  std::string failure;  // why, for a person
  long expansions = 0;  // transit nodes expanded
};

// The plan's segments: a two-arm transit from the start arms to the first run's grasp, a
// transfer along each run with transits between them (one arm when only its elbow changes), and
// a last transit to the goal arms. Each segment starts where the one before ended.
Assembly assemble(const Scene& scene, const ArmsModel& arms, const Validity& validity,
                  const std::vector<Pose>& poses, const std::vector<GraspSet>& sets,
                  const std::vector<Run>& runs, const Planner1Settings& settings,
                  PlanContext& context, std::vector<PlanSegment>& segments) {
  Assembly result;
  TransitSettings transit = detail::transit_settings(
      settings.transit_step_rad, settings.transit_max_expansions, settings.transit_shortcuts);
  Config arms_now = scene.start;  // where the arms are, joint values as reached

  // Moves the arms from arms_now to `to` (bar fixed), appending a transit segment.
  auto add_transit = [&](Config to, std::array<bool, 2> moving, int held_type, const Switch& what,
                         const char* purpose) {
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t k = 0; k < 2; ++k) {
        to.arms[i][k] = moving[i] ? nearest_equivalent(to.arms[i][k], arms_now.arms[i][k])
                                  : arms_now.arms[i][k];
      }
    }
    to.object = arms_now.object;
    if (detail::same_joints(arms_now, to)) return true;
    transit.moving = moving;
    const TransitResult r = plan_transit(validity, arms_now, to, transit, context);
    result.expansions += r.expanded;
    if (!r.found) {
      result.failed = what;
      result.failure = "no transit path of the arms ";
      result.failure += purpose;
      result.failure += " at bar pose ";
      result.failure += pose_text(to.object);
      result.failure += " after ";
      result.failure += std::to_string(r.expanded);
      result.failure += " expansions";
      return false;
    }
    PlanSegment seg;
    seg.kind = moving[0] && moving[1] ? SegmentKind::TwoArmTransit : SegmentKind::OneArmTransit;
    if (seg.kind == SegmentKind::OneArmTransit) {
      seg.arm = moving[0] ? 0 : 1;
      seg.pairing = pairing_of(held_type);
    }
    seg.waypoints = r.waypoints;
    seg.waypoints.front() = arms_now;
    arms_now = seg.waypoints.back();
    segments.push_back(std::move(seg));
    return true;
  };

  int previous_type = -1;
  for (const Run& run : runs) {
    const std::size_t from = static_cast<std::size_t>(run.from);
    const ArmJoints here = joints_of(arms_now);
    const Config grasp = make_config(grasp_joints(arms, sets[from], run.type, &here), poses[from]);
    std::array<bool, 2> moving{true, true};
    if (previous_type >= 0 && pairing_bit(previous_type) == pairing_bit(run.type)) {
      for (int i = 0; i < 2; ++i) {
        moving[static_cast<std::size_t>(i)] = elbow_bit(previous_type, i) != elbow_bit(run.type, i);
      }
    }
    const bool one_arm = moving[0] != moving[1];
    const Switch what{run.from, previous_type, run.type};
    if (!add_transit(grasp, one_arm ? moving : std::array<bool, 2>{true, true}, run.type, what,
                     previous_type < 0 ? "to the first grasp" : "for a regrasp")) {
      return result;
    }
    // the transfer, joints unwrapped along it
    PlanSegment seg;
    seg.kind = SegmentKind::Transfer;
    seg.pairing = pairing_of(run.type);
    seg.waypoints.push_back(arms_now);
    const ClosedChain chain = transfer_chain(scene, arms, validity, run.type);
    for (int i = run.from + 1; i <= run.to; ++i) {
      const ArmJoints ref = joints_of(seg.waypoints.back());
      const std::size_t ii = static_cast<std::size_t>(i);
      const Config c = make_config(grasp_joints(arms, sets[ii], run.type, &ref), poses[ii]);
      chain.append(c, seg.waypoints);  // never refused: refuse_open and check_motions are off
    }
    arms_now = seg.waypoints.back();
    segments.push_back(std::move(seg));
    previous_type = run.type;
  }
  const Switch last{runs.back().to, previous_type, -1};
  result.ok = add_transit(scene.goal, {true, true}, 0, last, "to the goal configuration");
  return result;
}

}  // namespace

Plan plan_planner1(const Scene& scene, const Planner1Settings& settings, PlanContext& context) {
  detail::PlanRun run(scene, "planner1", context);
  Plan& plan = run.plan();

  if (const auto why = broken_assumption(scene)) return run.finish(PlanStatus::InvalidScene, *why);
  if (const auto why = bad_grid(settings)) return run.finish(PlanStatus::InvalidScene, *why);
  assert_settings(settings);
  if (!context.keep_going(0.0, "grid")) return run.stopped("grid");

  // A bar that ends where it starts needs no grasp: one transit takes the arms to their goal.
  {
    const Validity validity(scene, {}, kPlannerProof);
    switch (run.transit_arms_only(
        validity,
        detail::transit_settings(settings.transit_step_rad, settings.transit_max_expansions,
                                 settings.transit_shortcuts))) {
      case detail::PlanRun::ArmsOnly::Found:
        return run.certify();
      case detail::PlanRun::ArmsOnly::NotFound:
        return run.finish(PlanStatus::Failed,
                          "no transit path of the arms to the goal configuration");
      case detail::PlanRun::ArmsOnly::Stopped:
        return run.stopped("transit search");
      case detail::PlanRun::ArmsOnly::NotApplicable:
        break;
    }
  }

  // C_obj grid, its margin making every step between adjacent free cells free
  const Vec2 size = scene.workspace.hi - scene.workspace.lo;
  const double dx = size.x() / settings.grid_x;
  const double dy = size.y() / settings.grid_y;
  const double dtheta = kTwoPi / settings.grid_theta;
  BarGridSpec spec;
  spec.nx = settings.grid_x;
  spec.ny = settings.grid_y;
  spec.ntheta = settings.grid_theta;
  // the bar's segment points are at most L/2 from its midpoint; the radius rides on the capsule
  spec.margin_m = settings.bar_margin_m >= 0.0
                      ? settings.bar_margin_m
                      : 0.5 * std::max({dx, dy, 0.5 * scene.object.length * dtheta});
  const double t_grid = context.elapsed_ms();
  const BarGrid grid = build_bar_grid(scene, spec, [&] { return context.keep_going(0.0, "grid"); });
  plan.stats["grid_ms"] = context.elapsed_ms() - t_grid;
  if (grid.stopped) return run.stopped("grid construction");
  if (!context.keep_going(0.2, "potential")) return run.stopped("grid construction");

  // NF1 of the control points A and B towards their goal positions
  const double t_pot = context.elapsed_ms();
  BarPotential potential;
  potential.grid = make_workspace_grid(scene, settings.grid_x, settings.grid_y);
  {
    const std::vector<std::uint8_t> free =
        point_free_bitmap(scene, potential.grid, scene.object.radius,
                          [&] { return context.keep_going(0.2, "potential"); });
    if (free.empty()) return run.stopped("potential");
    const Segment goal_ends = bar_segment(scene.object, scene.goal.object);
    potential.va = nf1(potential.grid, free, goal_ends.a);
    potential.vb = nf1(potential.grid, free, goal_ends.b);
  }
  potential.unreached = static_cast<double>(settings.grid_x) * settings.grid_y + 1.0;
  potential.half_length = 0.5 * scene.object.length;
  potential.rule = settings.arbitration;
  potential.epsilon = settings.arbitration_epsilon;
  plan.stats["potential_ms"] = context.elapsed_ms() - t_pot;

  // bar path
  const double t_bar = context.elapsed_ms();
  const Validity validity(scene, {}, kPlannerProof);
  const ArmsModel arms = make_arms_model(scene, validity, settings, {dx, dy, dtheta});
  const Search search{scene, settings, grid, potential, arms, validity, context, 0.25, 0.8};
  BarPath path;
  const SearchEnd end = search_bar_path(search, path);
  plan.stats["bar_search_ms"] = context.elapsed_ms() - t_bar;
  plan.stats["cells_expanded"] = static_cast<double>(path.expanded);
  if (end == SearchEnd::Stopped) return run.stopped("bar search");
  if (end != SearchEnd::Found) {
    GraspSet set;
    compute_grasp_set(arms, scene.start.object, set);
    if (present_types(arms, set, 0xFF) == 0) {
      return run.finish(
          PlanStatus::Failed,
          "the arms cannot grasp the bar at its start pose without touching each other");
    }
    compute_grasp_set(arms, scene.goal.object, set);
    if (present_types(arms, set, 0xFF) == 0) {
      return run.finish(
          PlanStatus::Failed,
          "the arms cannot grasp the bar at its goal pose without touching each other");
    }
    std::string m = "no bar path at ";
    m += grid_text(settings);
    if (end == SearchEnd::Bounded) {
      m += ": the search stopped at max_bar_expansions (";
      m += std::to_string(settings.max_bar_expansions);
      m += ") without reaching the goal";
    } else if (path.accepted == 0) {
      m += ": no free grid cell next to the start pose ";
      m += pose_text(scene.start.object);
      m += " keeps a grasp of the arms";
    } else {
      m += ": the search reached ";
      m += std::to_string(path.accepted);
      m += " of ";
      m += std::to_string(std::count(grid.free.begin(), grid.free.end(), 1));
      m += " free cells without reaching the goal";
    }
    return run.finish(PlanStatus::Failed, m);
  }
  plan.stats["bar_path_cells"] = static_cast<double>(path.poses.size() - 2);

  // grasp sets along the path and the types continuing over each step
  const std::size_t n = path.poses.size();
  std::vector<GraspSet>& sets = path.sets;
  for (GraspSet& set : sets) present_types(arms, set, 0xFF);
  std::vector<TypeMask> continues(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (i == 0) {
      continues[i] = path.joins[0];
    } else if (i + 2 == n) {
      continues[i] = path.joins[1];
    } else {
      continues[i] = continuing_types(arms, sets[i], sets[i + 1], 0xFF);
    }
  }
  // transfers along the runs, transits between them; a transit not found rules its regrasp out
  const double t_transit = context.elapsed_ms();
  long transit_expansions = 0;
  std::vector<Switch> forbidden;
  Assembly built;
  int tried = 0;  // placements of the grasps assembled
  for (int attempt = 0;; ++attempt) {
    const std::vector<Run> runs =
        forbidden.empty() && settings.regrasp_placement == RegraspPlacement::RunEnds
            ? runs_to_ends(continues)
            : runs_with_room(arms, continues, sets, forbidden);
    if (runs.empty()) {
      if (forbidden.empty()) {
        return run.finish(PlanStatus::Failed,
                          "internal: the bar path has a step no type continues");
      }
      break;  // no other placement: the last failure stands
    }
    plan.segments.clear();
    ++tried;
    built =
        assemble(scene, arms, validity, path.poses, sets, runs, settings, context, plan.segments);
    transit_expansions += built.expansions;
    if (built.ok || context.stop_status() != PlanStatus::Solved ||
        attempt >= settings.transit_retries) {
      break;
    }
    forbidden.push_back(built.failed);
  }
  plan.stats["transit_ms"] = context.elapsed_ms() - t_transit;
  plan.stats["transit_expansions"] = static_cast<double>(transit_expansions);
  plan.stats["grasp_placements"] = tried;
  if (context.stop_status() != PlanStatus::Solved) return run.stopped("transit search");
  if (!built.ok) {
    std::string m = built.failure;
    if (tried > 1) {
      m += " (";
      m += std::to_string(tried);
      m += " placements of the grasps tried)";
    }
    return run.finish(PlanStatus::Failed, m);
  }

  return run.certify();
}

}  // namespace dualarm

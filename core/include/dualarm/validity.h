#pragma once
/// The one validity seam of the planners and the path checker, and their only door to the
/// collision model: is this configuration free, which pair collides first, is this straight
/// motion free over its whole length, how far apart are the arms.

#include "dualarm/collision.h"
#include "dualarm/scene.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <functional>
#include <limits>

namespace dualarm {

struct SamplingSettings {
  double joint_step_rad = 0.5 * kPi / 180.0;  // spec: at least every 0.5 degrees of any joint
  double travel_step_fraction = 0.001;        // and every 0.1 % of the workspace diagonal
};

/// Number of equal steps that sample the straight motion a -> b at the spec's density: a sound
/// upper bound on the travel of any point of any body, divided by the allowed step.
/// At least 1; saturates at kMaxMotionSteps.
long motion_steps(const Scene& scene, const Config& a, const Config& b,
                  const SamplingSettings& sampling = {});
/// The same count before it is made a long: not bounded, for callers that refuse a motion too
/// long to sample (the path checker).
double motion_steps_unbounded(const Scene& scene, const Config& a, const Config& b,
                              const SamplingSettings& sampling = {});

/// A quarter of the largest long (about 2^61, or 2^29 where long has 32 bits, as in wasm), so
/// that sampling loops over the steps cannot overflow.
constexpr long kMaxMotionSteps = std::numeric_limits<long>::max() / 4;

/// How the proof of a straight motion ended.
enum class MotionVerdict {
  Free,       // proven free over the whole motion, not only at samples
  Collides,   // a configuration of the motion collides (MotionProof::t, pair)
  NotProven,  // neither: a stretch stayed unproven within the proof's bounds
  Stopped,    // the caller's keep_going said stop
};

/// The bounds of a motion's proof. What is not proven within them is refused, never accepted.
struct ProofSettings {
  // m: a stretch still unproven when its bodies travel less than this over it is refused (ten
  // times below the contact epsilon: only a graze of it ends there)
  double min_travel_m = 1e-10;
  // configurations whose clearances one motion's proof may compute; a motion that needs more
  // is refused (a planner takes it as blocked)
  long max_evaluations = 1L << 20;
  // m, clearance beyond the contact epsilon that a proven motion keeps all along: 0 for the path
  // checker; the planners keep a little (kPlannerProof), so that a plan stays valid when it is
  // resampled or re-interpolated with other rounding. A configuration of the motion with less,
  // but free, makes the verdict NotProven.
  double margin_m = 0.0;
};

/// The planners' proof: 1e-7 m of clearance, a hundred contact epsilons.
inline constexpr ProofSettings kPlannerProof{1e-10, 1L << 20, 1e-7};

/// The outcome of Validity::prove_motion.
struct MotionProof {
  MotionVerdict verdict = MotionVerdict::Free;
  double t = 0.0;            // Collides: where; NotProven: the unproven stretch's start
  double t_end = 0.0;        // NotProven: the stretch's end
  CollisionResult pair{};    // Collides: the colliding pair
  int group = -1;            // NotProven: the clearance left unproven (kClearanceNames)
  double clearance_m = 0.0;  // NotProven: its least value at the stretch's two ends
  long evaluations = 0;      // configurations whose clearances were computed
};

/// The clearances a proof bounds, as MotionProof::group numbers them.
inline constexpr std::array<const char*, 4> kClearanceNames{
    "the first arm against the wall, the obstacles and the bar",
    "the second arm against the wall, the obstacles and the bar", "the two arms",
    "the bar against the wall and the obstacles"};

/// What a search with the bar fixed (a transit) learns of a configuration of the arms.
struct ArmsProbe {
  bool free = false;       // is_free's verdict, given that the bar's pose is free
  double clearance = 0.0;  // m, arms above: their links' distance less their radii and epsilon
};

/// Two 2-link arms by the directions of their links (unit vectors, absolute): the form in which
/// Planner 1 moves them.
struct TwoLinkDirections {
  std::array<Vec2, 2> link1{};
  std::array<Vec2, 2> link2{};
};

/// The range of the arms' fast clearance: at or below floor_m the arms count as touching (the
/// answer is floor_m), and no answer exceeds cap_m (pairs of links farther apart are culled).
struct ClearanceRange {
  double floor_m = 0.0;  // m
  double cap_m = 0.0;    // m
};

/// Configuration validity: collision model of the scene plus joint limits.
struct Validity {
  explicit Validity(const Scene& scene, SamplingSettings sampling = {}, ProofSettings proof = {});

  bool is_free(const Config& c) const;
  /// Whether the straight motion a -> b is free over its whole length, ends included: within the
  /// joint limits (the ends are, so every point between is) and proven free of collision by
  /// prove_motion. Nothing is allocated.
  bool is_motion_free(const Config& a, const Config& b) const;
  /// The same for callers that have just tested the two ends (their clearances are computed again,
  /// but not their joint limits' verdict on the whole).
  bool is_interior_free(const Config& a, const Config& b) const;

  /// The collision proof of the straight motion a -> b, ends included, by conservative
  /// advancement: each clearance of a configuration (each arm's to the wall, the obstacles and the
  /// bar, the arms' to each other, a moving bar's to the wall and the obstacles; all less the
  /// contact epsilon) falls at most by the travel of the bodies it involves, so a stretch whose
  /// end clearances add up to more than that travel is free; any other stretch is split at its
  /// middle, whose configuration is tested exactly when a clearance there is not positive. A
  /// stretch left unproven below ProofSettings::min_travel_m, or past max_evaluations, makes the
  /// verdict NotProven. Deterministic (dyadic t, a fixed order). `keep_going`, when given, is
  /// asked every 256 evaluations. Joint limits are not tested here.
  MotionProof prove_motion(const Config& a, const Config& b,
                           const std::function<bool()>* keep_going = nullptr) const;

  /// is_free for a configuration whose bar pose is known free (the bar's own pairs are skipped):
  /// with the arms above, only the arms can meet, so their clearance decides; it is returned for
  /// proves_motion_free. Never free where is_free is not.
  ArmsProbe probe_arms(const Config& c) const;
  /// True when the straight motion a -> b between free ends, arms above and the bar fixed, is free
  /// because the clearances of its ends add up to more than the arms' travel (their distance falls
  /// at most by that travel); false means not proven. A motion proven here passes prove_motion.
  bool proves_motion_free(const Config& a, double clearance_a, const Config& b,
                          double clearance_b) const;

  /// The first colliding pair of `c` in check_collision's order, or free; joint limits are not
  /// tested (is_free is this and within_joint_limits).
  CollisionResult first_collision(const Config& c) const;
  /// The same with the arms' joint points computed.
  CollisionResult first_collision(const std::array<ArmPoints, 2>& arms, const Pose& object) const;
  /// Whether the arms at `arms` are free with the bar on `bar_axis`, for callers that test many
  /// arms at one bar pose: the bar's own pairs are taken as free (is_bar_free said so), and arm
  /// 1's with the wall and the obstacles too when `arm1_known_clear` (is_arm_clear_of_scene).
  bool are_arms_free(const std::array<ArmPoints, 2>& arms, const Segment& bar_axis,
                     bool arm1_known_clear) const;

  /// Whether the bar at `object`, its radius grown by `margin_m`, is clear of the wall and the
  /// obstacles: its own pairs of is_free (margin 0), which no arm changes.
  bool is_bar_free(const Pose& object, double margin_m = 0.0) const;
  /// The same with the bar's segment given.
  bool is_bar_free(const Segment& bar_axis) const;
  /// Whether arm `arm`'s links at `points` are clear of the wall and the obstacles (layer "same").
  bool is_arm_clear_of_scene(int arm, const ArmPoints& points) const;
  /// Whether arm `arm`'s links at `points` are clear of the bar on `bar_axis` (layer "same", the
  /// gripping tip exempt).
  bool is_arm_clear_of_bar(int arm, const ArmPoints& points, const Segment& bar_axis) const;
  /// Whether the two arms' links are clear of each other. With the bar's pairs and each arm's
  /// pairs with the scene and the bar, they are all the pairs of is_free in layer "same".
  bool are_arms_clear_of_each_other(const std::array<ArmPoints, 2>& arms) const;

  /// The fast path for two 2-link arms above the bar (Planner 1's grasp types): m, the distance
  /// between the arms' links, their bases to `elbow` to `effector`, less the arms' radii, within
  /// `range`. Where it exceeds kContactEpsilon the arms are apart for first_collision too (the
  /// test agrees with it on many configurations); it differs from probe_arms's clearance by the
  /// contact epsilon and rounding, and computes no square root below the floor.
  double two_link_clearance(const std::array<Vec2, 2>& elbow, const std::array<Vec2, 2>& effector,
                            const ClearanceRange& range) const;
  /// The same with the arms' links given by their directions.
  double two_link_clearance(const TwoLinkDirections& d, const ClearanceRange& range) const;
  /// Whether the straight joint motion a -> b of two 2-link arms (fixed bar, arms above), of
  /// clearances ca and cb (two_link_clearance) and along which the arms' link points travel at
  /// most `travel_m` (summed over the arms), keeps the arms apart: in the first part t of it every
  /// point travels at most t * travel_m, so it does when ca + cb > travel_m; otherwise its two
  /// halves are tested the same way from the clearance halfway (each link's direction there is
  /// the bisector of its ends'), `depth` times. A motion with a clearance at or below the floor
  /// is not proven.
  bool two_link_motion_clear(const TwoLinkDirections& a, double ca, const TwoLinkDirections& b,
                             double cb, double travel_m, int depth,
                             const ClearanceRange& range) const;

  const Scene* scene;
  SamplingSettings sampling;
  ProofSettings proof;

 private:
  // What two_link_clearance needs of the arms, when both have two links.
  struct TwoLinkArms {
    std::array<Vec2, 2> base{};
    std::array<double, 2> l1{};        // m
    std::array<double, 2> l2{};        // m
    std::array<double, 2> inv_l1sq{};  // 1/m^2
    std::array<double, 2> inv_l2sq{};  // 1/m^2
    double radii = 0.0;                // m, sum of the two arms' radii
  };

  CollisionModel model_;
  TwoLinkArms two_link_{};
};

// The two-link fast path is defined here so that the planners' hot loops can inline it.
namespace detail {

inline double cross2(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

struct LinkSegment {
  Vec2 a{};
  Vec2 d{};
  double inv_len2 = 0.0;  // 1/m^2
};

inline double point_link_sq(const Vec2& p, const LinkSegment& s) {
  const Vec2 ap = p - s.a;
  const double t = std::clamp(ap.dot(s.d) * s.inv_len2, 0.0, 1.0);
  return (ap - t * s.d).squaredNorm();
}

// Squared distance of two closed segments: 0 when they cross, else the nearest end point.
inline double links_sq(const LinkSegment& s, const LinkSegment& t) {
  const Vec2 s1 = s.a + s.d;
  const Vec2 t1 = t.a + t.d;
  const double o1 = cross2(s.d, t.a - s.a);
  const double o2 = cross2(s.d, t1 - s.a);
  const double o3 = cross2(t.d, s.a - t.a);
  const double o4 = cross2(t.d, s1 - t.a);
  if (((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0)) &&
      ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0))) {
    return 0.0;
  }
  return std::min(std::min(point_link_sq(s.a, t), point_link_sq(s1, t)),
                  std::min(point_link_sq(t.a, s), point_link_sq(t1, s)));
}

// Squared gap between the boxes of two segments: a lower bound of their squared distance.
inline double box_gap_sq(const LinkSegment& s, const LinkSegment& t) {
  const Vec2 s1 = s.a + s.d;
  const Vec2 t1 = t.a + t.d;
  const double gx = std::max({0.0, std::min(t.a.x(), t1.x()) - std::max(s.a.x(), s1.x()),
                              std::min(s.a.x(), s1.x()) - std::max(t.a.x(), t1.x())});
  const double gy = std::max({0.0, std::min(t.a.y(), t1.y()) - std::max(s.a.y(), s1.y()),
                              std::min(s.a.y(), s1.y()) - std::max(t.a.y(), t1.y())});
  return gx * gx + gy * gy;
}

}  // namespace detail

inline double Validity::two_link_clearance(const std::array<Vec2, 2>& elbow,
                                           const std::array<Vec2, 2>& effector,
                                           const ClearanceRange& range) const {
  assert(scene->arms[0].links.size() == 2 && scene->arms[1].links.size() == 2);
  const TwoLinkArms& m = two_link_;
  const std::array<detail::LinkSegment, 2> arm0{
      detail::LinkSegment{m.base[0], elbow[0] - m.base[0], m.inv_l1sq[0]},
      detail::LinkSegment{elbow[0], effector[0] - elbow[0], m.inv_l2sq[0]}};
  const std::array<detail::LinkSegment, 2> arm1{
      detail::LinkSegment{m.base[1], elbow[1] - m.base[1], m.inv_l1sq[1]},
      detail::LinkSegment{elbow[1], effector[1] - elbow[1], m.inv_l2sq[1]}};
  const double limit = range.cap_m + m.radii;
  const double touch = std::max(0.0, range.floor_m + m.radii);
  double best2 = limit * limit;
  for (const detail::LinkSegment& s : arm0) {
    for (const detail::LinkSegment& t : arm1) {
      if (detail::box_gap_sq(s, t) >= best2) continue;
      best2 = std::min(best2, detail::links_sq(s, t));
      if (best2 <= touch * touch) return range.floor_m;
    }
  }
  return std::min(std::sqrt(best2) - m.radii, range.cap_m);
}

}  // namespace dualarm

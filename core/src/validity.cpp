#include "dualarm/validity.h"

#include "dualarm/kinematics.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>
#include <span>

namespace dualarm {
namespace {

// Joint values and joint points of both arms and the bar pose at one sample, on the stack.
struct Sample {
  std::array<std::array<double, kMaxLinks>, 2> q{};
  std::array<ArmPoints, 2> points{};
  Pose object{};
};

// The configuration at t of the straight motion a -> b, computed exactly as the path checker
// interpolates (std::lerp per value), with its joint points.
void take_sample(const Validity& v, const Config& a, const Config& b, double t, Sample& s) {
  const Scene& scene = *v.scene;
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    const std::size_t n = arm.links.size();
    for (std::size_t j = 0; j < n; ++j) s.q[i][j] = std::lerp(a.arms[i][j], b.arms[i][j], t);
    forward_kinematics(arm, std::span<const double>(s.q[i].data(), n), s.points[i]);
  }
  s.object.x = std::lerp(a.object.x, b.object.x, t);
  s.object.y = std::lerp(a.object.y, b.object.y, t);
  s.object.theta = std::lerp(a.object.theta, b.object.theta, t);
}

// m, a proof's slack for the rounding of its distances (a few ulps of coordinates up to the
// workspace's 1000 m), far below the contact epsilon
constexpr double kRoundingSlack = 1e-11;

// Bound on the travel of any point of an arm from joint values a to b, as in motion_steps.
double arm_travel(const Arm& arm, const std::vector<double>& a, const std::vector<double>& b) {
  double turn = 0.0;  // rad, bound on the turn of the current link's absolute angle
  double travel = 0.0;
  for (std::size_t m = 0; m < arm.links.size(); ++m) {
    turn += std::abs(b[m] - a[m]);
    travel += arm.links[m] * turn;
  }
  return travel;
}

// m, distance between the two arms' links less their radii and the contact epsilon: > 0 exactly
// where check_collision's capsule test finds them apart (the same sum; its box culling only skips
// pairs apart by more).
double points_clearance(const Scene& scene, const std::array<ArmPoints, 2>& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < p[0].n; ++k) {
    for (int l = 0; l < p[1].n; ++l) {
      best = std::min(best, segment_segment_distance(p[0].link(k), p[1].link(l)));
    }
  }
  return best - (scene.arms[0].radius + scene.arms[1].radius + kContactEpsilon);
}

double arms_clearance(const Scene& scene, const Config& c) {
  std::array<ArmPoints, 2> p;
  for (std::size_t i = 0; i < 2; ++i) forward_kinematics(scene.arms[i], c.arms[i], p[i]);
  return points_clearance(scene, p);
}

bool fixed_bar(const Config& a, const Config& b) {
  return a.object.x == b.object.x && a.object.y == b.object.y && a.object.theta == b.object.theta;
}

// Bound on the travel of any point of the bar from pose a to b, as in motion_steps: its
// translation plus its turn times its reach. sqrt rather than std::hypot, whose rounding differs
// between libms (native and wasm).
double bar_travel(const Scene& scene, const Pose& a, const Pose& b) {
  const Bar& bar = scene.object;
  const double reach =
      std::max({0.5 * bar.length, bar.grasp_points[0].norm(), bar.grasp_points[1].norm()});
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  return std::sqrt(dx * dx + dy * dy) + std::abs(b.theta - a.theta) * reach;
}

// Clearances of one configuration, m, less the contact epsilon, each falling at most by the
// travel of the bodies it involves: [0], [1] each arm's links against the wall, the obstacles and
// the bar (layer "same"; +inf above, where they cannot meet); [2] the arms against each other;
// [3] the bar against the wall and the obstacles when it moves (+inf when fixed: tested once).
using Clearances = std::array<double, 4>;

// Conservative advancement over one motion (see Validity::prove_motion).
struct Prover {
  const Validity& v;
  const CollisionModel& model;
  const Config& a;
  const Config& b;
  const std::function<bool()>* keep_going;
  bool bar_moves;
  Clearances travel;   // m, over the whole motion, per clearance
  Segment fixed_axis;  // the bar's axis when it does not move
  Sample s{};
  MotionProof out{};

  Segment bar_axis(const Pose& object) const {
    return bar_moves ? bar_segment(v.scene->object, object) : fixed_axis;
  }

  Clearances clearances(const std::array<ArmPoints, 2>& points, const Segment& bar) const {
    const double inf = std::numeric_limits<double>::infinity();
    const bool same = v.scene->arms_layer == ArmsLayer::Same;
    return {same ? arm_scene_clearance(model, 0, points[0], bar) : inf,
            same ? arm_scene_clearance(model, 1, points[1], bar) : inf,
            points_clearance(*v.scene, points), bar_moves ? bar_scene_clearance(model, bar) : inf};
  }

  // The clearances at t, or nullopt with `out` saying why when the configuration there collides
  // or the caller stops.
  std::optional<Clearances> evaluate(double t) {
    if (++out.evaluations % 256 == 0 && keep_going != nullptr && !(*keep_going)()) {
      out.verdict = MotionVerdict::Stopped;
      return std::nullopt;
    }
    take_sample(v, a, b, t, s);
    const Segment bar = bar_axis(s.object);
    Clearances c = clearances(s.points, bar);
    const double least = *std::min_element(c.begin(), c.end());
    // a clearance not positive is a collision, which the exact test names
    if (!(least > 0.0)) {
      const CollisionResult r = check_collision(model, s.points, bar, !bar_moves);
      if (!r.free) {
        out.verdict = MotionVerdict::Collides;
        out.t = t;
        out.pair = r;
        return std::nullopt;
      }
    }
    if (v.proof.margin_m > 0.0) {
      for (double& x : c) x -= v.proof.margin_m;
      if (!(least > v.proof.margin_m)) {
        const auto g = static_cast<std::size_t>(std::min_element(c.begin(), c.end()) - c.begin());
        refuse(t, c, t, c, g);
        out.clearance_m = least;
        return std::nullopt;
      }
    }
    return c;
  }

  bool refuse(double t0, const Clearances& c0, double t1, const Clearances& c1, std::size_t g) {
    out.verdict = MotionVerdict::NotProven;
    out.t = t0;
    out.t_end = t1;
    out.group = static_cast<int>(g);
    out.clearance_m = std::min(c0[g], c1[g]);
    return false;
  }

  // Whether the stretch t0 < t < t1 between configurations of clearances c0 and c1 is free: when
  // each c0 + c1 exceeds its travel over the stretch, every configuration between keeps that
  // clearance positive; otherwise the middle is evaluated and both halves recurse.
  bool free(double t0, const Clearances& c0, double t1, const Clearances& c1) {
    const double part = t1 - t0;
    std::size_t open = c0.size();  // the first clearance not proven, if any
    for (std::size_t g = 0; g < c0.size() && open == c0.size(); ++g) {
      if (!(c0[g] + c1[g] - travel[g] * part > kRoundingSlack)) open = g;
    }
    if (open == c0.size()) return true;
    const double tm = 0.5 * (t0 + t1);
    if (travel[open] * part < v.proof.min_travel_m || !(t0 < tm && tm < t1) ||
        out.evaluations >= v.proof.max_evaluations) {
      return refuse(t0, c0, t1, c1, open);
    }
    const std::optional<Clearances> cm = evaluate(tm);
    return cm && free(t0, c0, tm, *cm) && free(tm, *cm, t1, c1);
  }
};

// A link as a segment from `a` along `d`, with 1 / |d|^2 known from the arm's link length.
// Halfway through a straight joint motion every link direction is the bisector of its two ends
// (each link turns by less than half a turn), so the middle needs no trigonometry.
TwoLinkDirections halfway(const TwoLinkDirections& a, const TwoLinkDirections& b) {
  TwoLinkDirections h;
  for (std::size_t i = 0; i < 2; ++i) {
    h.link1[i] = (a.link1[i] + b.link1[i]).normalized();
    h.link2[i] = (a.link2[i] + b.link2[i]).normalized();
  }
  return h;
}

}  // namespace

double motion_steps_unbounded(const Scene& scene, const Config& a, const Config& b,
                              const SamplingSettings& sampling) {
  double joint = 0.0;   // rad, largest joint change
  double travel = 0.0;  // m, bound on the travel of any point
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    double turn = 0.0;  // rad, bound on the turn of the current link's absolute angle
    double arm_travel = 0.0;
    for (std::size_t m = 0; m < arm.links.size(); ++m) {
      const double dq = std::abs(b.arms[i][m] - a.arms[i][m]);
      joint = std::max(joint, dq);
      turn += dq;
      arm_travel += arm.links[m] * turn;
    }
    travel = std::max(travel, arm_travel);
  }
  travel = std::max(travel, bar_travel(scene, a.object, b.object));
  // point travel <= sum_m l_m |dphi_m|, |dphi_m| <= sum_{j<=m} |dq_j|; bar: |dxy| + |dth| * reach
  const double travel_step = sampling.travel_step_fraction * scene.diagonal();
  return std::max(1.0, std::ceil(std::max(joint / sampling.joint_step_rad, travel / travel_step)));
}

long motion_steps(const Scene& scene, const Config& a, const Config& b,
                  const SamplingSettings& sampling) {
  const double n = motion_steps_unbounded(scene, a, b, sampling);
  // written so that NaN saturates too
  if (!(n <= static_cast<double>(kMaxMotionSteps))) return kMaxMotionSteps;
  return static_cast<long>(n);
}

Validity::Validity(const Scene& s, SamplingSettings sampling_settings, ProofSettings proof_settings)
    : scene(&s),
      sampling(sampling_settings),
      proof(proof_settings),
      model_(make_collision_model(s)) {
  assert(sampling.joint_step_rad > 0.0 && sampling.travel_step_fraction > 0.0);
  if (s.arms[0].links.size() == 2 && s.arms[1].links.size() == 2) {
    for (std::size_t i = 0; i < 2; ++i) {
      const Arm& arm = s.arms[i];
      two_link_.base[i] = arm.base;
      two_link_.l1[i] = arm.links[0];
      two_link_.l2[i] = arm.links[1];
      two_link_.inv_l1sq[i] = 1.0 / (two_link_.l1[i] * two_link_.l1[i]);
      two_link_.inv_l2sq[i] = 1.0 / (two_link_.l2[i] * two_link_.l2[i]);
    }
    two_link_.radii = s.arms[0].radius + s.arms[1].radius;
  }
}

bool Validity::is_free(const Config& c) const {
  return within_joint_limits(*scene, c) && check_collision(model_, c).free;
}

bool Validity::is_motion_free(const Config& a, const Config& b) const {
  return is_free(a) && is_free(b) && is_interior_free(a, b);
}

bool Validity::is_interior_free(const Config& a, const Config& b) const {
  // the straight motion between ends within the stops stays within them; past a stop, it is not
  return within_joint_limits(*scene, a) && within_joint_limits(*scene, b) &&
         prove_motion(a, b).verdict == MotionVerdict::Free;
}

MotionProof Validity::prove_motion(const Config& a, const Config& b,
                                   const std::function<bool()>* keep_going) const {
  const bool bar_moves = !fixed_bar(a, b);
  const double t0 = arm_travel(scene->arms[0], a.arms[0], b.arms[0]);
  const double t1 = arm_travel(scene->arms[1], a.arms[1], b.arms[1]);
  const double tb = bar_travel(*scene, a.object, b.object);
  Prover prover{*this,
                model_,
                a,
                b,
                keep_going,
                bar_moves,
                {t0 + tb, t1 + tb, t0 + t1, tb},
                bar_segment(scene->object, a.object)};
  // a fixed bar's pairs with the wall and the obstacles are the same all along
  if (!bar_moves) {
    if (const CollisionResult r = check_bar_collision(model_, a.object); !r.free) {
      prover.out.verdict = MotionVerdict::Collides;
      prover.out.pair = r;
      return prover.out;
    }
  }
  const std::optional<Clearances> ca = prover.evaluate(0.0);
  if (!ca) return prover.out;
  const std::optional<Clearances> cb = prover.evaluate(1.0);
  if (!cb) return prover.out;
  prover.free(0.0, *ca, 1.0, *cb);
  return prover.out;
}

ArmsProbe Validity::probe_arms(const Config& c) const {
  if (scene->arms_layer != ArmsLayer::Above) return {is_free(c), 0.0};
  const double clearance = arms_clearance(*scene, c);
  return {clearance > 0.0 && within_joint_limits(*scene, c), clearance};
}

// With the arms above the bar and the bar fixed, only the arms can meet; their distance falls at
// most by their travel, so d(t) >= (d(0) + d(1) - travel) / 2 all along the motion.
bool Validity::proves_motion_free(const Config& a, double clearance_a, const Config& b,
                                  double clearance_b) const {
  if (scene->arms_layer != ArmsLayer::Above || !fixed_bar(a, b)) return false;
  const double travel = arm_travel(scene->arms[0], a.arms[0], b.arms[0]) +
                        arm_travel(scene->arms[1], a.arms[1], b.arms[1]);
  return clearance_a + clearance_b - travel > kRoundingSlack + 2.0 * proof.margin_m;
}

CollisionResult Validity::first_collision(const Config& c) const {
  return check_collision(model_, c);
}

CollisionResult Validity::first_collision(const std::array<ArmPoints, 2>& arms,
                                          const Pose& object) const {
  return check_collision(model_, arms, object);
}

bool Validity::are_arms_free(const std::array<ArmPoints, 2>& arms, const Segment& bar_axis,
                             bool arm1_known_clear) const {
  return check_collision(model_, arms, bar_axis, true, arm1_known_clear).free;
}

bool Validity::is_bar_free(const Pose& object, double margin_m) const {
  return check_bar_collision(model_, object, margin_m).free;
}

bool Validity::is_bar_free(const Segment& bar_axis) const {
  return check_bar_collision(model_, bar_axis).free;
}

bool Validity::is_arm_clear_of_scene(int arm, const ArmPoints& points) const {
  return arm_clear_of_scene(model_, arm, points);
}

bool Validity::is_arm_clear_of_bar(int arm, const ArmPoints& points,
                                   const Segment& bar_axis) const {
  return arm_clear_of_bar(model_, arm, points, bar_axis);
}

bool Validity::are_arms_clear_of_each_other(const std::array<ArmPoints, 2>& arms) const {
  return arms_clear_of_each_other(model_, arms);
}

double Validity::two_link_clearance(const TwoLinkDirections& d, const ClearanceRange& range) const {
  const TwoLinkArms& m = two_link_;
  const Vec2 e0 = m.base[0] + m.l1[0] * d.link1[0];
  const Vec2 e1 = m.base[1] + m.l1[1] * d.link1[1];
  return two_link_clearance({e0, e1}, {e0 + m.l2[0] * d.link2[0], e1 + m.l2[1] * d.link2[1]},
                            range);
}

bool Validity::two_link_motion_clear(const TwoLinkDirections& a, double ca,
                                     const TwoLinkDirections& b, double cb, double travel_m,
                                     int depth, const ClearanceRange& range) const {
  if (ca + cb > travel_m) return true;
  if (depth == 0) return false;
  const TwoLinkDirections h = halfway(a, b);
  const double ch = two_link_clearance(h, range);
  if (ch <= range.floor_m) return false;
  return two_link_motion_clear(a, ca, h, ch, 0.5 * travel_m, depth - 1, range) &&
         two_link_motion_clear(h, ch, b, cb, 0.5 * travel_m, depth - 1, range);
}

}  // namespace dualarm

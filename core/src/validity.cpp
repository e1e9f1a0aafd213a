#include "dualarm/validity.h"

#include "dualarm/kinematics.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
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
// interpolates (std::lerp per value), with its joint points. False when past a joint limit.
bool take_sample(const Validity& v, const Config& a, const Config& b, double t, Sample& s) {
  const Scene& scene = *v.scene;
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    const std::size_t n = arm.links.size();
    for (std::size_t j = 0; j < n; ++j) {
      const double q = std::lerp(a.arms[i][j], b.arms[i][j], t);
      // limits as within_joint_limits reads them: NaN fails too
      if (j < arm.limits.size() && arm.limits[j].limited &&
          !(arm.limits[j].lo <= q && q <= arm.limits[j].hi)) {
        return false;
      }
      s.q[i][j] = q;
    }
    forward_kinematics(arm, std::span<const double>(s.q[i].data(), n), s.points[i]);
  }
  s.object.x = std::lerp(a.object.x, b.object.x, t);
  s.object.y = std::lerp(a.object.y, b.object.y, t);
  s.object.theta = std::lerp(a.object.theta, b.object.theta, t);
  return true;
}

bool sample_free(const Validity& v, const Config& a, const Config& b, double t, Sample& s) {
  return take_sample(v, a, b, t, s) && check_collision(v.model, s.points, s.object).free;
}

// m: a certified motion keeps the arms this far apart beyond their radii, far above rounding
constexpr double kCertifyMargin = 1e-9;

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

// m, distance between the two arms' links less their radii: when > 0, check_collision's capsule
// test finds them apart too (same distance function; its box culling only skips far pairs).
double points_clearance(const Scene& scene, const std::array<ArmPoints, 2>& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < p[0].n; ++k) {
    for (int l = 0; l < p[1].n; ++l) {
      best = std::min(best, segment_segment_distance(p[0].link(k), p[1].link(l)));
    }
  }
  return best - (scene.arms[0].radius + scene.arms[1].radius);
}

double arms_clearance(const Scene& scene, const Config& c) {
  std::array<ArmPoints, 2> p;
  for (std::size_t i = 0; i < 2; ++i) forward_kinematics(scene.arms[i], c.arms[i], p[i]);
  return points_clearance(scene, p);
}

bool fixed_bar(const Config& a, const Config& b) {
  return a.object.x == b.object.x && a.object.y == b.object.y && a.object.theta == b.object.theta;
}

// Samples k = 1 .. n-1 of n, coarse to fine, until `free(t)` says no: every k is h * odd for one
// power of two h, so the levels h = 2^m, ..., 2, 1 visit each once, the middle first.
template <typename Free>
bool coarse_to_fine(long n, const Free& free) {
  long top = 1;
  while (top < n) top *= 2;
  for (long h = top; h >= 1; h /= 2) {
    for (long k = h; k < n; k += 2 * h) {
      if (!free(static_cast<double>(k) / static_cast<double>(n))) return false;
    }
  }
  return true;
}

bool interior_free(const Validity& v, const Config& a, const Config& b, long n) {
  Sample s;
  return coarse_to_fine(n, [&](double t) { return sample_free(v, a, b, t, s); });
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

// Clearances of one sample, m, each falling at most by the travel of the bodies it involves:
// [0], [1] each arm's links against the wall, the obstacles and the bar (layer "same"; +inf
// above, where they cannot meet), without its last link's pair with the bar when the bar moves
// (a grip: tested at every sample instead); [2] the arms against each other; [3] the bar against
// the wall and the obstacles when it moves (+inf when fixed: tested once).
using Clearances = std::array<double, 4>;

// Bisection of a motion's samples by their clearances (see Validity::is_interior_free).
struct Bisection {
  const Validity& v;
  const Config& a;
  const Config& b;
  long n;
  bool bar_moves;
  Clearances travel;   // m, over the whole motion, per clearance
  Segment fixed_axis;  // the bar's axis when it does not move
  Sample s{};

  Segment bar_axis(const Pose& object) const {
    return bar_moves ? bar_segment(v.scene->object, object) : fixed_axis;
  }

  Clearances clearances(const std::array<ArmPoints, 2>& points, const Segment& bar) const {
    const double inf = std::numeric_limits<double>::infinity();
    const bool same = v.scene->arms_layer == ArmsLayer::Same;
    return {same ? arm_scene_clearance(v.model, 0, points[0], bar, !bar_moves) : inf,
            same ? arm_scene_clearance(v.model, 1, points[1], bar, !bar_moves) : inf,
            points_clearance(*v.scene, points),
            bar_moves ? bar_scene_clearance(v.model, bar) : inf};
  }

  Clearances at_end(const Config& c) const {
    std::array<ArmPoints, 2> p;
    for (std::size_t i = 0; i < 2; ++i) forward_kinematics(v.scene->arms[i], c.arms[i], p[i]);
    return clearances(p, bar_axis(c.object));
  }

  // The sampling's verdict on samples k0 < k < k1 (clearances c0 and c1), but for the grips of a
  // moving bar: when each c0 + c1 exceeds its travel between the two samples, every sample
  // between is free of those pairs; otherwise the middle sample is tested (exactly, by
  // check_collision, when its clearances do not already show it free) and both halves recurse.
  bool free(long k0, const Clearances& c0, long k1, const Clearances& c1) {
    if (k1 - k0 <= 1) return true;
    const double part = static_cast<double>(k1 - k0) / static_cast<double>(n);
    bool proven = true;
    for (std::size_t g = 0; g < c0.size(); ++g) {
      proven = proven && c0[g] + c1[g] - travel[g] * part > 2.0 * kCertifyMargin;
    }
    if (proven) return true;
    const long km = k0 + (k1 - k0) / 2;
    if (!take_sample(v, a, b, static_cast<double>(km) / static_cast<double>(n), s)) return false;
    const Segment bar = bar_axis(s.object);
    const Clearances cm = clearances(s.points, bar);
    // a fixed bar's pairs with the wall and the obstacles were found free once
    if (!(*std::min_element(cm.begin(), cm.end()) > 0.0) &&
        !check_collision(v.model, s.points, bar, !bar_moves).free) {
      return false;
    }
    return free(k0, c0, km, cm) && free(km, cm, k1, c1);
  }
};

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

Validity::Validity(const Scene& s, SamplingSettings sampling_settings)
    : scene(&s), model(make_collision_model(s)), sampling(sampling_settings) {
  assert(sampling.joint_step_rad > 0.0 && sampling.travel_step_fraction > 0.0);
}

bool Validity::is_free(const Config& c) const {
  return within_joint_limits(*scene, c) && check_collision(model, c).free;
}

bool Validity::is_motion_free(const Config& a, const Config& b) const {
  return is_free(a) && is_free(b) && is_interior_free(a, b);
}

bool Validity::is_interior_free(const Config& a, const Config& b) const {
  const long n = motion_steps(*scene, a, b, sampling);
  if (n < 2) return true;
  // the bisection skips samples between ends within the stops, which are within them too
  if (!within_joint_limits(*scene, a) || !within_joint_limits(*scene, b)) {
    return interior_free(*this, a, b, n);
  }
  const bool bar_moves = !fixed_bar(a, b);
  // a fixed bar's pairs with the wall and the obstacles are the same at every sample
  if (!bar_moves && !check_bar_collision(model, a.object).free) return false;
  const double t0 = arm_travel(scene->arms[0], a.arms[0], b.arms[0]);
  const double t1 = arm_travel(scene->arms[1], a.arms[1], b.arms[1]);
  const double tb = bar_travel(*scene, a.object, b.object);
  Bisection bisection{*this,
                      a,
                      b,
                      n,
                      bar_moves,
                      {t0 + tb, t1 + tb, t0 + t1, tb},
                      bar_segment(scene->object, a.object)};
  if (!bisection.free(0, bisection.at_end(a), n, bisection.at_end(b))) return false;
  if (!bar_moves || scene->arms_layer != ArmsLayer::Same) return true;
  // the grips, at every sample
  Sample s;
  return coarse_to_fine(n, [&](double t) {
    return take_sample(*this, a, b, t, s) &&
           last_links_clear_of_bar(model, s.points, bar_segment(scene->object, s.object));
  });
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
  return clearance_a + clearance_b - travel > 2.0 * kCertifyMargin;
}

}  // namespace dualarm

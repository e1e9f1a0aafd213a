#include "dualarm/kinematics.h"

#include "dualarm/detmath.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>

namespace dualarm {

namespace {

// Two elbow solutions closer than this (rad, modulo 2 pi) are one posture.
constexpr double kSameSolutionRad = 1e-12;

// Modulo 2 pi, so that the folded elbows q2 = pi and q2 = -pi count as one posture.
bool same_solution(const Ik2& a, const Ik2& b) {
  return std::abs(wrap_angle(a.q1 - b.q1)) <= kSameSolutionRad &&
         std::abs(wrap_angle(a.q2 - b.q2)) <= kSameSolutionRad;
}

}  // namespace

void forward_kinematics(const Arm& arm, std::span<const double> q, ArmPoints& out) {
  assert(q.size() == arm.links.size());
  assert(arm.links.size() <= static_cast<std::size_t>(kMaxLinks));
  out.n = arm.joints();
  out.p[0] = arm.base;
  double phi = 0.0;
  for (std::size_t k = 0; k < arm.links.size(); ++k) {
    phi += q[k];
    double s = 0.0;
    double c = 0.0;
    dm::sincos(phi, s, c);  // one range reduction for both, the same bits as dm::sin and dm::cos
    out.p[k + 1] = out.p[k] + arm.links[k] * Vec2{c, s};
  }
}

ArmPoints forward_kinematics(const Arm& arm, std::span<const double> q) {
  ArmPoints points;
  forward_kinematics(arm, q, points);
  return points;
}

Vec2 effector_point(const Arm& arm, std::span<const double> q) {
  return forward_kinematics(arm, q).effector();
}

Ik2Result ik_2link(const Vec2& base, double l1, double l2, const Vec2& target,
                   double singular_tol_rad, double reach_tol) {
  Ik2Result result;
  const Vec2 v = target - base;
  const double d = v.norm();
  const double inner = std::abs(l1 - l2);
  const double outer = l1 + l2;
  if (!(d >= inner - reach_tol && d <= outer + reach_tol)) return result;  // NaN is unreachable

  // Project onto the annulus, then the law of cosines gives the elbow angle.
  const double dc = std::clamp(d, inner, outer);
  const double c2 = std::clamp((dc * dc - l1 * l1 - l2 * l2) / (2.0 * l1 * l2), -1.0, 1.0);
  const double q2 = dm::acos(c2);  // [0, pi]
  // With the target on the base the direction is undefined: measure it from the x axis.
  const double direction = d == 0.0 ? 0.0 : dm::atan2(v.y(), v.x());

  // The shoulder-to-effector vector is (l1 + l2 cos q2, l2 sin q2) in link 1's frame; when it is
  // zero (l1 == l2, target on the base) any q1 works and we choose 0. sin q2 and cos q2 come from
  // the cosine the law gave, without a series; the branch -q2 has the offset negated (dm's
  // atan2 is odd bit for bit, so this is what computing it gives).
  const double sin_q2 = std::sqrt((1.0 - c2) * (1.0 + c2));
  const double cos_q2 = c2;
  const double offset = dc == 0.0 ? 0.0 : dm::atan2(l2 * sin_q2, l1 + l2 * cos_q2);
  for (int i = 0; i < 2; ++i) {
    const double sigma = i == 0 ? 1.0 : -1.0;
    Ik2& s = result.solutions[static_cast<std::size_t>(i)];
    s.q1 = wrap_angle(direction - sigma * offset);
    s.q2 = sigma * q2;
    s.elbow = i == 0 ? +1 : -1;
  }
  result.count = 2;
  result.near_singular = q2 <= singular_tol_rad || q2 >= kPi - singular_tol_rad;
  return result;
}

Redundancy redundancy_of(std::span<const double> q) {
  assert(q.size() >= 2 && q.size() <= static_cast<std::size_t>(kMaxLinks));
  Redundancy r;
  r.count = static_cast<int>(q.size()) - 2;
  double phi = q[0] + q[1];
  for (std::size_t k = 2; k < q.size(); ++k) {
    phi += q[k];
    r.phi[k - 2] = phi;
  }
  return r;
}

double last_link_angle(std::span<const double> q) {
  assert(!q.empty());
  double phi = q[0];
  for (std::size_t k = 1; k < q.size(); ++k) phi += q[k];
  return phi;
}

IkSolutions ik_redundant(const Arm& arm, const Vec2& target, const Redundancy& r,
                         double singular_tol_rad) {
  assert(r.count == arm.joints() - 2);
  IkSolutions result;
  // the wrist: the target less links n..3, from the effector back
  Vec2 wrist = target;
  for (int k = r.count - 1; k >= 0; --k) {
    const double phi = r.phi[static_cast<std::size_t>(k)];
    wrist = wrist - arm.links[static_cast<std::size_t>(k) + 2] * Vec2{dm::cos(phi), dm::sin(phi)};
  }
  const Ik2Result two = ik_2link(arm.base, arm.links[0], arm.links[1], wrist, singular_tol_rad);
  if (two.count == 0) return result;
  result.joints = arm.joints();
  for (std::size_t i = 0; i < 2; ++i) {
    const Ik2& s = two.solutions[i];
    std::array<double, kMaxLinks>& q = result.q[i];
    q[0] = s.q1;
    q[1] = s.q2;
    for (int k = 0; k < r.count; ++k) {
      const auto j = static_cast<std::size_t>(k);
      q[j + 2] = k == 0 ? wrap_angle(r.phi[0] - s.q1 - s.q2) : wrap_angle(r.phi[j] - r.phi[j - 1]);
    }
  }
  result.count = two.count;
  result.near_singular = two.near_singular;
  return result;
}

std::size_t nearest_branch(const IkSolutions& ik, std::span<const double> ref) {
  assert(ik.count == 2 && ref.size() >= static_cast<std::size_t>(ik.joints));
  double best = 0.0;
  std::size_t chosen = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    double d = 0.0;
    for (std::size_t j = 0; j < static_cast<std::size_t>(ik.joints); ++j) {
      d += std::abs(wrap_angle(ik.q[k][j] - ref[j]));
    }
    if (k == 0 || d < best) {
      best = d;
      chosen = k;
    }
  }
  return chosen;
}

void joints_near(const IkSolutions& ik, std::size_t branch, const Redundancy& r,
                 std::span<const double> ref, std::vector<double>& out) {
  const auto n = static_cast<std::size_t>(ik.joints);
  const std::array<double, kMaxLinks>& s = ik.q[branch];
  out.resize(n);
  out[0] = nearest_equivalent(s[0], ref[0]);
  out[1] = nearest_equivalent(s[1], ref[1]);
  // the further joints take up the rounding, so that the links' angles are the ones asked for
  for (std::size_t j = 2; j < n; ++j) {
    out[j] = j == 2 ? r.phi[0] - out[0] - out[1] : r.phi[j - 2] - r.phi[j - 3];
  }
}

bool arm_on_point(const Arm& arm, const Vec2& target, const Redundancy& r,
                  std::span<const double> ref, std::vector<double>& out) {
  const IkSolutions ik = ik_redundant(arm, target, r);
  if (ik.count == 0) return false;
  joints_near(ik, nearest_branch(ik, ref), r, ref, out);
  return joints_within_limits(arm, out);
}

Ik3Result ik_3link(const Arm& arm, const Vec2& target, double phi3, double singular_tol_rad) {
  Ik3Result result;
  if (arm.joints() != 3) return result;
  Redundancy r;
  r.count = 1;
  r.phi[0] = phi3;
  const IkSolutions ik = ik_redundant(arm, target, r, singular_tol_rad);
  if (ik.count == 0) return result;
  for (std::size_t i = 0; i < 2; ++i) result.solutions[i] = {ik.q[i][0], ik.q[i][1], ik.q[i][2]};
  result.count = ik.count;
  result.near_singular = ik.near_singular;
  return result;
}

std::vector<GraspConfig> grasp_configurations(const Scene& scene, const Pose& pose,
                                              std::array<int, 2> pairing) {
  assert((pairing == std::array<int, 2>{0, 1} || pairing == std::array<int, 2>{1, 0}));
  std::vector<GraspConfig> out;
  std::array<Ik2Result, 2> ik;
  std::array<int, 2> postures{};  // distinct solutions per arm
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    if (arm.joints() != 2) return out;
    const Vec2 target = grasp_point(scene.object, pose, pairing[i]);
    ik[i] = ik_2link(arm.base, arm.links[0], arm.links[1], target);
    if (ik[i].count == 0) return out;
    postures[i] = same_solution(ik[i].solutions[0], ik[i].solutions[1]) ? 1 : 2;
  }
  // Arm 1's elbow varies slowest, elbow +1 before -1.
  for (std::size_t a = 0; a < static_cast<std::size_t>(postures[0]); ++a) {
    for (std::size_t b = 0; b < static_cast<std::size_t>(postures[1]); ++b) {
      const Ik2& s0 = ik[0].solutions[a];
      const Ik2& s1 = ik[1].solutions[b];
      GraspConfig g;
      g.pairing = pairing;
      g.elbow = {s0.elbow, s1.elbow};
      g.q = {std::array<double, 2>{s0.q1, s0.q2}, std::array<double, 2>{s1.q1, s1.q2}};
      out.push_back(g);
    }
  }
  return out;
}

double joint_travel(const Config& a, const Config& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < a.arms[i].size(); ++j) d += std::abs(a.arms[i][j] - b.arms[i][j]);
  }
  return d;
}

double path_travel(std::span<const Config> path) {
  double d = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) d += joint_travel(path[k - 1], path[k]);
  return d;
}

double nearest_equivalent(double a, double reference) {
  return a + std::round((reference - a) / kTwoPi) * kTwoPi;
}

double held_joint_angle(const Arm& arm, std::size_t joint, double q) {
  if (joint >= arm.limits.size() || !arm.limits[joint].limited) return q;
  return nearest_equivalent(q, 0.5 * (arm.limits[joint].lo + arm.limits[joint].hi));
}

bool joints_within_limits(const Arm& arm, std::span<const double> q) {
  for (std::size_t j = 0; j < q.size() && j < arm.limits.size(); ++j) {
    const JointLimit& l = arm.limits[j];
    if (l.limited && !(l.lo <= q[j] && q[j] <= l.hi)) return false;
  }
  return true;
}

}  // namespace dualarm

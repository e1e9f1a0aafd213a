#include "dualarm/closed_chain.h"

#include "dualarm/detmath.h"
#include "dualarm/kinematics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <span>
#include <utility>

namespace dualarm {

namespace {

// Arm `lead` halfway (ChainHalfway::ArmLed): its joints halfway between a's and b's, and the bar's
// angle that keeps the passive angle at its contact halfway.
struct LeadHalfway {
  std::array<double, 2> q{};  // rad
  double theta = 0.0;         // rad
  Vec2 effector{};            // m
};

LeadHalfway lead_halfway(const Scene& scene, const Config& a, const Config& b, std::size_t lead) {
  LeadHalfway h;
  h.q = {std::lerp(a.arms[lead][0], b.arms[lead][0], 0.5),
         std::lerp(a.arms[lead][1], b.arms[lead][1], 0.5)};
  const double psi_a = a.object.theta - a.arms[lead][0] - a.arms[lead][1];
  const double psi_b = b.object.theta - b.arms[lead][0] - b.arms[lead][1];
  h.theta = h.q[0] + h.q[1] + std::lerp(psi_a, psi_b, 0.5);
  h.effector = effector_point(scene.arms[lead], h.q);
  return h;
}

// The bar's pose at angle `theta` with grasp point `point` on `contact`.
Pose bar_held_at(const Bar& bar, int point, const Vec2& contact, double theta) {
  const Vec2& p = bar.grasp_points[static_cast<std::size_t>(point)];
  double s = 0.0;
  double c = 0.0;
  dm::sincos(theta, s, c);
  return {contact.x() - (c * p.x() - s * p.y()), contact.y() - (s * p.x() + c * p.y()), theta};
}

}  // namespace

double closure_deviation(const Scene& scene, const Config& a, const Config& b,
                         std::array<int, 2> pairing) {
  double worst = 0.0;
  for (double t : {0.25, 0.5, 0.75}) {
    const Pose pose{std::lerp(a.object.x, b.object.x, t), std::lerp(a.object.y, b.object.y, t),
                    std::lerp(a.object.theta, b.object.theta, t)};
    for (std::size_t i = 0; i < 2; ++i) {
      std::array<double, kMaxLinks> q{};
      const std::size_t n = a.arms[i].size();
      for (std::size_t j = 0; j < n; ++j) q[j] = std::lerp(a.arms[i][j], b.arms[i][j], t);
      const Vec2 e = effector_point(scene.arms[i], std::span<const double>(q.data(), n));
      const Vec2 g = grasp_point(scene.object, pose, pairing[i]);
      worst = std::max(worst, (e - g).norm());
    }
  }
  return worst;
}

Pose halfway_pose(const Config& a, const Config& b) {
  return {std::lerp(a.object.x, b.object.x, 0.5), std::lerp(a.object.y, b.object.y, 0.5),
          std::lerp(a.object.theta, b.object.theta, 0.5)};
}

bool ClosedChain::append(const Config& to, std::vector<Config>& out, ChainEnd end) const {
  return append_from(to, out, 0, end == ChainEnd::DrawnBack);
}

bool ClosedChain::step_free(const Config& from, const Config& to,
                            std::vector<Config>& scratch) const {
  scratch.assign(1, from);
  return append(to, scratch);
}

// The one recursion: out.back() -> `exact` (drawn back when `back`), halved where it strays from
// closure, then where it is blocked.
bool ClosedChain::append_from(const Config& exact, std::vector<Config>& out, int depth,
                              bool back) const {
  const Config a = out.back();
  const Config b = back && settings.draw_back ? drawn_back(exact) : exact;
  if (settings.halfway == ChainHalfway::ArmLed) {
    if (Config glue; depth < settings.max_densify_depth && through_glue(a, b, glue)) {
      return (!settings.check_motions || validity.is_free(glue)) &&
             append_from(glue, out, depth + 1, true) && append_from(exact, out, depth + 1, back);
    }
  }
  const double tol = gripper_length(scene);
  if (closure_deviation(scene, a, b, pairing) > settings.closure_fraction * tol) {
    Config mid;
    if (depth >= settings.max_densify_depth || !halfway(a, b, mid)) {
      if (settings.refuse_open) return false;
      out.push_back(b);
      return true;
    }
    return append_from(mid, out, depth + 1, true) && append_from(exact, out, depth + 1, back);
  }
  if (settings.check_motions && !validity.is_motion_free(a, b)) {
    // The effectors stray from the bar's line between waypoints by the square of the step, and
    // with thin bodies the tip exemption is shorter than that stray: a halfway configuration,
    // itself exact, halves the step and quarters the stray. A motion blocked by an obstacle
    // usually has its halfway point blocked too, which ends the refinement.
    Config mid;
    if (depth >= settings.max_refine_depth || !halfway(a, b, mid) || !validity.is_free(mid)) {
      return false;
    }
    return append_from(mid, out, depth + 1, true) && append_from(exact, out, depth + 1, back);
  }
  out.push_back(b);
  return true;
}

bool ClosedChain::halfway(const Config& a, const Config& b, Config& mid) const {
  switch (settings.halfway) {
    case ChainHalfway::BarLed:
      break;
    case ChainHalfway::ArmLed:
      return halfway_arm_led(a, b, 0, mid) || halfway_arm_led(a, b, 1, mid);
    case ChainHalfway::Custom:
      assert(solver);
      return solver(a, b, mid);
  }
  mid.object = halfway_pose(a, b);
  for (std::size_t i = 0; i < 2; ++i) {
    const std::size_t n = a.arms[i].size();
    std::array<double, kMaxLinks> ref{};
    for (std::size_t j = 0; j < n; ++j) ref[j] = std::lerp(a.arms[i][j], b.arms[i][j], 0.5);
    const Redundancy ra = redundancy_of(a.arms[i]);
    const Redundancy rb = redundancy_of(b.arms[i]);
    Redundancy r;
    r.count = ra.count;
    for (std::size_t k = 0; k < static_cast<std::size_t>(r.count); ++k) {
      r.phi[k] = std::lerp(ra.phi[k], rb.phi[k], 0.5);
    }
    const Vec2 g = grasp_point(scene.object, mid.object, pairing[i]);
    if (!arm_on_point(scene.arms[i], g, r, std::span<const double>(ref.data(), n), mid.arms[i])) {
      return false;
    }
  }
  return true;
}

// Led by arm `lead`: its joints and the passive angle at its contact halfway, the bar where they
// put it, the other arm by inverse kinematics on the branch nearest halfway between its joints.
bool ClosedChain::halfway_arm_led(const Config& a, const Config& b, std::size_t lead,
                                  Config& mid) const {
  assert(scene.arms[0].joints() == 2 && scene.arms[1].joints() == 2);
  const std::size_t follow = 1 - lead;
  const LeadHalfway h = lead_halfway(scene, a, b, lead);
  mid.object = bar_held_at(scene.object, pairing[lead], h.effector, h.theta);
  mid.arms[lead] = {h.q[0], h.q[1]};
  const Redundancy none;
  const IkSolutions ik = ik_redundant(scene.arms[follow],
                                      grasp_point(scene.object, mid.object, pairing[follow]), none);
  if (ik.count == 0) return false;
  const std::array<double, 2> ref{std::lerp(a.arms[follow][0], b.arms[follow][0], 0.5),
                                  std::lerp(a.arms[follow][1], b.arms[follow][1], 0.5)};
  joints_near(ik, nearest_branch(ik, ref), none, ref, mid.arms[follow]);
  return true;
}

// Where arm 2 changes elbow branch between a and b (across the glue), the configuration between
// them with arm 2 exactly straight: arm 1 halfway, the bar turned about arm 1's contact until
// arm 2's grasp point is at its full reach. With the bar fixed, the effector would have to
// leave the grasp point to change branch; through this configuration it need not. (Folded,
// the other place the branches meet, a joint without stop is unwrapped and does not change
// sign, and a stop keeps a limited elbow from folding.)
bool ClosedChain::through_glue(const Config& a, const Config& b, Config& out) const {
  const double qa = a.arms[1][1];
  const double qb = b.arms[1][1];
  if (!(qa * qb < 0.0) || std::abs(qa) > 0.5 * kPi || std::abs(qb) > 0.5 * kPi) return false;
  const Arm& arm2 = scene.arms[1];
  const LeadHalfway lead = lead_halfway(scene, a, b, 0);
  const double theta_mid = lead.theta;
  const Vec2 e1 = lead.effector;
  const Vec2 local = scene.object.grasp_points[static_cast<std::size_t>(pairing[1])] -
                     scene.object.grasp_points[static_cast<std::size_t>(pairing[0])];
  const double r = local.norm();
  const double rho = arm2.links[0] + arm2.links[1];
  // circle (e1, r) against circle (base 2, rho)
  const Vec2 d = arm2.base - e1;
  const double dist = d.norm();
  if (!(dist > 0.0) || dist > r + rho || dist < std::abs(r - rho)) return false;
  const double along = (dist * dist + r * r - rho * rho) / (2.0 * dist);
  const double h = std::sqrt(std::max(0.0, r * r - along * along));
  const Vec2 u = d / dist;
  const Vec2 n{-u.y(), u.x()};
  const double local_angle = dm::atan2(local.y(), local.x());
  bool found = false;
  double best = 0.0;
  for (const double side : {1.0, -1.0}) {
    const Vec2 x = e1 + along * u + side * h * n;
    const double theta =
        nearest_equivalent(dm::atan2(x.y() - e1.y(), x.x() - e1.x()) - local_angle, theta_mid);
    if (!found || std::abs(theta - theta_mid) < best) {
      found = true;
      best = std::abs(theta - theta_mid);
      out.object = bar_held_at(scene.object, pairing[0], e1, theta);
    }
  }
  // no more than a few increments of the bar's turn: else it is not a crossing of the glue
  if (!(best <= 0.25)) return false;
  out.arms[0] = {lead.q[0], lead.q[1]};
  const Ik2Result ik = ik_2link(arm2.base, arm2.links[0], arm2.links[1],
                                grasp_point(scene.object, out.object, pairing[1]), 1e-9, 1e-9);
  if (ik.count == 0) return false;
  const std::array<double, 2> ref{std::lerp(a.arms[1][0], b.arms[1][0], 0.5),
                                  std::lerp(a.arms[1][1], b.arms[1][1], 0.5)};
  // straight exactly, so that neither half crosses the glue again
  out.arms[1] = {nearest_equivalent(ik.solutions[0].q1, ref[0]), 0.0};
  return true;
}

Config ClosedChain::drawn_back(const Config& c) const {
  const bool arm_led = settings.halfway == ChainHalfway::ArmLed;
  const double gap = 0.75 * grasp_tolerance(scene);
  Config out = c;
  for (std::size_t i = 0; i < 2; ++i) {
    const std::vector<double>& q = c.arms[i];
    // an arm exactly straight is the glue's crossing (through_glue): it stays exact
    if (arm_led && q[1] == 0.0) continue;
    const Arm& arm = scene.arms[i];
    double s = 0.0;
    double co = 0.0;
    dm::sincos(last_link_angle(q), s, co);
    const Vec2 target = grasp_point(scene.object, c.object, pairing[i]) - gap * Vec2{co, s};
    const Redundancy r = redundancy_of(q);
    const IkSolutions ik = ik_redundant(arm, target, r);
    if (ik.count == 0) continue;
    // ArmLed keeps the elbow of the grid's cell; otherwise the nearest branch
    const std::size_t branch = arm_led ? (q[1] >= 0.0 ? 0 : 1) : nearest_branch(ik, q);
    std::vector<double> moved;
    joints_near(ik, branch, r, q, moved);
    // a joint at its stop stays exact rather than step past it
    if (joints_within_limits(arm, moved)) out.arms[i] = std::move(moved);
  }
  return out;
}

}  // namespace dualarm

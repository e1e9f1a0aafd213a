#include "planner1_grasps.h"

#include "dualarm/detmath.h"
#include "dualarm/kinematics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace dualarm::planner1 {
namespace {

// A grasp point nearer than this to a base of equal links leaves the shoulder angle undefined.
constexpr double kMinReach = 1e-9;  // m

// An upper bound of the angle between two unit vectors a chord c apart: 2 asin(c / 2) <=
// c / sqrt(1 - c^2 / 4), tight for small steps and free of trigonometry.
double turn_bound(double chord) {
  return chord / std::sqrt(1.0 - 0.25 * chord * chord);
}

// The range of the arms' clearances the type tests need.
ClearanceRange clearance_range(const ArmsModel& m) {
  return {m.min_clearance, m.clearance_cap};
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

}  // namespace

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

}  // namespace dualarm::planner1

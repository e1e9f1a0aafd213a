#pragma once
// Planner 1's grasp types and grasp sets: at a bar pose, the grasp configurations of the eight
// types by their elbow points, which of them keep the arms apart, and which continue over a step
// of the bar. Computed with +, *, / and sqrt only; the arms' clearances come from Validity's
// two-link fast path. Internal to the core.

#include "dualarm/geometry.h"
#include "dualarm/planner1.h"
#include "dualarm/scene.h"
#include "dualarm/validity.h"

#include <array>
#include <cstdint>

namespace dualarm::planner1 {

// Grasp types, as the paper names them: pairing x elbow posture of arm 1 x posture of arm 2. Type t
// has pairing bit t >> 2 (0: arm 1 holds G1, 1: arm 1 holds G2), then arm 1's elbow bit, then arm
// 2's (0: elbow +1, 1: elbow -1): the order of grasp_configurations, so ties go the same way.
constexpr int kTypes = 8;
using TypeMask = std::uint8_t;

inline int pairing_bit(int type) {
  return type >> 2;
}
inline int elbow_bit(int type, int arm) {
  return arm == 0 ? (type >> 1) & 1 : type & 1;
}
// The grasp point arm `arm` holds in type `type`.
inline int held_point(int type, int arm) {
  return arm == 0 ? pairing_bit(type) : 1 - pairing_bit(type);
}
inline std::array<int, 2> pairing_of(int type) {
  return {held_point(type, 0), held_point(type, 1)};
}
inline bool has_type(TypeMask mask, int type) {
  return ((mask >> type) & 1) != 0;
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

// step_m: the grid increments dx, dy (m) and dtheta (rad).
ArmsModel make_arms_model(const Scene& scene, const Validity& validity,
                          const Planner1Settings& settings, const std::array<double, 3>& step_m);

// The grasp configurations at one bar pose, by elbow points: enough for the type tests, and the
// joint values follow from them (grasp_joints). The arms' clearance of a type is computed when a
// test first needs it (present_types).
struct GraspSet {
  TypeMask reach = 0;    // types whose grasp points both arms reach
  TypeMask known = 0;    // types whose clearance is computed
  TypeMask present = 0;  // known types whose arms keep apart: grasp configurations of the paper
  std::array<Vec2, 2> grasp{};                                // m, world grasp points G1, G2
  std::array<std::array<bool, 2>, 2> reachable{};             // [arm][grasp point]
  std::array<std::array<std::array<Vec2, 2>, 2>, 2> elbow{};  // m, [arm][grasp point][elbow bit]
  std::array<double, kTypes> clearance{};  // m, between the arms, for present types
};

// The set at the bar pose with midpoint `mid` and direction (c, s) = (cos, sin) of its angle.
void compute_grasp_set(const ArmsModel& m, const Vec2& mid, double c, double s, GraspSet& out);
void compute_grasp_set(const ArmsModel& m, const Pose& pose, GraspSet& out);

// Is type t, which the arms reach, a grasp configuration of the set (the arms apart)?
bool is_present(const ArmsModel& m, GraspSet& set, int t);
// The types of `wanted` that are grasp configurations of the set (reached, arms apart).
TypeMask present_types(const ArmsModel& m, GraspSet& set, TypeMask wanted);

// The types among `candidates` present at a and b whose grasp configurations are close (the
// paper: each elbow moves about one translational increment or less; here also each link turns
// at most the settings' largest turn) and whose straight joint motion a -> b is free of collision
// between the arms (the validity's two_link_motion_clear).
TypeMask continuing_types(const ArmsModel& m, GraspSet& a, GraspSet& b, TypeMask candidates);

// The types of `candidates` continuing from exact-pose set a to set b (a join between an off-grid
// pose and a cell, longer than a grid step and not along one axis, so not covered by the grid's
// margin): close as above, and the whole straight motion sampled by the validity seam.
TypeMask joining_types(const ArmsModel& m, const Validity& validity, GraspSet& a, const Pose& pa,
                       GraspSet& b, const Pose& pb, TypeMask candidates);

// How far apart the grasp configurations of types a and b of a set are: the sum over the links of
// the chords their directions move on the unit circle (about the joint travel, in rad).
double types_apart(const ArmsModel& m, const GraspSet& set, int a, int b);

using ArmJoints = std::array<std::array<double, 2>, 2>;  // rad, per arm {q1, q2}

// Joint values of type t, from its elbow points; each near `reference` modulo 2 pi when given.
ArmJoints grasp_joints(const ArmsModel& m, const GraspSet& set, int type,
                       const ArmJoints* reference);
ArmJoints joints_of(const Config& c);
Config make_config(const ArmJoints& q, const Pose& pose);

}  // namespace dualarm::planner1

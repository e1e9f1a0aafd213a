#pragma once
/// Forward and inverse kinematics of planar revolute arms, and grasp configurations.

#include "dualarm/scene.h"

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace dualarm {

/// Joint points of an arm: p[0] is the base, p[n] the effector. Fixed size, no allocation.
struct ArmPoints {
  int n = 0;  // number of links
  std::array<Vec2, kMaxLinks + 1> p{};

  const Vec2& effector() const { return p[static_cast<size_t>(n)]; }
  Segment link(int k) const { return {p[static_cast<size_t>(k)], p[static_cast<size_t>(k) + 1]}; }
};

/// phi_k = q1 + ... + qk; p_k = p_(k-1) + l_k (cos phi_k, sin phi_k).
void forward_kinematics(const Arm& arm, std::span<const double> q, ArmPoints& out);
ArmPoints forward_kinematics(const Arm& arm, std::span<const double> q);
Vec2 effector_point(const Arm& arm, std::span<const double> q);

/// One solution of a 2-link inverse kinematics problem.
struct Ik2 {
  double q1 = 0.0;  // rad, absolute angle of link 1, in (-pi, pi]
  double q2 = 0.0;  // rad, relative elbow angle, in [-pi, pi]
  int elbow = +1;   // +1: q2 >= 0 ("elbow up" branch, sigma = +1), -1: q2 <= 0
};

/// Solutions of a 2-link arm (base b, lengths l1, l2) reaching `target`.
struct Ik2Result {
  int count = 0;  // 0 unreachable, otherwise 2 (the two elbow branches, equal when singular)
  std::array<Ik2, 2> solutions{};  // [0] has elbow +1, [1] elbow -1
  bool near_singular = false;  // the links are within `singular_tol` of aligned (q2 near 0 or pi)
};

/// Inverse kinematics of a 2-link arm to a point. Targets slightly outside the reachable annulus
/// (by at most `reach_tol` metres) are projected onto it; farther ones are unreachable. With the
/// target on the base of equal links, where any q1 works, q1 = 0 and q2 = +-pi.
Ik2Result ik_2link(const Vec2& base, double l1, double l2, const Vec2& target,
                   double singular_tol_rad = 1e-9, double reach_tol = 1e-12);

/// Inverse kinematics of a 3-link arm whose effector reaches `target` with its last link at
/// absolute angle `phi3`: the wrist is target - l3 (cos phi3, sin phi3), then 2-link IK.
/// Each solution is {q1, q2, q3} for the two elbow branches, q3 in (-pi, pi]. Arms without exactly
/// 3 links give none.
struct Ik3Result {
  int count = 0;
  std::array<std::array<double, 3>, 2> solutions{};
  std::array<int, 2> elbow{+1, -1};
  bool near_singular = false;
};
Ik3Result ik_3link(const Arm& arm, const Vec2& target, double phi3, double singular_tol_rad = 1e-9);

/// The redundancy parameters of an n-link arm: the absolute angles of links 3..n (none for 2
/// links). With the effector's point they fix the arm up to its elbow branch: links 3..n hang
/// back from the effector at these angles, and links 1 and 2 reach the wrist by 2-link IK.
struct Redundancy {
  int count = 0;                            // n - 2
  std::array<double, kMaxLinks - 2> phi{};  // rad, phi[k] for link k + 3, not reduced
};

/// phi_k = q1 + ... + qk for links 3..n, summed from the base as forward_kinematics does.
Redundancy redundancy_of(std::span<const double> q);
/// The absolute angle of the last link, q1 + ... + qn summed from the base.
double last_link_angle(std::span<const double> q);

/// The solutions of an n-link arm reaching a point with given redundancy parameters.
struct IkSolutions {
  int count = 0;   // 0 unreachable, otherwise 2 (the two elbow branches, equal when singular)
  int joints = 0;  // n
  // rad, per branch ([0] elbow +1, [1] elbow -1): q1 and q2 as ik_2link gives them, q3..qn in
  // (-pi, pi]
  std::array<std::array<double, kMaxLinks>, 2> q{};
  bool near_singular = false;  // links 1 and 2 within singular_tol of aligned
};

/// Inverse kinematics of an n-link arm whose effector reaches `target` with links 3..n at the
/// absolute angles `r`: the wrist is the target less those links, then 2-link IK (default reach
/// tolerance). `r.count` must be the arm's joints less 2.
IkSolutions ik_redundant(const Arm& arm, const Vec2& target, const Redundancy& r,
                         double singular_tol_rad = 1e-9);

/// The branch of `ik` nearest `ref`: the least sum over the joints of |q_j - ref_j| modulo
/// 2 pi; the first on a tie.
std::size_t nearest_branch(const IkSolutions& ik, std::span<const double> ref);

/// Branch `branch` of `ik` as joint values near `ref`: q1 and q2 the equivalents nearest ref's,
/// each further joint the difference of its link's angle in `r` and the one before (q3 =
/// phi3 - q1 - q2), so that the last links keep the angles asked for.
void joints_near(const IkSolutions& ik, std::size_t branch, const Redundancy& r,
                 std::span<const double> ref, std::vector<double>& out);

/// An arm tracking a point: its effector on `target`, links 3..n at `r`, on the branch nearest
/// `ref` (joints_near). False when unreachable or outside the joint limits (`out` may be
/// written then).
bool arm_on_point(const Arm& arm, const Vec2& target, const Redundancy& r,
                  std::span<const double> ref, std::vector<double>& out);

/// A grasp configuration of both 2-link arms at a bar pose: arm i's effector on grasp point
/// pairing[i].
struct GraspConfig {
  std::array<int, 2> pairing{0, 1};
  std::array<int, 2> elbow{+1, +1};
  std::array<std::array<double, 2>, 2> q{};  // rad, per arm {q1, q2}
};

/// All grasp configurations of two 2-link arms at a bar pose for one pairing ({0,1} or {1,0}):
/// up to 4 (elbow posture of each arm), arm 1's elbow varying slowest, +1 before -1. An arm whose
/// two postures coincide (within 1e-12 rad modulo 2 pi, at a singularity) contributes one. Joint
/// limits and collisions are not checked. Arms with other link counts give none.
std::vector<GraspConfig> grasp_configurations(const Scene& scene, const Pose& pose,
                                              std::array<int, 2> pairing);

/// The value equal to `a` modulo 2 pi that is nearest to `reference`.
double nearest_equivalent(double a, double reference);

/// The sum over both arms' joints of |b - a|, rad: how far the straight motion a -> b turns them.
double joint_travel(const Config& a, const Config& b);
/// The sum of joint_travel over a path's motions, rad.
double path_travel(std::span<const Config> path);

/// A joint value as the planners' grids hold it: for a limited joint, the value equal modulo 2 pi
/// nearest the middle of its range (a range [0, pi] holds pi, not -pi); others unchanged.
double held_joint_angle(const Arm& arm, std::size_t joint, double q);

/// Whether the values `q` of the arm's first q.size() joints are within their limits.
bool joints_within_limits(const Arm& arm, std::span<const double> q);

}  // namespace dualarm

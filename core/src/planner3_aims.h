#pragma once
// What Planner 3's transits are drawn to: per moving arm a wavefront towards its grasp point, the
// goal region a scan of C_grasp found, and for a one-arm transit the barrier it may not cross and
// the sector of the far side where its goal region lies. Internal to the core.

#include "dualarm/chain3.h"
#include "dualarm/geometry.h"
#include "dualarm/kinematics.h"
#include "dualarm/scene.h"
#include "planner3_problem.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dualarm::planner3 {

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

// Whether angle `a` lies in [lo, hi] modulo 2 pi (hi - lo at most 2 pi).
bool in_sector(double a, double lo, double hi);

// NF1 over the potential's workspace grid from `source`, with the bar at `pose` (held fixed during
// a transit) and the `barrier` (when not null) as obstacles.
std::vector<std::int32_t> wavefront(const Problem& p, const Pose& pose, const Vec2& source,
                                    const Segment* barrier);

// The sum over the moving arms of their effector's wavefront value at `c`.
double aim_value(const Problem& p, const TransitAim& aim, const Config& c,
                 std::array<ArmPoints, 2>& pts);

// Moving arm i's share of aim_value, with joints q.
double arm_aim(const Problem& p, const TransitAim& aim, std::size_t i, const std::vector<double>& q,
               ArmPoints& pts);

// The links of the barrier's arm that cut the barrier: a motion that does not pass through it
// keeps that number (a link sweeping across the barrier changes it by one), so a transit keeps
// the number its start has, and the arm can change sides only around the obstacle.
int barrier_cuts(const Problem& p, const TransitAim& aim, const Config& c);

// Whether the barrier arm's last link at `c` lies in the aim's goal sector (always without one).
bool in_goal_sector(const Problem& p, const TransitAim& aim, const Config& c);

// The configuration with each moving arm's effector on its target, its last link at the angle
// it has in `c`, on the branch nearest `c`: where a transit that has arrived ends.
bool goal_near(const Problem& p, const TransitAim& aim, const Config& c, Config& out);

// The `tries` goals of `aim` nearest `c` by joint travel (the settings' goals per transit when 0),
// nearest first.
std::vector<std::size_t> nearest_goals(const Problem& p, const TransitAim& aim, const Config& c,
                                       std::size_t tries = 0);
// How many goals the searches that try goals in turn spread over: four times the goals per transit.
std::size_t goals_spread(const Problem& p);

// Both arms moving to a grasp of the bar at `pose` with `pairing`: their targets the grasp points,
// the goals those the scan found.
TransitAim grasp_aim(const Problem& p, const Pose& pose, std::array<int, 2> pairing,
                     const Chain3Scan& scan);

// Why a one-arm transit's barrier could not be drawn: an obstacle touches the grasp point, or the
// barrier does not bound the side of the bar the arm is on.
enum class BarrierAim { Drawn, NoRoom, Unbounded };

// Arm `arm` of `m` going around `obstacle` back to its grasp point `g`: the segment from G to the
// obstacle's nearest point P is a barrier it may not cross, and a wavefront from the far side of
// the barrier (the sector about G between the barrier and the bar) draws its effector back to G.
// The goals are left to the caller's scan.
BarrierAim barrier_aim(const Problem& p, const Config& m, std::size_t arm, const Vec2& g,
                       int obstacle, TransitAim& aim);

}  // namespace dualarm::planner3

#pragma once
/// The closed chain: both arms holding the bar, moved from one configuration to another by
/// straight joint motions between waypoints solved exactly, added until each effector stays
/// within the plan format's closure tolerance (the gripper length) between them, each motion
/// checked through the validity seam.

#include "dualarm/scene.h"
#include "dualarm/validity.h"

#include <array>
#include <functional>
#include <vector>

namespace dualarm {

/// How the configuration halfway between two waypoints is solved.
enum class ChainHalfway {
  // The bar's pose interpolated; each arm tracks its grasp point (arm_on_point) with its
  // redundancy parameters interpolated, on the branch nearest its joints' interpolation and
  // within its limits. Arms of 2 to 8 links, either layer.
  BarLed,
  // For two 2-link arms whose configurations are arm 1's joints and the bar's angle to its last
  // link (Planner 2's grid): arm 1 leads (arm 2 when arm 1's halfway puts the bar out of arm 2's
  // reach) with its joints and that angle interpolated, the bar where they put it, the other arm
  // by IK on the branch nearest its joints' interpolation, its limits left to the motion test.
  // A change of arm 2's elbow branch is crossed through its straight posture (the glue), and a
  // waypoint drawn back keeps each arm's elbow.
  ArmLed,
  // ClosedChain::solver: the caller's model of its grasps (Planner 1's elbow points, so that the
  // halfway configurations are computed as its grid's are).
  Custom,
};

/// Whether the last waypoint of a motion is drawn back (drawn_back) or exact.
enum class ChainEnd { DrawnBack, Exact };

struct ClosedChainSettings {
  ChainHalfway halfway = ChainHalfway::BarLed;
  // Waypoints are added until the straight motion between two strays from closure by at most
  // this fraction of the gripper length, so that the samples between stay within it and the last
  // links keep clear of the bar.
  double closure_fraction = 0.4;
  int max_densify_depth = 14;  // halvings of one motion towards closure
  int max_refine_depth = 12;   // halvings of a motion found blocked
  // Each motion tested by Validity::is_motion_free (a blocked one refined, then refused); false
  // leaves the motions to the caller's own proof and the checker.
  bool check_motions = true;
  // A motion still open at max_densify_depth, or whose halfway has no solution, is refused;
  // false keeps it as it is, for the checker to judge.
  bool refuse_open = true;
  // Waypoints drawn back from their grasp points (drawn_back); false keeps every waypoint exact,
  // for arms above the bar, whose last links cannot cross it.
  bool draw_back = true;
};

/// The largest distance between an effector and its grasp point (arm i holds pairing[i]) along
/// the straight motion a -> b, at a quarter, half and three quarters of the way.
double closure_deviation(const Scene& scene, const Config& a, const Config& b,
                         std::array<int, 2> pairing);

/// The bar's pose halfway between a's and b's, each coordinate by std::lerp.
Pose halfway_pose(const Config& a, const Config& b);

/// The closed chain of one pairing: arm i holds grasp point pairing[i]. Configurations given to
/// it have the effectors on their grasp points and their joints unwrapped near each other.
struct ClosedChain {
  // ChainHalfway::Custom: the configuration halfway between a and b, or false when none
  using Solver = std::function<bool(const Config& a, const Config& b, Config& mid)>;

  const Scene& scene;
  const Validity& validity;
  std::array<int, 2> pairing{0, 1};
  ClosedChainSettings settings{};
  Solver solver{};

  /// Appends the motion from out.back() to `to`: waypoints until `to` (drawn back unless `end`
  /// is Exact) that keep closure and, with check_motions, are free, a blocked step halved while
  /// its halfway is free. False when refused, with `out` as it may have grown.
  bool append(const Config& to, std::vector<Config>& out, ChainEnd end = ChainEnd::DrawnBack) const;
  /// Whether the motion from `from` (a waypoint, drawn back or exact) to `to` is possible:
  /// append into `scratch`, which starts at `from`.
  bool step_free(const Config& from, const Config& to, std::vector<Config>& scratch) const;

  /// The configuration halfway between a and b by settings.halfway, the effectors exact.
  bool halfway(const Config& a, const Config& b, Config& mid) const;
  /// `c` with each effector drawn back along its last link by three quarters of the checker's
  /// tolerance at waypoints (grasp_tolerance), so that the stray of the straight motion to the
  /// next waypoint (which grows with the square of the step) must first cover that gap before a
  /// thin last link crosses the bar. An arm whose drawn-back posture is out of reach or of its
  /// limits stays exact.
  Config drawn_back(const Config& c) const;

 private:
  bool append_from(const Config& exact, std::vector<Config>& out, int depth, bool back) const;
  bool halfway_arm_led(const Config& a, const Config& b, std::size_t lead, Config& mid) const;
  bool through_glue(const Config& a, const Config& b, Config& out) const;
};

}  // namespace dualarm

#include "planner1_assembly.h"

#include "dualarm/closed_chain.h"
#include "dualarm/geometry.h"
#include "dualarm/kinematics.h"
#include "dualarm/transit.h"
#include "planner_run.h"

#include <array>
#include <cstddef>
#include <utility>

namespace dualarm::planner1 {
namespace {

// The closed chain of a grasp type along the bar path: its halfway configurations from the
// type's elbow points (grasp_joints), as the grid's are. Its motions are not tested: the grid's
// steps are proven free by the arms' clearance (motion_clear), the arms above cannot touch the
// bar (so nothing is drawn back), and the checker certifies the plan.
ClosedChain transfer_chain(const Scene& scene, const ArmsModel& m, const Validity& validity,
                           int type) {
  ClosedChainSettings settings;
  settings.halfway = ChainHalfway::Custom;
  // a quarter of the gripper length, leaving room for the checker's own sampling between
  settings.closure_fraction = 0.25;
  settings.max_densify_depth = 8;  // at most 2^8 pieces per grid step
  settings.check_motions = false;
  settings.refuse_open = false;
  settings.draw_back = false;
  auto solve = [&m, type](const Config& a, const Config& b, Config& mid) {
    const Pose pose = halfway_pose(a, b);
    GraspSet set;
    compute_grasp_set(m, pose, set);
    const std::size_t j0 = static_cast<std::size_t>(held_point(type, 0));
    const std::size_t j1 = static_cast<std::size_t>(held_point(type, 1));
    if (!set.reachable[0][j0] || !set.reachable[1][j1]) return false;
    const ArmJoints qa = joints_of(a);
    mid = make_config(grasp_joints(m, set, type, &qa), pose);
    return true;
  };
  return {scene, validity, pairing_of(type), settings, solve};
}

// Appends the segments one after another, each from where the arms are.
class Builder {
 public:
  Builder(const Scene& scene, const ArmsModel& arms, const Validity& validity,
          const Planner1Settings& settings, PlanContext& context,
          std::vector<PlanSegment>& segments, Assembly& result)
      : scene_(scene),
        arms_(arms),
        validity_(validity),
        context_(context),
        segments_(segments),
        result_(result),
        transit_(detail::transit_settings(settings)),
        arms_now_(scene.start) {}

  // Where the arms are, joint values as reached.
  const Config& arms_now() const { return arms_now_; }

  // Moves the arms from arms_now to `to` (bar fixed), appending a transit segment; false, with
  // the failure noted, when no transit is found.
  bool transit(Config to, std::array<bool, 2> moving, int held_type, const Switch& what,
               const char* purpose) {
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t k = 0; k < 2; ++k) {
        to.arms[i][k] = moving[i] ? nearest_equivalent(to.arms[i][k], arms_now_.arms[i][k])
                                  : arms_now_.arms[i][k];
      }
    }
    to.object = arms_now_.object;
    if (detail::same_joints(arms_now_, to)) return true;
    transit_.moving = moving;
    const TransitResult r = plan_transit(validity_, arms_now_, to, transit_, context_);
    result_.expansions += r.expanded;
    if (!r.found) {
      result_.failed = what;
      result_.purpose = purpose;
      result_.failed_at = to.object;
      result_.failed_expansions = r.expanded;
      return false;
    }
    PlanSegment seg;
    seg.kind = moving[0] && moving[1] ? SegmentKind::TwoArmTransit : SegmentKind::OneArmTransit;
    if (seg.kind == SegmentKind::OneArmTransit) {
      seg.arm = moving[0] ? 0 : 1;
      seg.pairing = pairing_of(held_type);
    }
    seg.waypoints = r.waypoints;
    seg.waypoints.front() = arms_now_;
    arms_now_ = seg.waypoints.back();
    segments_.push_back(std::move(seg));
    return true;
  }

  // The transfer along `run`, joints unwrapped along it.
  void transfer(const Run& run, const std::vector<Pose>& poses, const std::vector<GraspSet>& sets) {
    PlanSegment seg;
    seg.kind = SegmentKind::Transfer;
    seg.pairing = pairing_of(run.type);
    seg.waypoints.push_back(arms_now_);
    const ClosedChain chain = transfer_chain(scene_, arms_, validity_, run.type);
    for (int i = run.from + 1; i <= run.to; ++i) {
      const ArmJoints ref = joints_of(seg.waypoints.back());
      const std::size_t ii = static_cast<std::size_t>(i);
      const Config c = make_config(grasp_joints(arms_, sets[ii], run.type, &ref), poses[ii]);
      chain.append(c, seg.waypoints);  // never refused: refuse_open and check_motions are off
    }
    arms_now_ = seg.waypoints.back();
    segments_.push_back(std::move(seg));
  }

 private:
  const Scene& scene_;
  const ArmsModel& arms_;
  const Validity& validity_;
  PlanContext& context_;
  std::vector<PlanSegment>& segments_;
  Assembly& result_;
  TransitSettings transit_;
  Config arms_now_;
};

}  // namespace

Assembly assemble(const Scene& scene, const ArmsModel& arms, const Validity& validity,
                  const std::vector<Pose>& poses, const std::vector<GraspSet>& sets,
                  const std::vector<Run>& runs, const Planner1Settings& settings,
                  PlanContext& context, std::vector<PlanSegment>& segments) {
  Assembly result;
  Builder build(scene, arms, validity, settings, context, segments, result);
  int previous_type = -1;
  for (const Run& run : runs) {
    const std::size_t from = static_cast<std::size_t>(run.from);
    const ArmJoints here = joints_of(build.arms_now());
    const Config grasp = make_config(grasp_joints(arms, sets[from], run.type, &here), poses[from]);
    // one arm's transit when only its elbow changes
    std::array<bool, 2> moving{true, true};
    if (previous_type >= 0 && pairing_bit(previous_type) == pairing_bit(run.type)) {
      for (int i = 0; i < 2; ++i) {
        moving[static_cast<std::size_t>(i)] = elbow_bit(previous_type, i) != elbow_bit(run.type, i);
      }
    }
    const bool one_arm = moving[0] != moving[1];
    const Switch what{run.from, previous_type, run.type};
    if (!build.transit(grasp, one_arm ? moving : std::array<bool, 2>{true, true}, run.type, what,
                       previous_type < 0 ? "to the first grasp" : "for a regrasp")) {
      return result;
    }
    build.transfer(run, poses, sets);
    previous_type = run.type;
  }
  const Switch last{runs.back().to, previous_type, -1};
  result.ok = build.transit(scene.goal, {true, true}, 0, last, "to the goal configuration");
  return result;
}

}  // namespace dualarm::planner1

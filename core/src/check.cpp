#include "dualarm/check.h"

#include "dualarm/collision.h"
#include "dualarm/geometry.h"
#include "dualarm/kinematics.h"
#include "dualarm/validity.h"

#include "text.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <utility>

namespace dualarm {
namespace {

constexpr double kEndpointTol = 1e-6;  // rad or m: first and last waypoint
constexpr double kFixedTol = 1e-9;     // rad or m: continuity, fixed bar, fixed arm

using StretchKey = std::array<int, 6>;

// A stretch of consecutive failures of one rule with the same key (bodies, arm, joint) is
// reported once, at its first sample.
struct Stretch {
  bool open = false;
  StretchKey key{};
};

struct CheckRun {
  const Scene& scene;
  const Plan& plan;
  const CheckSettings& settings;
  std::size_t max_violations = 1;
  Validity validity;
  double grasp_tol = 0.0;    // m, effector to grasp point at a waypoint
  double closure_tol = 0.0;  // m, effector to grasp point between waypoints
  double travel_step = 0.0;  // m, largest travel of any point between two samples
  CheckReport report{};
  // scratch reused by every sample so that the inner loop allocates nothing
  Config sample{};
  std::array<ArmPoints, 2> points{};
  Stretch collision{};
  Stretch joint_limit{};
  Stretch holding{};
  std::array<Stretch, 2> closure{};
};

using detail::number_text;

std::string arm_name(const Scene& scene, int i) {
  const std::string& name = scene.arms[static_cast<std::size_t>(i)].name;
  return name.empty() ? "arm " + std::to_string(i + 1) : "arm '" + name + "'";
}

std::string grasp_name(int g) {
  return "grasp point G" + std::to_string(g + 1);
}

std::string segment_name(const Plan& plan, int s) {
  return "segment " + std::to_string(s) + " (" +
         to_string(plan.segments[static_cast<std::size_t>(s)].kind) + ")";
}

// "at waypoint 3" or "between waypoints 3 and 4 (t = 0.25)".
std::string where(int waypoint, double t) {
  if (t == 0.0) return "at waypoint " + std::to_string(waypoint);
  return "between waypoints " + std::to_string(waypoint) + " and " + std::to_string(waypoint + 1) +
         " (t = " + number_text(t) + ")";
}

bool full(const CheckRun& run) {
  return run.report.violations.size() >= run.max_violations;
}

void add(CheckRun& run, const char* rule, int segment, int waypoint, double t,
         std::string message) {
  run.report.violations.push_back({rule, segment, waypoint, t, std::move(message)});
}

// True when a failure with `key` begins a new stretch, i.e. must be reported.
bool begins_stretch(Stretch& stretch, const StretchKey& key) {
  const bool fresh = !stretch.open || stretch.key != key;
  stretch.open = true;
  stretch.key = key;
  return fresh;
}

bool is_permutation_01(const std::array<int, 2>& p) {
  return (p[0] == 0 && p[1] == 1) || (p[0] == 1 && p[1] == 0);
}

bool same_config(const Config& a, const Config& b) {
  return a.arms == b.arms && a.object.x == b.object.x && a.object.y == b.object.y &&
         a.object.theta == b.object.theta;
}

// One value (in `unit`) against its reference; `wrap` compares modulo 2 pi. Empty when within
// `tol`.
std::optional<std::string> value_difference(const std::string& what, const char* unit, double got,
                                            double want, double tol, bool wrap,
                                            const std::string& ref_name, const char* note = "") {
  const double d = wrap ? wrap_angle(got - want) : got - want;
  if (std::abs(d) <= tol) return std::nullopt;
  const std::string u = std::string(" ") + unit;
  return what + " is " + number_text(got) + u + " but " + ref_name + " has " + number_text(want) +
         u + " (difference " + number_text(std::abs(d)) + u + (wrap ? " modulo 2 pi" : "") + note +
         ", tolerance " + number_text(tol) + u + ")";
}

std::optional<std::string> pose_difference(const Pose& got, const Pose& want, double tol,
                                           bool modular, const std::string& ref_name) {
  if (auto d = value_difference("the bar's x", "m", got.x, want.x, tol, false, ref_name)) return d;
  if (auto d = value_difference("the bar's y", "m", got.y, want.y, tol, false, ref_name)) return d;
  return value_difference("the bar's theta", "rad", got.theta, want.theta, tol, modular, ref_name);
}

std::optional<std::string> arm_difference(const Scene& scene, int i, const Config& got,
                                          const Config& want, double tol, bool modular,
                                          const std::string& ref_name) {
  const Arm& arm = scene.arms[static_cast<std::size_t>(i)];
  const auto& q = got.arms[static_cast<std::size_t>(i)];
  const auto& r = want.arms[static_cast<std::size_t>(i)];
  for (std::size_t j = 0; j < q.size(); ++j) {
    const bool limited = j < arm.limits.size() && arm.limits[j].limited;
    const std::string what = arm_name(scene, i) + " joint " + std::to_string(j + 1);
    const char* note = modular && limited ? ", a joint with limits does not wrap" : "";
    if (auto d =
            value_difference(what, "rad", q[j], r[j], tol, modular && !limited, ref_name, note)) {
      return d;
    }
  }
  return std::nullopt;
}

// The first value of `got` farther than `tol` from `want`, described for a person. `modular`
// compares theta and the joints without stop modulo 2 pi, as the spec allows at start and goal.
std::optional<std::string> config_difference(const Scene& scene, const Config& got,
                                             const Config& want, double tol, bool modular,
                                             const std::string& ref_name) {
  for (int i = 0; i < 2; ++i) {
    if (auto d = arm_difference(scene, i, got, want, tol, modular, ref_name)) return d;
  }
  return pose_difference(got.object, want.object, tol, modular, ref_name);
}

// The planners sample motions through the same function, at the checker's density.
SamplingSettings sampling(const CheckSettings& settings) {
  return {settings.joint_step_rad, settings.travel_step_fraction};
}

void interpolate(const Config& a, const Config& b, double t, Config& out) {
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < a.arms[i].size(); ++j) {
      out.arms[i][j] = std::lerp(a.arms[i][j], b.arms[i][j], t);
    }
  }
  out.object.x = std::lerp(a.object.x, b.object.x, t);
  out.object.y = std::lerp(a.object.y, b.object.y, t);
  out.object.theta = std::lerp(a.object.theta, b.object.theta, t);
}

void compute_points(CheckRun& run, const Config& c) {
  for (std::size_t i = 0; i < 2; ++i)
    forward_kinematics(run.scene.arms[i], c.arms[i], run.points[i]);
}

double grasp_distance(const CheckRun& run, int arm, const Pose& pose, int g) {
  return (run.points[static_cast<std::size_t>(arm)].effector() -
          grasp_point(run.scene.object, pose, g))
      .norm();
}

bool finite_config(const Config& c) {
  for (const auto& q : c.arms) {
    for (double v : q) {
      if (!std::isfinite(v)) return false;
    }
  }
  return std::isfinite(c.object.x) && std::isfinite(c.object.y) && std::isfinite(c.object.theta);
}

// The scene is the reader's, but a hand-built one must not make the sampling crash or hang.
void check_scene_shape(CheckRun& run) {
  const Scene& scene = run.scene;
  for (int i = 0; i < 2 && !full(run); ++i) {
    const Arm& arm = scene.arms[static_cast<std::size_t>(i)];
    const std::size_t n = arm.links.size();
    if (n < 1 || n > static_cast<std::size_t>(kMaxLinks)) {
      add(run, "structure", -1, -1, 0.0,
          "the scene's " + arm_name(scene, i) + " has " + std::to_string(n) +
              " links; the checker handles 1 to " + std::to_string(kMaxLinks));
    } else if ((!arm.limits.empty() && arm.limits.size() != n) ||
               scene.start.arms[static_cast<std::size_t>(i)].size() != n ||
               scene.goal.arms[static_cast<std::size_t>(i)].size() != n) {
      add(run, "structure", -1, -1, 0.0,
          "the scene's " + arm_name(scene, i) +
              " has joint limits, start or goal values that do not match its " + std::to_string(n) +
              " links");
    }
  }
  if (!full(run) && !(run.travel_step > 0.0 && std::isfinite(run.travel_step))) {
    add(run, "structure", -1, -1, 0.0,
        "the scene's workspace has no extent, so the sampling step (a fraction of its diagonal) "
        "is " +
            number_text(run.travel_step) + " m");
  }
}

// Everything the motion checks rely on; a plan failing any of it gets only these violations.
void check_structure(CheckRun& run) {
  const Scene& scene = run.scene;
  const Plan& plan = run.plan;
  check_scene_shape(run);
  if (!run.report.violations.empty()) return;
  if (plan.segments.empty()) {
    add(run, "structure", -1, -1, 0.0, "the plan is solved but has no segments");
    return;
  }
  for (int s = 0; s < static_cast<int>(plan.segments.size()) && !full(run); ++s) {
    const PlanSegment& seg = plan.segments[static_cast<std::size_t>(s)];
    const std::string name = segment_name(plan, s);
    if (seg.kind != SegmentKind::TwoArmTransit && !is_permutation_01(seg.pairing)) {
      add(run, "structure", s, -1, 0.0,
          name + " has pairing [" + std::to_string(seg.pairing[0]) + ", " +
              std::to_string(seg.pairing[1]) + "], which is not [0, 1] or [1, 0]");
    }
    if (seg.kind == SegmentKind::OneArmTransit && seg.arm != 0 && seg.arm != 1 && !full(run)) {
      add(run, "structure", s, -1, 0.0,
          name + " moves arm " + std::to_string(seg.arm) + "; the arm index must be 0 or 1");
    }
    if (seg.waypoints.size() < 2 && !full(run)) {
      add(run, "structure", s, -1, 0.0,
          name + " has " + std::to_string(seg.waypoints.size()) +
              " waypoint(s); a segment needs at least 2");
    }
    bool readable = true;  // every waypoint of the segment has the right shape and finite values
    for (int w = 0; w < static_cast<int>(seg.waypoints.size()) && !full(run); ++w) {
      const Config& c = seg.waypoints[static_cast<std::size_t>(w)];
      for (int i = 0; i < 2 && !full(run); ++i) {
        const std::size_t have = c.arms[static_cast<std::size_t>(i)].size();
        const std::size_t want = scene.arms[static_cast<std::size_t>(i)].links.size();
        if (have != want) {
          readable = false;
          add(run, "structure", s, w, 0.0,
              name + " waypoint " + std::to_string(w) + " gives " + std::to_string(have) +
                  " joint values for " + arm_name(scene, i) + ", which has " +
                  std::to_string(want) + " joints");
        }
      }
      if (!finite_config(c) && !full(run)) {
        readable = false;
        add(run, "structure", s, w, 0.0,
            name + " waypoint " + std::to_string(w) + " holds a value that is not finite");
      }
    }
    // a motion too long to sample would hang the checker
    for (int w = 0; readable && w + 1 < static_cast<int>(seg.waypoints.size()) && !full(run); ++w) {
      const double steps = motion_steps_unbounded(
          run.scene, seg.waypoints[static_cast<std::size_t>(w)],
          seg.waypoints[static_cast<std::size_t>(w) + 1], sampling(run.settings));
      if (!(steps <= static_cast<double>(run.settings.max_samples_per_motion))) {
        add(run, "structure", s, w, 0.0,
            name + " moves from waypoint " + std::to_string(w) + " to " + std::to_string(w + 1) +
                " in one straight motion that needs " + number_text(steps) +
                " samples (more than " + std::to_string(run.settings.max_samples_per_motion) + ")");
      }
    }
  }
}

// `who` names the effector for the message: "the effector of arm 'left' ".
void check_grasp_at_waypoint(CheckRun& run, const char* rule, Stretch& stretch, int s, int w,
                             int arm, int g, const Pose& pose, const std::string& who) {
  const double d = grasp_distance(run, arm, pose, g);
  if (d <= run.grasp_tol) {
    stretch.open = false;
    return;
  }
  if (!begins_stretch(stretch, {arm, g, 0, 0, 0, 0})) return;
  add(run, rule, s, w, 0.0,
      segment_name(run.plan, s) + " waypoint " + std::to_string(w) + ": " + who + "is " +
          number_text(d) + " m from " + grasp_name(g) + " (tolerance " +
          number_text(run.grasp_tol) +
          " m, the least of 1e-6 of the workspace diagonal and 1e-4 m)");
}

// The rules that hold at waypoint w of segment s (start, continuity, fixed bar, grasps, goal).
void check_waypoint(CheckRun& run, int s, int w, bool& bar_moved) {
  const Scene& scene = run.scene;
  const Plan& plan = run.plan;
  const PlanSegment& seg = plan.segments[static_cast<std::size_t>(s)];
  const Config& c = seg.waypoints[static_cast<std::size_t>(w)];
  const int last_w = static_cast<int>(seg.waypoints.size()) - 1;
  const int last_s = static_cast<int>(plan.segments.size()) - 1;

  if (s == 0 && w == 0) {
    if (auto d =
            config_difference(scene, c, scene.start, kEndpointTol, true, "the scene's start")) {
      add(run, "start", s, w, 0.0, "the first waypoint is not the scene's start: " + *d);
      if (full(run)) return;
    }
  }
  if (s > 0 && w == 0) {
    const Config& prev = plan.segments[static_cast<std::size_t>(s) - 1].waypoints.back();
    const std::string ref = "segment " + std::to_string(s - 1) + "'s last waypoint";
    if (auto d = config_difference(scene, c, prev, kFixedTol, false, ref)) {
      add(run, "continuity", s, w, 0.0,
          segment_name(plan, s) + " does not begin where the one before ended: " + *d);
      if (full(run)) return;
    }
  }
  if (seg.kind != SegmentKind::Transfer && w > 0 && !bar_moved) {
    if (auto d =
            pose_difference(c.object, seg.waypoints[0].object, kFixedTol, false, "waypoint 0")) {
      bar_moved = true;
      add(run, "bar-moves", s, w, 0.0,
          "the bar moves in " + segment_name(plan, s) + ", and only a transfer may move it: " + *d);
      if (full(run)) return;
    }
  }

  if (seg.kind == SegmentKind::Transfer) {
    compute_points(run, c);
    for (int i = 0; i < 2 && !full(run); ++i) {
      check_grasp_at_waypoint(run, "closure", run.closure[static_cast<std::size_t>(i)], s, w, i,
                              seg.pairing[static_cast<std::size_t>(i)], c.object,
                              "the effector of " + arm_name(scene, i) + " ");
    }
  } else if (seg.kind == SegmentKind::OneArmTransit) {
    compute_points(run, c);
    const int mover = seg.arm;
    const int holder = 1 - mover;
    std::optional<std::string> moved;
    if (w > 0) {
      moved = arm_difference(scene, holder, c, seg.waypoints[0], kFixedTol, false, "waypoint 0");
    }
    if (moved) {
      if (begins_stretch(run.holding, {holder, -1, 0, 0, 0, 0})) {
        add(run, "holding-arm", s, w, 0.0,
            "in " + segment_name(plan, s) + " the holding arm must stay fixed: " + *moved);
      }
    } else {
      check_grasp_at_waypoint(run, "holding-arm", run.holding, s, w, holder,
                              seg.pairing[static_cast<std::size_t>(holder)], c.object,
                              "the effector of the holding " + arm_name(scene, holder) + " ");
    }
    if ((w == 0 || w == last_w) && !full(run)) {
      Stretch once{};  // the moving arm's two ends are separate checks
      check_grasp_at_waypoint(run, "holding-arm", once, s, w, mover,
                              seg.pairing[static_cast<std::size_t>(mover)], c.object,
                              "the moving " + arm_name(scene, mover) + " must " +
                                  (w == 0 ? "start" : "end") +
                                  " on its grasp point, but its effector ");
    }
  }
  if (full(run)) return;

  if (s == last_s && w == last_w) {
    if (auto d = config_difference(scene, c, scene.goal, kEndpointTol, true, "the scene's goal")) {
      add(run, "goal", s, w, 0.0, "the last waypoint is not the scene's goal: " + *d);
    }
  }
}

StretchKey collision_key(const CollisionResult& r) {
  return {static_cast<int>(r.a.kind), r.a.arm, r.a.index,
          static_cast<int>(r.b.kind), r.b.arm, r.b.index};
}

// Joint limits at waypoint w of segment s: the straight motion between two waypoints within
// the stops stays within them, so the waypoints decide for the whole path.
void check_limits(CheckRun& run, int s, int w) {
  const Scene& scene = run.scene;
  const Config& c =
      run.plan.segments[static_cast<std::size_t>(s)].waypoints[static_cast<std::size_t>(w)];
  int arm = -1;
  int joint = -1;
  if (within_joint_limits(scene, c, &arm, &joint)) {
    run.joint_limit.open = false;
    return;
  }
  if (!begins_stretch(run.joint_limit, {arm, joint, 0, 0, 0, 0})) return;
  const JointLimit& lim =
      scene.arms[static_cast<std::size_t>(arm)].limits[static_cast<std::size_t>(joint)];
  add(run, "joint-limit", s, w, 0.0,
      segment_name(run.plan, s) + " " + where(w, 0.0) + ": " + arm_name(scene, arm) + " joint " +
          std::to_string(joint + 1) + " is " +
          number_text(c.arms[static_cast<std::size_t>(arm)][static_cast<std::size_t>(joint)]) +
          " rad, outside its limits [" + number_text(lim.lo) + ", " + number_text(lim.hi) +
          "] rad");
}

// The first sample k / n (of the spec's density, k from `k0`) before `t_hit` that collides, or
// t_hit itself: a collision the proof found is reported where the motion first meets it.
double first_collision(CheckRun& run, const Config& a, const Config& b, long k0, double t_hit,
                       CollisionResult& r) {
  const long n = motion_steps(run.scene, a, b, sampling(run.settings));
  for (long k = k0; k <= n; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(n);
    if (!(t < t_hit)) break;
    interpolate(a, b, t, run.sample);
    compute_points(run, run.sample);
    ++run.report.samples;
    if (const CollisionResult here = run.validity.first_collision(run.points, run.sample.object);
        !here.free) {
      r = here;
      return t;
    }
  }
  return t_hit;
}

// Rule 6 on the whole straight motion from waypoint w to w+1 of segment s, by the validity seam's
// proof: a collision is reported where it begins, a stretch that cannot be proven free as such.
void check_motion_collision(CheckRun& run, int s, int w, bool test_first) {
  const Scene& scene = run.scene;
  const PlanSegment& seg = run.plan.segments[static_cast<std::size_t>(s)];
  const Config& a = seg.waypoints[static_cast<std::size_t>(w)];
  const Config& b = seg.waypoints[static_cast<std::size_t>(w) + 1];
  const std::function<bool()>* keep_going =
      run.settings.keep_going ? &run.settings.keep_going : nullptr;
  const MotionProof proof = run.validity.prove_motion(a, b, keep_going);
  run.report.samples += proof.evaluations;
  switch (proof.verdict) {
    case MotionVerdict::Free:
      run.collision.open = false;
      return;
    case MotionVerdict::Stopped:
      run.report.stopped = true;
      return;
    case MotionVerdict::Collides: {
      CollisionResult r = proof.pair;
      double t = proof.t;
      // the shared first waypoint was tested as the previous motion's end
      if (t > 0.0) t = first_collision(run, a, b, test_first ? 0 : 1, t, r);
      const bool at_end = t == 1.0;
      const int at_w = at_end ? w + 1 : w;
      const double at_t = at_end ? 0.0 : t;
      if (begins_stretch(run.collision, collision_key(r))) {
        add(run, "collision", s, at_w, at_t,
            segment_name(run.plan, s) + " " + where(at_w, at_t) + ": " +
                describe_collision(scene, r) + " collide (they come within " +
                number_text(kContactEpsilon) + " m)");
      }
      // a stretch goes on into the next motion only when this one ends colliding
      interpolate(a, b, 1.0, run.sample);
      compute_points(run, run.sample);
      const CollisionResult end = run.validity.first_collision(run.points, run.sample.object);
      run.collision.open = !end.free && collision_key(end) == run.collision.key;
      return;
    }
    case MotionVerdict::NotProven:
      run.collision.open = false;
      add(run, "collision", s, w, proof.t,
          segment_name(run.plan, s) + " between waypoints " + std::to_string(w) + " and " +
              std::to_string(w + 1) + " (t = " + number_text(proof.t) + " to " +
              number_text(proof.t_end) + "): not proven free of collision: the clearance of " +
              kClearanceNames[static_cast<std::size_t>(proof.group)] + " is " +
              number_text(proof.clearance_m) +
              " m at the ends of that stretch, less than the travel of " +
              "its bodies over it (the proof refuses a stretch unproven below " +
              number_text(run.validity.proof.min_travel_m) + " m of travel or after " +
              std::to_string(run.validity.proof.max_evaluations) + " configurations)");
      return;
  }
}

// Rule 3 between the waypoints of a transfer, sampled at the spec's density (the waypoints
// themselves are held to the stricter waypoint tolerance by check_waypoint).
void check_motion_closure(CheckRun& run, int s, int w) {
  const Scene& scene = run.scene;
  const PlanSegment& seg = run.plan.segments[static_cast<std::size_t>(s)];
  const Config& a = seg.waypoints[static_cast<std::size_t>(w)];
  const Config& b = seg.waypoints[static_cast<std::size_t>(w) + 1];
  const long n = motion_steps(scene, a, b, sampling(run.settings));
  std::array<bool, 2> done{false, false};
  for (long k = 1; k < n && !(done[0] && done[1]); ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(n);
    interpolate(a, b, t, run.sample);
    compute_points(run, run.sample);
    for (std::size_t i = 0; i < 2; ++i) {
      if (done[i]) continue;
      const int g = seg.pairing[i];
      const double d = grasp_distance(run, static_cast<int>(i), run.sample.object, g);
      // a passing sample does not end a stretch opened at a waypoint by the stricter rule
      if (d <= run.closure_tol ||
          !begins_stretch(run.closure[i], {static_cast<int>(i), g, 0, 0, 0, 0}))
        continue;
      add(run, "closure", s, w, t,
          segment_name(run.plan, s) + " " + where(w, t) + ": " + "the effector of " +
              arm_name(scene, static_cast<int>(i)) + " is " + number_text(d) + " m from " +
              grasp_name(g) + " (tolerance " + number_text(run.closure_tol) +
              " m, the gripper length)");
      done[i] = true;
      if (full(run)) return;
    }
  }
}

// The rules that hold along the straight motion from waypoint w to w+1 of segment s: joint
// limits, collisions and, in a transfer, closure. `test_first` also tests waypoint w's limits.
void check_motion(CheckRun& run, int s, int w, bool test_first) {
  if (test_first) check_limits(run, s, w);
  if (full(run)) return;
  const std::size_t first = run.report.violations.size();
  check_motion_collision(run, s, w, test_first);
  if (!full(run) && !run.report.stopped &&
      run.plan.segments[static_cast<std::size_t>(s)].kind == SegmentKind::Transfer) {
    check_motion_closure(run, s, w);
  }
  if (!full(run)) check_limits(run, s, w + 1);
  // the motion's violations in path order
  std::stable_sort(run.report.violations.begin() + static_cast<std::ptrdiff_t>(first),
                   run.report.violations.end(), [](const Violation& x, const Violation& y) {
                     return std::pair(x.waypoint, x.t) < std::pair(y.waypoint, y.t);
                   });
}

void check_path(CheckRun& run) {
  const Plan& plan = run.plan;
  for (int s = 0; s < static_cast<int>(plan.segments.size()); ++s) {
    const PlanSegment& seg = plan.segments[static_cast<std::size_t>(s)];
    // stretches do not run across segments
    run.collision = {};
    run.joint_limit = {};
    run.holding = {};
    run.closure = {};
    bool bar_moved = false;
    for (int w = 0; w < static_cast<int>(seg.waypoints.size()); ++w) {
      check_waypoint(run, s, w, bar_moved);
      if (full(run)) return;
      if (w + 1 == static_cast<int>(seg.waypoints.size())) break;
      // the shared first waypoint was already tested as the previous segment's last
      const bool test_first =
          w == 0 &&
          (s == 0 || !same_config(seg.waypoints[0],
                                  plan.segments[static_cast<std::size_t>(s) - 1].waypoints.back()));
      if (run.settings.keep_going && !run.settings.keep_going()) {
        run.report.stopped = true;
        return;
      }
      check_motion(run, s, w, test_first);
      if (full(run) || run.report.stopped) return;
    }
  }
}

}  // namespace

CheckReport check_plan(const Scene& scene, const Plan& plan, const CheckSettings& settings) {
  assert(settings.joint_step_rad > 0.0 && settings.travel_step_fraction > 0.0);
  CheckRun run{scene, plan, settings, 1, Validity(scene, sampling(settings), settings.proof)};
  run.max_violations = static_cast<std::size_t>(std::max(1, settings.max_violations));

  if (plan.status != PlanStatus::Solved) {
    add(run, "status", -1, -1, 0.0,
        std::string("the plan's status is '") + to_string(plan.status) +
            "', not 'solved': only a solved plan can be certified");
    return run.report;
  }

  run.travel_step = settings.travel_step_fraction * scene.diagonal();
  check_structure(run);
  if (!run.report.violations.empty()) return run.report;

  run.grasp_tol = grasp_tolerance(scene);
  run.closure_tol = gripper_length(scene);
  for (std::size_t i = 0; i < 2; ++i) {
    run.sample.arms[i].assign(scene.arms[i].links.size(), 0.0);
    run.points[i].n = static_cast<int>(scene.arms[i].links.size());
  }
  check_path(run);
  run.report.valid = run.report.violations.empty() && !run.report.stopped;
  return run.report;
}

std::string violation_place(const Violation& v, const std::string& whole) {
  if (v.segment < 0) return whole;
  std::string place = "segment " + std::to_string(v.segment);
  if (v.waypoint < 0) return place;
  char t[32];
  std::snprintf(t, sizeof t, "%.2f", v.t);
  return place + ", waypoint " + std::to_string(v.waypoint) + " (t=" + t + ")";
}

}  // namespace dualarm

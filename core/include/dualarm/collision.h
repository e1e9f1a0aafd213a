#pragma once
/// The collision model of `dualarm-scene/1`: one exact query per configuration.

#include "dualarm/kinematics.h"
#include "dualarm/scene.h"

#include <string>
#include <vector>

namespace dualarm {

enum class BodyKind { None, Link, Bar, Obstacle, Wall };

/// One body of the scene: arm `arm`'s link `index`, the bar, obstacle `index`, or the wall.
struct BodyRef {
  BodyKind kind = BodyKind::None;
  int arm = -1;    // for links: 0 or 1
  int index = -1;  // link index (0-based) or obstacle index
};

/// Answer of a configuration query: free, or the first colliding pair found.
struct CollisionResult {
  bool free = true;
  BodyRef a{};
  BodyRef b{};
};

/// Precomputed per scene (boxes, tip lengths) so that queries allocate nothing.
struct CollisionModel {
  const Scene* scene = nullptr;
  std::array<double, 2> tip_exempt{};  // m, of each arm's last link, exempt from the bar
  Aabb obstacles_box{};                // box of all obstacles
  std::vector<Aabb> obstacle_boxes;    // one per obstacle, computed from its polygon
};

CollisionModel make_collision_model(const Scene& scene);

/// Is configuration `c` free of every collision the spec lists for the scene's `arms_layer`?
/// Joint limits are not checked here (see `within_joint_limits`). Pairs are tested in a fixed
/// order and the first colliding one is reported: bar-wall, bar-obstacles; then, in layer "same",
/// for arm 1 then arm 2, each link against the wall, the obstacles and the bar; last, every link of
/// arm 1 against every link of arm 2. Two bodies collide when they come within kContactEpsilon of
/// each other (the wall too: a body touching the workspace's boundary collides), and the last
/// radius_arm + radius_object + gripper_length of a last link is exempt from the bar.
/// The model's scene must outlive it.
CollisionResult check_collision(const CollisionModel& model, const Config& c);
/// The same with the arms' joint points already computed.
CollisionResult check_collision(const CollisionModel& model, const std::array<ArmPoints, 2>& arms,
                                const Pose& object);

/// The same with the bar's segment given (bar_segment of the pose, the same bits), and, when
/// `bar_known_free`, its pairs with the wall and the obstacles already found free (by
/// check_bar_collision with margin 0): for callers that test many arms at one bar pose.
/// `arm1_known_clear` skips arm 1's links against the wall and the obstacles too (layer "same"),
/// for callers that have found them clear with arm_clear_of_scene.
CollisionResult check_collision(const CollisionModel& model, const std::array<ArmPoints, 2>& arms,
                                const Segment& bar, bool bar_known_free,
                                bool arm1_known_clear = false);

/// Whether arm `arm`'s links at `points` are clear of the wall and the obstacles: their pairs of
/// check_collision, which hold in both layers' sense for layer "same".
bool arm_clear_of_scene(const CollisionModel& model, int arm, const ArmPoints& points);

/// Whether arm `arm`'s links at `points` are clear of the bar on `bar_axis`: their pairs with the
/// bar in check_collision (layer "same", the gripping tip exempt as there).
bool arm_clear_of_bar(const CollisionModel& model, int arm, const ArmPoints& points,
                      const Segment& bar_axis);
/// m, the least distance, less the radii and kContactEpsilon, from arm `arm`'s links at `points`
/// to the wall (signed: negative outside), the obstacles (negative inside) and the bar on
/// `bar_axis` (layer "same", the gripping tip exempt): those pairs of check_collision are free
/// exactly where it is > 0, and it changes at most by the links' travel and the bar's. Far pairs
/// are skipped by their boxes, never the nearest.
double arm_scene_clearance(const CollisionModel& model, int arm, const ArmPoints& points,
                           const Segment& bar_axis);
/// m, the same for the bar on `bar_axis` against the wall and the obstacles.
double bar_scene_clearance(const CollisionModel& model, const Segment& bar_axis);
/// Whether the two arms' links are clear of each other: the last pairs of check_collision. With
/// the bar's pairs, each arm's arm_clear_of_scene and arm_clear_of_bar, they are all its pairs in
/// layer "same": a cross-section scan tests each arm once and each pair of arms only here.
bool arms_clear_of_each_other(const CollisionModel& model, const std::array<ArmPoints, 2>& arms);
/// The bar's pairs of check_collision alone: the bar, its radius grown by `margin_m`, at `object`
/// against the wall, then the obstacles. check_collision uses the same test (margin 0), so grids of
/// the bar's configurations built with it agree with the full query.
CollisionResult check_bar_collision(const CollisionModel& model, const Pose& object,
                                    double margin_m = 0.0);
/// The same with the bar's segment given.
CollisionResult check_bar_collision(const CollisionModel& model, const Segment& bar,
                                    double margin_m = 0.0);

/// True when every limited joint of both arms satisfies lo <= q <= hi. On failure, sets arm and
/// joint.
bool within_joint_limits(const Scene& scene, const Config& c, int* arm = nullptr,
                         int* joint = nullptr);

/// Links are numbered from 1 for people: "arm 'left' link 2", "bar", "obstacle 'block'" (or
/// "obstacle 3" when unnamed), "wall".
std::string describe_body(const Scene& scene, const BodyRef& body);
/// "arm 'left' link 2 and obstacle 'block'".
std::string describe_collision(const Scene& scene, const CollisionResult& r);

}  // namespace dualarm

#include "dualarm/collision.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>

namespace dualarm {

namespace {

// A capsule: a segment, its radius and its box grown by the radius and kContactEpsilon (for
// culling: bodies whose boxes are apart are farther apart than the epsilon).
struct Capsule {
  Segment s{};
  double r = 0.0;  // m
  Aabb box{};
};

Capsule make_capsule(const Segment& s, double r) {
  return {s, r, segment_box(s, r + kContactEpsilon)};
}

// The wall is a body like any other: a capsule collides with it when some point of it comes
// within kContactEpsilon of the workspace's boundary or lies outside. Written so that NaN
// collides.
bool outside_wall(const Capsule& c, const Aabb& ws) {
  const double r = c.r + kContactEpsilon;
  for (const Vec2& p : {c.s.a, c.s.b}) {
    if (!(p.x() - r > ws.lo.x() && p.x() + r < ws.hi.x() && p.y() - r > ws.lo.y() &&
          p.y() + r < ws.hi.y())) {
      return true;
    }
  }
  return false;
}

bool hits_polygon(const Capsule& c, std::span<const Vec2> polygon) {
  // A segment that starts inside is inside or crosses an edge; one that starts outside and meets
  // no edge stays outside.
  if (point_in_polygon(c.s.a, polygon)) return true;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Segment e{polygon[i], polygon[(i + 1) % n]};
    if (!boxes_overlap(c.box, segment_box(e, 0.0))) continue;
    if (segment_segment_distance(c.s, e) <= c.r + kContactEpsilon) return true;
  }
  return false;
}

// m, the gap between two boxes along the axis that separates them most, 0 when they overlap: a
// lower bound on the distance between any points of the two.
double box_gap(const Aabb& a, const Aabb& b) {
  return std::max(
      {0.0, a.lo.x() - b.hi.x(), b.lo.x() - a.hi.x(), a.lo.y() - b.hi.y(), b.lo.y() - a.hi.y()});
}

bool hits_capsule(const Capsule& a, const Capsule& b) {
  if (!boxes_overlap(a.box, b.box)) return false;
  return segment_segment_distance(a.s, b.s) <= a.r + b.r + kContactEpsilon;
}

// The least of `best` and the capsule's distances, less its radius and kContactEpsilon, to the
// wall (signed: the differences outside_wall compares, negative outside) and to the obstacles
// (negative inside): the quantities of outside_wall and hits_polygon, > 0 exactly where they find
// no collision. Obstacles and edges whose boxes lie `best` or more away are skipped, as they
// cannot lower it.
double scene_clearance(const CollisionModel& model, const Capsule& c, double best) {
  const Aabb& ws = model.scene->workspace;
  const double r = c.r + kContactEpsilon;
  for (const Vec2& p : {c.s.a, c.s.b}) {
    best = std::min({best, (p.x() - r) - ws.lo.x(), ws.hi.x() - (p.x() + r),
                     (p.y() - r) - ws.lo.y(), ws.hi.y() - (p.y() + r)});
  }
  const std::vector<Obstacle>& obstacles = model.scene->obstacles;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (box_gap(c.box, model.obstacle_boxes[i]) >= best) continue;
    const std::vector<Vec2>& poly = obstacles[i].polygon;
    if (point_in_polygon(c.s.a, poly)) {  // at distance 0
      best = std::min(best, -r);
      continue;
    }
    const std::size_t n = poly.size();
    for (std::size_t e = 0; e < n; ++e) {
      const Segment edge{poly[e], poly[(e + 1) % n]};
      if (box_gap(c.box, segment_box(edge, 0.0)) >= best) continue;
      best = std::min(best, segment_segment_distance(c.s, edge) - r);
    }
  }
  return best;
}

// The index of the first obstacle the capsule touches, or -1.
int first_obstacle_hit(const CollisionModel& model, const Capsule& c) {
  if (!boxes_overlap(c.box, model.obstacles_box)) return -1;
  const std::vector<Obstacle>& obstacles = model.scene->obstacles;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (!boxes_overlap(c.box, model.obstacle_boxes[i])) continue;
    if (hits_polygon(c, obstacles[i].polygon)) return static_cast<int>(i);
  }
  return -1;
}

// The part of link k that may collide with the bar: all of it, except the tip of the last link.
// Returns false when nothing is left.
bool bar_facing_part(const CollisionModel& model, int arm, const ArmPoints& points, int k,
                     Capsule& out) {
  const Segment s = points.link(k);
  const double r = model.scene->arms[static_cast<std::size_t>(arm)].radius;
  if (k != points.n - 1) {
    out = make_capsule(s, r);
    return true;
  }
  const double tip = model.tip_exempt[static_cast<std::size_t>(arm)];
  const Vec2 d = s.b - s.a;
  const double len = d.norm();
  if (len <= tip) return false;
  out = make_capsule({s.a, s.a + ((len - tip) / len) * d}, r);
  return true;
}

CollisionResult collision(BodyRef a, BodyRef b) {
  return {false, a, b};
}

BodyRef link_ref(int arm, int k) {
  return {BodyKind::Link, arm, k};
}
BodyRef obstacle_ref(int i) {
  return {BodyKind::Obstacle, -1, i};
}
constexpr BodyRef kBar{BodyKind::Bar, -1, -1};
constexpr BodyRef kWall{BodyKind::Wall, -1, -1};

// The bar against the wall, then the obstacles.
CollisionResult bar_collision(const CollisionModel& model, const Capsule& bar) {
  if (outside_wall(bar, model.scene->workspace)) return collision(kBar, kWall);
  if (const int o = first_obstacle_hit(model, bar); o >= 0) return collision(kBar, obstacle_ref(o));
  return {};
}

std::string quoted_or_number(const std::string& prefix, const std::string& name, int index) {
  if (name.empty()) return prefix + " " + std::to_string(index + 1);
  return prefix + " '" + name + "'";
}

}  // namespace

CollisionModel make_collision_model(const Scene& scene) {
  CollisionModel model;
  model.scene = &scene;
  for (std::size_t i = 0; i < 2; ++i) {
    model.tip_exempt[i] = scene.arms[i].radius + scene.object.radius + gripper_length(scene);
  }
  model.obstacle_boxes.reserve(scene.obstacles.size());
  model.obstacles_box = points_box({});
  for (const Obstacle& o : scene.obstacles) {
    const Aabb box = points_box(o.polygon);
    model.obstacle_boxes.push_back(box);
    model.obstacles_box.lo = model.obstacles_box.lo.cwiseMin(box.lo);
    model.obstacles_box.hi = model.obstacles_box.hi.cwiseMax(box.hi);
  }
  return model;
}

CollisionResult check_collision(const CollisionModel& model, const Config& c) {
  assert(model.scene != nullptr);
  std::array<ArmPoints, 2> arms;
  for (std::size_t i = 0; i < 2; ++i) {
    forward_kinematics(model.scene->arms[i], c.arms[i], arms[i]);
  }
  return check_collision(model, arms, c.object);
}

CollisionResult check_collision(const CollisionModel& model, const std::array<ArmPoints, 2>& arms,
                                const Pose& object) {
  assert(model.scene != nullptr);
  return check_collision(model, arms, bar_segment(model.scene->object, object), false);
}

CollisionResult check_collision(const CollisionModel& model, const std::array<ArmPoints, 2>& arms,
                                const Segment& bar_axis, bool bar_known_free,
                                bool arm1_known_clear) {
  assert(model.scene != nullptr);
  const Scene& scene = *model.scene;
  assert(model.obstacle_boxes.size() == scene.obstacles.size());

  // The bar collides with the wall and the obstacles in both layers.
  const Capsule bar = make_capsule(bar_axis, scene.object.radius);
  if (!bar_known_free) {
    if (const CollisionResult r = bar_collision(model, bar); !r.free) return r;
  }

  // Every link as a capsule, computed once.
  std::array<std::array<Capsule, kMaxLinks>, 2> links;
  for (std::size_t i = 0; i < 2; ++i) {
    for (int k = 0; k < arms[i].n; ++k) {
      links[i][static_cast<std::size_t>(k)] = make_capsule(arms[i].link(k), scene.arms[i].radius);
    }
  }

  if (scene.arms_layer == ArmsLayer::Same) {
    for (int i = 0; i < 2; ++i) {
      const ArmPoints& points = arms[static_cast<std::size_t>(i)];
      for (int k = 0; k < points.n; ++k) {
        const Capsule& link = links[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
        if (!(i == 0 && arm1_known_clear)) {
          if (outside_wall(link, scene.workspace)) return collision(link_ref(i, k), kWall);
          if (const int o = first_obstacle_hit(model, link); o >= 0) {
            return collision(link_ref(i, k), obstacle_ref(o));
          }
        }
        Capsule part;
        if (bar_facing_part(model, i, points, k, part) && hits_capsule(part, bar)) {
          return collision(link_ref(i, k), kBar);
        }
      }
    }
  }

  // Links of one arm are stacked and never collide; the two arms always can.
  for (int k = 0; k < arms[0].n; ++k) {
    for (int m = 0; m < arms[1].n; ++m) {
      if (hits_capsule(links[0][static_cast<std::size_t>(k)],
                       links[1][static_cast<std::size_t>(m)])) {
        return collision(link_ref(0, k), link_ref(1, m));
      }
    }
  }
  return {};
}

bool arm_clear_of_bar(const CollisionModel& model, int arm, const ArmPoints& points,
                      const Segment& bar_axis) {
  assert(model.scene != nullptr);
  const Scene& scene = *model.scene;
  const Capsule bar = make_capsule(bar_axis, scene.object.radius);
  for (int k = 0; k < points.n; ++k) {
    Capsule part;
    if (bar_facing_part(model, arm, points, k, part) && hits_capsule(part, bar)) return false;
  }
  return true;
}

bool arms_clear_of_each_other(const CollisionModel& model, const std::array<ArmPoints, 2>& arms) {
  assert(model.scene != nullptr);
  const Scene& scene = *model.scene;
  for (int k = 0; k < arms[0].n; ++k) {
    const Capsule a = make_capsule(arms[0].link(k), scene.arms[0].radius);
    for (int m = 0; m < arms[1].n; ++m) {
      if (hits_capsule(a, make_capsule(arms[1].link(m), scene.arms[1].radius))) return false;
    }
  }
  return true;
}

bool arm_clear_of_scene(const CollisionModel& model, int arm, const ArmPoints& points) {
  assert(model.scene != nullptr);
  const Scene& scene = *model.scene;
  const double radius = scene.arms[static_cast<std::size_t>(arm)].radius;
  for (int k = 0; k < points.n; ++k) {
    const Capsule link = make_capsule(points.link(k), radius);
    if (outside_wall(link, scene.workspace) || first_obstacle_hit(model, link) >= 0) return false;
  }
  return true;
}

double arm_scene_clearance(const CollisionModel& model, int arm, const ArmPoints& points,
                           const Segment& bar_axis) {
  assert(model.scene != nullptr);
  const Scene& scene = *model.scene;
  const double r = scene.arms[static_cast<std::size_t>(arm)].radius;
  const Capsule bar = make_capsule(bar_axis, scene.object.radius);
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < points.n; ++k) {
    best = scene_clearance(model, make_capsule(points.link(k), r), best);
    Capsule part;
    if (bar_facing_part(model, arm, points, k, part) && box_gap(part.box, bar.box) < best) {
      best = std::min(best,
                      segment_segment_distance(part.s, bar.s) - (part.r + bar.r + kContactEpsilon));
    }
  }
  return best;
}

double bar_scene_clearance(const CollisionModel& model, const Segment& bar_axis) {
  assert(model.scene != nullptr);
  return scene_clearance(model, make_capsule(bar_axis, model.scene->object.radius),
                         std::numeric_limits<double>::infinity());
}

CollisionResult check_bar_collision(const CollisionModel& model, const Pose& object,
                                    double margin_m) {
  assert(model.scene != nullptr);
  return check_bar_collision(model, bar_segment(model.scene->object, object), margin_m);
}

CollisionResult check_bar_collision(const CollisionModel& model, const Segment& bar_axis,
                                    double margin_m) {
  assert(model.scene != nullptr);
  return bar_collision(model, make_capsule(bar_axis, model.scene->object.radius + margin_m));
}

bool within_joint_limits(const Scene& scene, const Config& c, int* arm, int* joint) {
  for (std::size_t i = 0; i < 2; ++i) {
    const std::vector<JointLimit>& limits = scene.arms[i].limits;
    const std::vector<double>& q = c.arms[i];
    assert(limits.empty() || limits.size() == q.size());
    // A scene built without limits has only free joints.
    const std::size_t n = std::min(limits.size(), q.size());
    for (std::size_t j = 0; j < n; ++j) {
      const JointLimit& l = limits[j];
      // Written so that NaN fails too.
      if (l.limited && !(l.lo <= q[j] && q[j] <= l.hi)) {
        if (arm != nullptr) *arm = static_cast<int>(i);
        if (joint != nullptr) *joint = static_cast<int>(j);
        return false;
      }
    }
  }
  return true;
}

std::string describe_body(const Scene& scene, const BodyRef& body) {
  switch (body.kind) {
    case BodyKind::Link: {
      const std::string& name = scene.arms[static_cast<std::size_t>(body.arm)].name;
      return quoted_or_number("arm", name, body.arm) + " link " + std::to_string(body.index + 1);
    }
    case BodyKind::Bar:
      return "bar";
    case BodyKind::Obstacle: {
      const std::size_t i = static_cast<std::size_t>(body.index);
      const std::string name = i < scene.obstacles.size() ? scene.obstacles[i].name : "";
      return quoted_or_number("obstacle", name, body.index);
    }
    case BodyKind::Wall:
      return "wall";
    case BodyKind::None:
      break;
  }
  return "nothing";
}

std::string describe_collision(const Scene& scene, const CollisionResult& r) {
  if (r.free) return "no collision";
  return describe_body(scene, r.a) + " and " + describe_body(scene, r.b);
}

}  // namespace dualarm

#include "dualarm/scene_gen.h"

#include "dualarm/chain3.h"
#include "dualarm/detmath.h"
#include "dualarm/random.h"
#include "dualarm/validity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace dualarm {
namespace {

// figure-1's arms (scenes/figure-1.json), written out: the core reads no files.
Arm figure1_arm(std::string name, Vec2 base) {
  Arm arm;
  arm.name = std::move(name);
  arm.base = base;
  arm.links = {2.5, 2.4, 1.4};
  arm.radius = 0.0;
  arm.limits = {JointLimit{true, 0.0, 3.1416}, JointLimit{true, -2.618, 2.618},
                JointLimit{true, -2.618, 2.618}};
  arm.max_velocity = {1.0, 1.2, 1.5};
  arm.max_acceleration = {2.0, 2.5, 3.0};
  return arm;
}

Scene figure1_frame(std::uint64_t seed, int k, double grasp_beyond_ends_m) {
  Scene scene;
  scene.name = generated_scene_name(seed, k);
  scene.workspace = Aabb{{0.0, 0.0}, {10.0, 8.0}};
  scene.arms_layer = ArmsLayer::Same;
  scene.arms = {figure1_arm("left", {3.5, 0.5}), figure1_arm("right", {6.5, 0.5})};
  scene.object.length = 3.0;
  scene.object.radius = 0.0;
  const double g = 0.5 * scene.object.length + grasp_beyond_ends_m;
  scene.object.grasp_points = {Vec2{-g, 0.0}, Vec2{g, 0.0}};
  return scene;
}

double uniform(Random& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.unit();
}

// x to the nearest 1 / per: the integer count divided, so that 4.56 is the double nearest 4.56.
double rounded(double x, double per) {
  return std::round(x * per) / per;
}

double box_distance(const Aabb& box, Vec2 p) {
  const double dx = std::max({box.lo.x() - p.x(), 0.0, p.x() - box.hi.x()});
  const double dy = std::max({box.lo.y() - p.y(), 0.0, p.y() - box.hi.y()});
  return dm::hypot(dx, dy);
}

// One rectangle inside the workspace, or nothing when it comes too near a base.
std::optional<Obstacle> draw_obstacle(Random& rng, const Scene& scene,
                                      const SceneGenSettings& settings, int index) {
  const Aabb& ws = scene.workspace;
  const double w =
      rounded(uniform(rng, settings.min_obstacle_size_m, settings.max_obstacle_size_m), 100.0);
  const double h =
      rounded(uniform(rng, settings.min_obstacle_size_m, settings.max_obstacle_size_m), 100.0);
  const double x0 = rounded(uniform(rng, ws.lo.x(), ws.hi.x() - w), 100.0);
  const double y0 = rounded(uniform(rng, ws.lo.y(), ws.hi.y() - h), 100.0);
  // the far corners rounded on their own, so that the file holds two decimals
  const double x1 = rounded(x0 + w, 100.0);
  const double y1 = rounded(y0 + h, 100.0);
  Obstacle o;
  o.name = "block " + std::to_string(index + 1);
  o.polygon = {Vec2{x0, y0}, Vec2{x1, y0}, Vec2{x1, y1}, Vec2{x0, y1}};
  o.box = points_box(o.polygon);
  if (o.box.lo.x() < ws.lo.x() || o.box.hi.x() > ws.hi.x() || o.box.lo.y() < ws.lo.y() ||
      o.box.hi.y() > ws.hi.y())
    return std::nullopt;
  for (const Arm& arm : scene.arms) {
    if (box_distance(o.box, arm.base) < settings.base_clearance_m) return std::nullopt;
  }
  return o;
}

// Why draws failed, for the message after the last.
struct Failures {
  long obstacle_near_base = 0;
  long no_start = 0;
  long no_goal = 0;
};

// A bar pose inside the workspace, away from `avoid` when given, with a free grasp
// configuration of either pairing; the configuration, or nothing after settings.pose_tries.
std::optional<Config> draw_held_pose(Random& rng, const Scene& scene, const Validity& validity,
                                     const Chain3Grid& grid, const SceneGenSettings& settings,
                                     const std::optional<Pose>& avoid) {
  const Aabb& ws = scene.workspace;
  for (int t = 0; t < settings.pose_tries; ++t) {
    Pose pose;
    pose.x = rounded(uniform(rng, ws.lo.x(), ws.hi.x()), 100.0);
    pose.y = rounded(uniform(rng, ws.lo.y(), ws.hi.y()), 100.0);
    pose.theta = rounded(uniform(rng, -kPi, kPi), 1000.0);
    if (avoid && dm::hypot(pose.x - avoid->x, pose.y - avoid->y) < settings.min_travel_m) continue;
    // the bar inside the workspace and every grasp point within its arm's reach, before the scan
    const Segment bar = bar_segment(scene.object, pose);
    bool inside = true;
    for (const Vec2& p : {bar.a, bar.b}) {
      inside = inside && p.x() >= ws.lo.x() && p.x() <= ws.hi.x() && p.y() >= ws.lo.y() &&
               p.y() <= ws.hi.y();
    }
    if (!inside) continue;
    for (const std::array<int, 2> pairing : {std::array<int, 2>{0, 1}, std::array<int, 2>{1, 0}}) {
      bool reach = true;
      for (std::size_t i = 0; i < 2; ++i) {
        const Vec2 g = grasp_point(scene.object, pose, pairing[i]);
        const Vec2 base = scene.arms[i].base;
        reach = reach && dm::hypot(g.x() - base.x(), g.y() - base.y()) <= scene.arms[i].reach();
      }
      if (!reach) continue;
      const Chain3Scan scan = chain3_scan_pair(scene, validity, grid, pose, pairing, 1);
      if (scan.bar_blocked) break;  // the bar itself meets an obstacle: no pairing can hold it
      if (!scan.found.empty()) return scan.found.front().config;
    }
  }
  return std::nullopt;
}

void check_settings(int k, const SceneGenSettings& s) {
  const bool ok = k >= 1 && s.min_obstacles >= 0 && s.max_obstacles >= s.min_obstacles &&
                  s.min_obstacle_size_m > 0.0 && s.max_obstacle_size_m >= s.min_obstacle_size_m &&
                  s.max_obstacle_size_m < 8.0 && s.grasp_beyond_ends_m >= 0.0 &&
                  s.grasp_beyond_ends_m < 1.0 && s.base_clearance_m >= 0.0 &&
                  s.min_travel_m >= 0.0 && s.obstacle_tries >= 1 && s.pose_tries >= 1 &&
                  s.max_draws >= 1;
  if (!ok) throw std::invalid_argument("generate_scene: k must be >= 1 and the settings in range");
}

}  // namespace

std::string generated_scene_name(std::uint64_t seed, int k) {
  return "random-" + std::to_string(seed) + "-" + std::to_string(k);
}

Scene generate_scene(std::uint64_t seed, int k, const SceneGenSettings& settings) {
  check_settings(k, settings);
  Random rng(derive_seed(seed, static_cast<std::uint64_t>(k)));
  const Scene frame = figure1_frame(seed, k, settings.grasp_beyond_ends_m);
  Failures failures;
  for (int draw = 0; draw < settings.max_draws; ++draw) {
    Scene scene = frame;
    const int count =
        settings.min_obstacles + static_cast<int>(rng.below(static_cast<std::uint64_t>(
                                     settings.max_obstacles - settings.min_obstacles + 1)));
    bool placed = true;
    for (int j = 0; j < count && placed; ++j) {
      // a rectangle too near a base is drawn again, so that crowded draws are not the rarer
      std::optional<Obstacle> o;
      for (int t = 0; t < settings.obstacle_tries && !o; ++t) {
        o = draw_obstacle(rng, scene, settings, j);
      }
      if (o) {
        scene.obstacles.push_back(std::move(*o));
      } else {
        placed = false;
      }
    }
    if (!placed) {
      ++failures.obstacle_near_base;
      continue;
    }
    // Validity keeps a pointer to the scene: it is built on the scene that is returned.
    const Validity validity(scene);
    const Chain3Grid grid = make_chain3_grid(scene);
    if (grid.status != PlanStatus::Solved) {
      throw std::logic_error("generate_scene: figure-1's arms refused by the 3-link grid: " +
                             grid.message);
    }
    const std::optional<Config> start =
        draw_held_pose(rng, scene, validity, grid, settings, std::nullopt);
    if (!start) {
      ++failures.no_start;
      continue;
    }
    const std::optional<Config> goal =
        draw_held_pose(rng, scene, validity, grid, settings, start->object);
    if (!goal) {
      ++failures.no_goal;
      continue;
    }
    scene.start = *start;
    scene.goal = *goal;
    scene.description = "Random scene " + std::to_string(k) + " of seed " + std::to_string(seed) +
                        " (dualarm generate): the arms, bar and workspace of figure-1 with " +
                        std::to_string(count) +
                        (count == 1 ? " rectangular obstacle" : " rectangular obstacles") +
                        "; at start and goal the arms hold the bar in a free grasp configuration.";
    return scene;
  }
  throw std::runtime_error(
      generated_scene_name(seed, k) + ": no usable draw in " + std::to_string(settings.max_draws) +
      " draws (" + std::to_string(failures.obstacle_near_base) + " with an obstacle near a base, " +
      std::to_string(failures.no_start) + " without a held start, " +
      std::to_string(failures.no_goal) + " without a held goal, in " +
      std::to_string(settings.pose_tries) + " poses each)");
}

Scene add_clutter(Scene base, const ClutterSettings& settings) {
  if (settings.obstacles < 0 || settings.obstacles > 1000 || settings.vertices < 3 ||
      settings.vertices > 1000 || !(settings.radius_m > 0.0 && std::isfinite(settings.radius_m))) {
    throw std::invalid_argument(
        "add_clutter: 0 to 1000 obstacles of 3 to 1000 vertices and a radius > 0");
  }
  const Aabb ws = base.workspace;
  const Vec2 size = ws.hi - ws.lo;
  // a lattice of about 4 sites per obstacle, square cells
  const double cell = std::sqrt(size.x() * size.y() / (4.0 * std::max(settings.obstacles, 1)));
  const int cols = std::max(1, static_cast<int>(size.x() / cell));
  const int rows = std::max(1, static_cast<int>(size.y() / cell));
  std::vector<int> sites(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  for (std::size_t s = 0; s < sites.size(); ++s) sites[s] = static_cast<int>(s);
  Random rng(settings.seed);
  for (std::size_t s = sites.size(); s > 1; --s) {
    std::swap(sites[s - 1], sites[static_cast<std::size_t>(rng.below(s))]);
  }
  const double r = std::min(settings.radius_m, 0.45 * cell);
  Scene alone = base;  // one polygon at a time, against the start and the goal
  int added = 0;
  for (const int site : sites) {
    if (static_cast<int>(base.obstacles.size()) >= settings.obstacles) break;
    const Vec2 centre{ws.lo.x() + (site % cols + 0.5) * size.x() / cols,
                      ws.lo.y() + (site / cols + 0.5) * size.y() / rows};
    Obstacle o;
    o.name = "clutter " + std::to_string(added + 1);
    o.polygon.reserve(static_cast<std::size_t>(settings.vertices));
    for (int v = 0; v < settings.vertices; ++v) {
      double sn = 0.0;
      double cs = 0.0;
      dm::sincos(kTwoPi * v / settings.vertices, sn, cs);
      o.polygon.push_back(centre + r * Vec2{cs, sn});
    }
    o.box = points_box(o.polygon);
    if (o.box.lo.x() <= ws.lo.x() || o.box.hi.x() >= ws.hi.x() || o.box.lo.y() <= ws.lo.y() ||
        o.box.hi.y() >= ws.hi.y()) {
      continue;
    }
    alone.obstacles = {o};
    const Validity validity(alone);
    if (!validity.is_free(base.start) || !validity.is_free(base.goal)) continue;
    base.obstacles.push_back(std::move(o));
    ++added;
  }
  return base;
}

}  // namespace dualarm

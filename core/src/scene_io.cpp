#include "dualarm/scene_io.h"

#include "dualarm/collision.h"
#include "json_util.h"

#include <cstdint>
#include <cstdio>
#include <limits>
#include <utility>

namespace dualarm {

using json_util::Issues;
using json_util::Json;
using json_util::OrderedJson;

namespace {

constexpr std::string_view kFormat = "dualarm-scene/1";
constexpr std::size_t kMaxObstacles = 1000;
constexpr std::size_t kMinPolygonVertices = 3;
constexpr std::size_t kMaxPolygonVertices = 1000;
constexpr std::size_t kMinLinks = 2;
constexpr std::size_t kMaxNameChars = 100;
constexpr std::size_t kMaxDescriptionChars = 10000;
using json_util::kUnlimited;
constexpr double kDefaultMaxVelocity = 1.0;      // rad/s
constexpr double kDefaultMaxAcceleration = 2.0;  // rad/s^2
constexpr std::size_t kMiB = 1024u * 1024u;

std::string size_text(std::uint64_t bytes, bool in_mib) {
  if (!in_mib) return std::to_string(bytes) + " bytes";
  // Tenths rounded up, so that a document just over the limit never reads as equal to it.
  const std::uint64_t tenths = (bytes * 10u + kMiB - 1u) / kMiB;
  return std::to_string(tenths / 10u) + "." + std::to_string(tenths % 10u) + " MiB";
}

std::string arm_label(const std::string& name) {
  return "arm '" + name + "'";
}

// What the walk learned of an arm that later parts of the document depend on.
struct ArmShape {
  bool known = false;  // the link list had a valid count (its values may still be wrong)
  std::size_t joints = 0;
};

// The workspace and its text as the document wrote it, for messages about bases.
struct Workspace {
  Aabb box{};
  std::string text;  // "[0, 0] to [10, 8]"
};

bool read_workspace(const Json& root, Issues& issues, Workspace& out) {
  const Json* ws = json_util::required_member(root, "workspace", "", issues);
  if (ws == nullptr || !json_util::expect_object(*ws, "workspace", issues)) return false;
  json_util::warn_unknown_keys(*ws, "workspace", {"min", "max"}, issues);
  const Json* lo_json = json_util::required_member(*ws, "min", "workspace", issues);
  const Json* hi_json = json_util::required_member(*ws, "max", "workspace", issues);
  const auto lo = lo_json ? json_util::read_point(*lo_json, "workspace.min", issues) : std::nullopt;
  const auto hi = hi_json ? json_util::read_point(*hi_json, "workspace.max", issues) : std::nullopt;
  if (!lo || !hi) return false;
  const std::string lo_text = json_util::format_value(*lo_json);
  const std::string hi_text = json_util::format_value(*hi_json);
  if (!(lo->x() < hi->x() && lo->y() < hi->y())) {
    json_util::add_error(
        issues, "workspace",
        "min must be < max on both axes (got min " + lo_text + ", max " + hi_text + ")");
    return false;
  }
  // the tolerances are absolute: a larger workspace would leave them below rounding
  const Vec2 side = *hi - *lo;
  if (!(side.x() <= kMaxWorkspaceSide && side.y() <= kMaxWorkspaceSide)) {
    char text[96];
    std::snprintf(text, sizeof text, "each side must be at most %g m (got %g by %g m)",
                  kMaxWorkspaceSide, side.x(), side.y());
    json_util::add_error(issues, "workspace", text);
    return false;
  }
  out = {{*lo, *hi}, lo_text + " to " + hi_text};
  return true;
}

void read_obstacle(const Json& value, const std::string& path, Issues& issues, Obstacle& out) {
  if (!json_util::expect_object(value, path, issues)) return;
  json_util::warn_unknown_keys(value, path, {"name", "polygon"}, issues);
  if (const Json* name = json_util::optional_member(value, "name")) {
    out.name = json_util::read_string(*name, path + ".name", issues, 0, kUnlimited).value_or("");
  }
  const Json* polygon = json_util::required_member(value, "polygon", path, issues);
  if (polygon == nullptr) return;
  const std::string polygon_path = path + ".polygon";
  const Json::array_t* vertices = json_util::read_array(
      *polygon, polygon_path, issues, kMinPolygonVertices, kMaxPolygonVertices, "vertices");
  if (vertices == nullptr) return;
  bool ok = true;
  out.polygon.reserve(vertices->size());
  for (std::size_t j = 0; j < vertices->size(); ++j) {
    const auto p =
        json_util::read_point((*vertices)[j], json_util::index_path(polygon_path, j), issues);
    ok = ok && p.has_value();
    out.polygon.push_back(p.value_or(Vec2::Zero()));
  }
  if (!ok) return;
  if (!polygon_is_simple(out.polygon)) {
    json_util::add_error(issues, polygon_path,
                         "must be a simple polygon: edges may not cross, touch or fold back, and "
                         "the area may not be zero");
    return;
  }
  out.box = points_box(out.polygon);
}

void read_obstacles(const Json& root, Issues& issues, std::vector<Obstacle>& out) {
  const Json* obstacles = json_util::required_member(root, "obstacles", "", issues);
  if (obstacles == nullptr) return;
  const Json::array_t* list =
      json_util::read_array(*obstacles, "obstacles", issues, 0, kMaxObstacles, "entries");
  if (list == nullptr) return;
  out.resize(list->size());
  for (std::size_t i = 0; i < list->size(); ++i) {
    read_obstacle((*list)[i], json_util::index_path("obstacles", i), issues, out[i]);
  }
}

// The array of one entry per joint (`noun`s), or null with the error recorded; null too when it has
// more entries than any arm has joints (the links are wrong already).
const Json::array_t* per_joint_list(const Json& value, const std::string& path, Issues& issues,
                                    const ArmShape& shape, std::string_view noun) {
  const Json::array_t* list = json_util::expect_array(value, path, issues);
  if (list == nullptr) return nullptr;
  if (shape.known && list->size() != shape.joints) {
    json_util::add_error(issues, path,
                         json_util::count_rule(shape.joints, shape.joints, noun) +
                             ", one per joint (got " + std::to_string(list->size()) + ")");
    return nullptr;
  }
  return list->size() > kMaxLinks ? nullptr : list;
}

// n numbers > 0, one per joint; n is unknown when the link list had a bad count.
std::vector<double> read_joint_rates(const Json& value, const std::string& path, Issues& issues,
                                     const ArmShape& shape) {
  const Json::array_t* list = per_joint_list(value, path, issues, shape, "values");
  if (list == nullptr) return {};
  std::vector<double> out;
  for (std::size_t j = 0; j < list->size(); ++j) {
    const std::string entry_path = json_util::index_path(path, j);
    const auto x =
        json_util::read_number((*list)[j], entry_path, issues, json_util::Sign::Positive);
    out.push_back(x.value_or(0.0));
  }
  return out;
}

std::vector<JointLimit> read_joint_limits(const Json& value, const std::string& path,
                                          Issues& issues, const ArmShape& shape) {
  const Json::array_t* list = per_joint_list(value, path, issues, shape, "entries");
  if (list == nullptr) return {};
  std::vector<JointLimit> out(list->size());
  for (std::size_t j = 0; j < list->size(); ++j) {
    const Json& entry = (*list)[j];
    const std::string entry_path = json_util::index_path(path, j);
    if (entry.is_null()) continue;
    if (!entry.is_array()) {
      json_util::add_error(
          issues, entry_path,
          std::string("must be null or [lo, hi], got ") + json_util::type_name(entry));
      continue;
    }
    const auto lo_hi = json_util::read_numbers(entry, entry_path, issues, 2, 2);
    if (!lo_hi) continue;
    const double lo = (*lo_hi)[0];
    const double hi = (*lo_hi)[1];
    if (!(lo < hi)) {
      json_util::add_error(issues, entry_path,
                           "lo must be < hi (got " + json_util::format_value(entry) + ")");
      continue;
    }
    out[j] = {true, lo, hi};
  }
  return out;
}

void read_arm(const Json& value, const std::string& path, std::size_t index,
              const std::optional<Workspace>& workspace, Issues& issues, Arm& out,
              ArmShape& shape) {
  out.name = index == 0 ? "arm1" : "arm2";
  if (!json_util::expect_object(value, path, issues)) return;
  json_util::warn_unknown_keys(
      value, path,
      {"name", "base", "links", "radius", "joint_limits", "max_velocity", "max_acceleration"},
      issues);
  if (const Json* name = json_util::optional_member(value, "name")) {
    if (auto s = json_util::read_string(*name, path + ".name", issues, 0, kUnlimited)) {
      out.name = std::move(*s);
    }
  }

  if (const Json* base = json_util::required_member(value, "base", path, issues)) {
    const std::string base_path = path + ".base";
    if (const auto b = json_util::read_point(*base, base_path, issues)) {
      out.base = *b;
      // The workspace is a closed rectangle.
      const Aabb* ws = workspace ? &workspace->box : nullptr;
      if (ws && !(b->x() >= ws->lo.x() && b->x() <= ws->hi.x() && b->y() >= ws->lo.y() &&
                  b->y() <= ws->hi.y())) {
        json_util::add_error(issues, base_path,
                             "must be inside the workspace (got " + json_util::format_value(*base) +
                                 ", workspace " + workspace->text + ")");
      }
    }
  }

  if (const Json* links = json_util::required_member(value, "links", path, issues)) {
    const std::string links_path = path + ".links";
    if (const Json::array_t* list =
            json_util::read_array(*links, links_path, issues, kMinLinks, kMaxLinks, "links")) {
      for (std::size_t k = 0; k < list->size(); ++k) {
        const std::string link_path = json_util::index_path(links_path, k);
        const auto l = json_util::read_number((*list)[k], link_path, issues,
                                              json_util::Sign::Positive, "link length");
        out.links.push_back(l.value_or(0.0));
      }
      shape.known = true;
      shape.joints = list->size();
    }
  }

  if (const Json* radius = json_util::optional_member(value, "radius")) {
    const std::string radius_path = path + ".radius";
    const auto r =
        json_util::read_number(*radius, radius_path, issues, json_util::Sign::NonNegative);
    out.radius = r.value_or(0.0);
  }

  const std::size_t n = shape.joints;
  if (const Json* limits = json_util::optional_member(value, "joint_limits")) {
    out.limits = read_joint_limits(*limits, path + ".joint_limits", issues, shape);
  } else {
    out.limits.assign(n, JointLimit{});
  }
  if (const Json* v = json_util::optional_member(value, "max_velocity")) {
    out.max_velocity = read_joint_rates(*v, path + ".max_velocity", issues, shape);
  } else {
    out.max_velocity.assign(n, kDefaultMaxVelocity);
  }
  if (const Json* a = json_util::optional_member(value, "max_acceleration")) {
    out.max_acceleration = read_joint_rates(*a, path + ".max_acceleration", issues, shape);
  } else {
    out.max_acceleration.assign(n, kDefaultMaxAcceleration);
  }
}

void read_arms(const Json& root, const std::optional<Workspace>& workspace, Issues& issues,
               std::array<Arm, 2>& out, std::array<ArmShape, 2>& shapes) {
  out[0].name = "arm1";
  out[1].name = "arm2";
  const Json* arms = json_util::required_member(root, "arms", "", issues);
  if (arms == nullptr) return;
  const Json::array_t* list = json_util::read_array(*arms, "arms", issues, 2, 2, "entries");
  if (list == nullptr) return;
  for (std::size_t i = 0; i < 2; ++i) {
    read_arm((*list)[i], json_util::index_path("arms", i), i, workspace, issues, out[i], shapes[i]);
  }
}

void read_bar(const Json& root, Issues& issues, Bar& out) {
  const Json* bar = json_util::required_member(root, "object", "", issues);
  if (bar == nullptr || !json_util::expect_object(*bar, "object", issues)) return;
  json_util::warn_unknown_keys(*bar, "object", {"length", "radius", "grasp_points"}, issues);

  std::optional<double> length;
  if (const Json* l = json_util::required_member(*bar, "length", "object", issues)) {
    length = json_util::read_number(*l, "object.length", issues, json_util::Sign::Positive);
  }
  if (length) {
    out.length = *length;
    out.grasp_points = {Vec2{-0.5 * *length, 0.0}, Vec2{0.5 * *length, 0.0}};
  }

  out.radius = 0.0;
  if (const Json* r = json_util::optional_member(*bar, "radius")) {
    out.radius = json_util::read_number(*r, "object.radius", issues, json_util::Sign::NonNegative)
                     .value_or(0.0);
  }

  if (const Json* g = json_util::optional_member(*bar, "grasp_points")) {
    const Json::array_t* list =
        json_util::read_array(*g, "object.grasp_points", issues, 2, 2, "points");
    if (list == nullptr) return;
    const auto g0 = json_util::read_point((*list)[0], "object.grasp_points[0]", issues);
    const auto g1 = json_util::read_point((*list)[1], "object.grasp_points[1]", issues);
    if (!g0 || !g1) return;
    if (*g0 == *g1) {
      json_util::add_error(issues, "object.grasp_points",
                           "the two grasp points must differ (got " +
                               json_util::format_value((*list)[0]) + " twice)");
    }
    out.grasp_points = {*g0, *g1};
  }
}

void read_config(const Json& root, const char* key, const std::array<Arm, 2>& arms,
                 const std::array<ArmShape, 2>& shapes, Issues& issues, Config& out) {
  const Json* config = json_util::required_member(root, key, "", issues);
  if (config == nullptr) return;
  std::array<json_util::ArmJoints, 2> joints;
  for (std::size_t i = 0; i < 2; ++i) {
    if (shapes[i].known) joints[i].joints = shapes[i].joints;
    joints[i].name = arms[i].name;
  }
  json_util::read_config(*config, key, joints, issues, out);
}

// Step 5: run only on a scene whose every other rule holds.
void check_config(const Scene& scene, const CollisionModel& model, const Config& c,
                  const std::string& path, Issues& issues) {
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    for (std::size_t j = 0; j < arm.links.size(); ++j) {
      const JointLimit& limit = arm.limits[j];
      const double q = c.arms[i][j];
      if (limit.limited && (q < limit.lo || q > limit.hi)) {
        json_util::add_error(issues,
                             json_util::index_path(json_util::index_path(path + ".arms", i), j),
                             "joint " + std::to_string(j + 1) + " of " + arm_label(arm.name) +
                                 " is " + json_util::format_number(q) + ", outside its limits [" +
                                 json_util::format_number(limit.lo) + ", " +
                                 json_util::format_number(limit.hi) + "]");
      }
    }
  }
  const CollisionResult r = check_collision(model, c);
  if (!r.free) json_util::add_error(issues, path, describe_collision(scene, r) + " collide");
}

OrderedJson point_json(const Vec2& p) {
  return OrderedJson::array({p.x(), p.y()});
}

OrderedJson scene_to_ordered_json(const Scene& scene) {
  OrderedJson obstacles = OrderedJson::array();
  for (const Obstacle& o : scene.obstacles) {
    OrderedJson polygon = OrderedJson::array();
    for (const Vec2& p : o.polygon) polygon.push_back(point_json(p));
    obstacles.push_back({{"name", o.name}, {"polygon", std::move(polygon)}});
  }
  OrderedJson arms = OrderedJson::array();
  for (const Arm& arm : scene.arms) {
    // A scene built in code may leave the per-joint lists empty: that means the defaults.
    const std::size_t n = arm.links.size();
    OrderedJson limits = OrderedJson::array();
    for (const JointLimit& l : arm.limits) {
      limits.push_back(l.limited ? OrderedJson::array({l.lo, l.hi}) : OrderedJson(nullptr));
    }
    if (arm.limits.empty()) {
      for (std::size_t j = 0; j < n; ++j) limits.push_back(nullptr);
    }
    const auto rates = [n](const std::vector<double>& given, double fallback) {
      return given.empty() ? std::vector<double>(n, fallback) : given;
    };
    arms.push_back({{"name", arm.name},
                    {"base", point_json(arm.base)},
                    {"links", arm.links},
                    {"radius", arm.radius},
                    {"joint_limits", std::move(limits)},
                    {"max_velocity", rates(arm.max_velocity, kDefaultMaxVelocity)},
                    {"max_acceleration", rates(arm.max_acceleration, kDefaultMaxAcceleration)}});
  }
  return {
      {"format", kFormat},
      {"name", scene.name},
      {"description", scene.description},
      {"workspace",
       {{"min", point_json(scene.workspace.lo)}, {"max", point_json(scene.workspace.hi)}}},
      {"arms_layer", scene.arms_layer == ArmsLayer::Above ? "above" : "same"},
      {"obstacles", std::move(obstacles)},
      {"arms", std::move(arms)},
      {"object",
       {{"length", scene.object.length},
        {"radius", scene.object.radius},
        {"grasp_points", OrderedJson::array({point_json(scene.object.grasp_points[0]),
                                             point_json(scene.object.grasp_points[1])})}}},
      {"start", json_util::config_to_json(scene.start)},
      {"goal", json_util::config_to_json(scene.goal)},
  };
}

}  // namespace

std::string InputIssue::text() const {
  return path.empty() ? message : path + ": " + message;
}

namespace {
std::string join_issues(const std::vector<InputIssue>& issues) {
  std::string out;
  for (const InputIssue& issue : issues) {
    if (!out.empty()) out += '\n';
    out += issue.text();
  }
  return out.empty() ? "invalid input" : out;
}
}  // namespace

InputError::InputError(std::vector<InputIssue> issues)
    : std::runtime_error(join_issues(issues)), issues_(std::move(issues)) {}

std::string document_size_message(std::optional<std::uint64_t> bytes, std::size_t max_bytes) {
  const std::string limit = max_bytes % kMiB == 0 ? std::to_string(max_bytes / kMiB) + " MiB"
                                                  : size_text(max_bytes, false);
  if (!bytes) return "document is more than the " + limit + " limit";
  return "document is " + size_text(*bytes, max_bytes >= kMiB) + ", over the " + limit + " limit";
}

std::optional<InputIssue> check_document_limits(std::string_view text, std::size_t max_bytes,
                                                int max_depth) {
  if (text.size() > max_bytes) return InputIssue{"", document_size_message(text.size(), max_bytes)};
  // One pass that skips strings (and the escapes inside them) and counts open brackets.
  int depth = 0;
  bool in_string = false;
  bool escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) {
        return InputIssue{"", "nesting deeper than " + std::to_string(max_depth) +
                                  " levels at byte " + std::to_string(i)};
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

SceneReadResult read_scene(std::string_view text) {
  SceneReadResult result;
  Issues issues;
  const auto finish = [&]() { return json_util::take_issues(result, issues); };

  const std::optional<Json> doc = json_util::parse_object_document(
      text,
      {"$schema", "format", "name", "description", "workspace", "arms_layer", "obstacles", "arms",
       "object", "start", "goal"},
      issues);
  if (!doc) return finish();
  const Json& root = *doc;
  json_util::read_format_header(root, kFormat, issues);

  Scene scene;
  if (const Json* name = json_util::optional_member(root, "name")) {
    if (auto s = json_util::read_string(*name, "name", issues, 1, kMaxNameChars)) {
      scene.name = std::move(*s);
    }
  }
  if (const Json* description = json_util::optional_member(root, "description")) {
    if (auto s =
            json_util::read_string(*description, "description", issues, 0, kMaxDescriptionChars)) {
      scene.description = std::move(*s);
    }
  }
  std::optional<Workspace> workspace;
  if (Workspace ws; read_workspace(root, issues, ws)) workspace = std::move(ws);
  if (workspace) scene.workspace = workspace->box;
  if (const Json* layer = json_util::optional_member(root, "arms_layer")) {
    const auto k = json_util::read_choice(*layer, "arms_layer", issues, {"same", "above"});
    scene.arms_layer = k == 1u ? ArmsLayer::Above : ArmsLayer::Same;
  }
  read_obstacles(root, issues, scene.obstacles);
  std::array<ArmShape, 2> shapes{};
  read_arms(root, workspace, issues, scene.arms, shapes);
  read_bar(root, issues, scene.object);
  read_config(root, "start", scene.arms, shapes, issues, scene.start);
  read_config(root, "goal", scene.arms, shapes, issues, scene.goal);
  if (json_util::has_errors(issues)) return finish();

  const CollisionModel model = make_collision_model(scene);
  check_config(scene, model, scene.start, "start", issues);
  check_config(scene, model, scene.goal, "goal", issues);
  if (!json_util::has_errors(issues)) result.scene = std::move(scene);
  return finish();
}

Scene parse_scene(std::string_view text) {
  SceneReadResult r = read_scene(text);
  return json_util::read_or_throw(r.scene, r.errors);
}

nlohmann::json scene_to_json(const Scene& scene) {
  return Json(scene_to_ordered_json(scene));
}

std::string write_scene(const Scene& scene, int indent) {
  return json_util::dump_pretty(scene_to_ordered_json(scene), indent);
}

}  // namespace dualarm

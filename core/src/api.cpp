#include "dualarm/api.h"

#include "api_detail.h"
#include "dualarm/kinematics.h"
#include "dualarm/plan_io.h"
#include "dualarm/scene_io.h"
#include "json_util.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace dualarm::api {
namespace {

using detail::in_document;
using detail::parse_scene_of;

using nlohmann::json;

// Messages may quote bytes of the input; replace what is not UTF-8 instead of throwing on dump.
std::string dump(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

json point_json(const Vec2& p) {
  return json::array({p.x(), p.y()});
}

std::vector<std::string> issue_texts(const std::vector<InputIssue>& issues) {
  std::vector<std::string> texts;
  texts.reserve(issues.size());
  for (const InputIssue& issue : issues) texts.push_back(issue.text());
  return texts;
}

Plan parse_plan_of(std::string_view plan_text, const Scene& scene) {
  try {
    return parse_plan(plan_text, scene);
  } catch (const InputError& error) {
    throw in_document(error, "plan");
  }
}

// The document's own name, for a person to see which scene an error list belongs to.
std::string declared_name(std::string_view scene_text) {
  if (check_document_limits(scene_text)) return "";
  const json doc = json::parse(scene_text.begin(), scene_text.end(), nullptr, false);
  if (!doc.is_object()) return "";
  const auto it = doc.find("name");
  if (it == doc.end() || !it->is_string()) return "";
  const auto& name = it->get_ref<const std::string&>();
  constexpr std::size_t kMaxNameBytes = 400;  // 100 characters of up to 4 bytes
  return name.size() <= kMaxNameBytes ? name : "";
}

json configuration_json(const Scene& scene, const Config& c) {
  json arms = json::array();
  for (size_t i = 0; i < 2; ++i) {
    const ArmPoints points = forward_kinematics(scene.arms[i], c.arms[i]);
    json joints = json::array();
    for (int k = 0; k <= points.n; ++k)
      joints.push_back(point_json(points.p[static_cast<size_t>(k)]));
    arms.push_back(std::move(joints));
  }
  const Segment bar = bar_segment(scene.object, c.object);
  return {{"arms", std::move(arms)},
          {"bar", json::array({point_json(bar.a), point_json(bar.b)})},
          {"grasp_points", json::array({point_json(grasp_point(scene.object, c.object, 0)),
                                        point_json(grasp_point(scene.object, c.object, 1))})}};
}

}  // namespace

namespace detail {

// With two documents in play, every path names its document so that "format: ..." is not ambiguous.
InputError in_document(const InputError& error, std::string_view document) {
  std::vector<InputIssue> issues = error.issues();
  for (InputIssue& issue : issues) {
    std::string path(document);
    if (!issue.path.empty() && issue.path.front() != '[') path += '.';
    issue.path = path + issue.path;
  }
  return InputError(std::move(issues));
}

Scene parse_scene_of(std::string_view scene_text) {
  try {
    return parse_scene(scene_text);
  } catch (const InputError& error) {
    throw in_document(error, "scene");
  }
}

std::string planner_list() {
  std::string names;
  for (const int p : kPlanners) {
    if (!names.empty()) names += ", ";
    names += std::to_string(p);
  }
  return names;
}

bool is_planner(std::int64_t number) {
  return std::find(kPlanners.begin(), kPlanners.end(), number) != kPlanners.end();
}

std::string unknown_planner(std::int64_t number) {
  std::string text = "unknown planner ";
  text += std::to_string(number);
  text += " (available: ";
  text += planner_list();
  text += ")";
  return text;
}

}  // namespace detail

SceneReadResult validate_scene_result(std::string_view scene_text) {
  try {
    return read_scene(scene_text);
  } catch (const InputError& error) {
    SceneReadResult result;
    result.errors = error.issues();
    return result;
  } catch (const std::exception& error) {
    // The reader reports problems as issues; anything else is still an answer, never a throw.
    SceneReadResult result;
    result.errors.push_back({"", std::string("cannot read the scene: ") + error.what()});
    return result;
  }
}

std::string validate_result_json(const SceneReadResult& result, std::string_view scene_text) {
  json out;
  out["valid"] = result.scene.has_value();
  out["errors"] = issue_texts(result.errors);
  out["warnings"] = issue_texts(result.warnings);
  try {
    out["name"] = result.scene ? result.scene->name : declared_name(scene_text);
  } catch (const std::exception&) {
    out["name"] = "";
  }
  return dump(out);
}

std::string validate_scene(std::string_view scene_text) {
  try {
    return validate_result_json(validate_scene_result(scene_text), scene_text);
  } catch (const std::exception&) {
    // out of memory while writing the answer: still an answer
    return R"({"errors":["cannot report on this scene"],"name":"","valid":false,"warnings":[]})";
  }
}

std::string describe_scene(std::string_view scene_text) {
  const Scene scene = parse_scene(scene_text);
  json out;
  out["scene"] = scene_to_json(scene);
  out["start"] = configuration_json(scene, scene.start);
  out["goal"] = configuration_json(scene, scene.goal);
  out["diagonal"] = scene.diagonal();
  return dump(out);
}

CheckReport check_plan_report(std::string_view scene_text, std::string_view plan_text,
                              const CheckSettings& settings) {
  const Scene scene = parse_scene_of(scene_text);
  const Plan plan = parse_plan_of(plan_text, scene);
  return dualarm::check_plan(scene, plan, settings);
}

std::string check_report_json(const CheckReport& report) {
  json violations = json::array();
  for (const Violation& v : report.violations) {
    violations.push_back({{"rule", v.rule},
                          {"segment", v.segment},
                          {"waypoint", v.waypoint},
                          {"t", v.t},
                          {"message", v.message}});
  }
  json out;
  out["valid"] = report.valid;
  out["violations"] = std::move(violations);
  out["samples"] = report.samples;
  return dump(out);
}

std::string check_plan(std::string_view scene_text, std::string_view plan_text) {
  return check_report_json(check_plan_report(scene_text, plan_text, CheckSettings{}));
}

std::string render_svg_with(std::string_view scene_text, std::string_view plan_text,
                            const RenderSettings& settings) {
  const Scene scene = parse_scene_of(scene_text);
  if (plan_text.empty()) return render_scene_svg(scene, settings);
  const Plan plan = parse_plan_of(plan_text, scene);
  return render_plan_svg(scene, plan, settings);
}

std::string render_svg(std::string_view scene_text, std::string_view plan_text) {
  return render_svg_with(scene_text, plan_text, RenderSettings{});
}

std::string plan_json(const Plan& plan) {
  return write_plan(plan, -1);
}

std::string plan_digest(std::string_view plan_text) {
  try {
    return plan_document_digest(plan_text);
  } catch (const InputError& error) {
    throw in_document(error, "plan");
  }
}

std::string version() {
  return std::string("dualarm ") + DUALARM_VERSION;
}

std::string build_info() {
  // CMake's Release (and RelWithDebInfo, MinSizeRel) optimize and define NDEBUG; Debug does not.
#if defined(__OPTIMIZE__) && defined(NDEBUG)
  const char* build_type = "Release";
#elif defined(__OPTIMIZE__)
  const char* build_type = "optimized with assertions";
#else
  const char* build_type = "Debug";
#endif
#if defined(__EMSCRIPTEN__)
  std::string compiler = "emscripten ";
  compiler += std::to_string(__EMSCRIPTEN_major__);
  compiler += '.';
  compiler += std::to_string(__EMSCRIPTEN_minor__);
  compiler += '.';
  compiler += std::to_string(__EMSCRIPTEN_tiny__);
  const char* target = "wasm";
#elif defined(__clang__)
  const std::string compiler = std::string("clang ") + __clang_version__;
  const char* target = "native";
#elif defined(__GNUC__)
  const std::string compiler = std::string("GCC ") + __VERSION__;
  const char* target = "native";
#else
  const std::string compiler = "unknown";
  const char* target = "native";
#endif
  json out;
  out["version"] = DUALARM_VERSION;
  out["build_type"] = build_type;
  out["compiler"] = compiler;
  out["target"] = target;
  return dump(out);
}

}  // namespace dualarm::api

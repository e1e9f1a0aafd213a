// The api's trajectory door: reads the scene, the plan, the options and the mapping, refuses a plan
// that cannot be timed, times it and writes it for controllers.

#include "api_detail.h"
#include "dualarm/api.h"
#include "dualarm/check.h"
#include "dualarm/plan_io.h"
#include "dualarm/trajectory.h"
#include "dualarm/trajectory_io.h"
#include "json_util.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <utility>
#include <vector>

namespace dualarm::api {
namespace {

using json_util::Issues;
using json_util::Sign;

const std::initializer_list<std::string_view> kExportKeys = {"format", "rate_hz", "blend_deviation",
                                                             "limit_fraction", "mapping"};
// In the order of TrajectoryFormat, so that read_choice's index casts to it.
const std::initializer_list<std::string_view> kFormatNames = {"json", "csv"};

void read_options(const json_util::Json& root, Issues& issues, ExportOptions& out) {
  using json_util::optional_member;
  if (!json_util::expect_object(root, "", issues)) return;
  json_util::refuse_unknown_keys(root, "", kExportKeys, "export options", issues);
  if (const auto* v = optional_member(root, "format")) {
    if (const auto k = json_util::read_choice(*v, "format", issues, kFormatNames)) {
      out.format = static_cast<TrajectoryFormat>(*k);
    }
  }
  if (const auto* v = optional_member(root, "rate_hz")) {
    if (const auto x = json_util::read_number_within(*v, "rate_hz", issues, Sign::Any, kMinRateHz,
                                                     kMaxRateHz)) {
      out.settings.rate_hz = *x;
    }
  }
  if (const auto* v = optional_member(root, "blend_deviation")) {
    if (const auto x = json_util::read_number_within(*v, "blend_deviation", issues, Sign::Any, 0.0,
                                                     kMaxBlendDeviation)) {
      out.settings.blend_deviation = *x;
    }
  }
  if (const auto* v = optional_member(root, "limit_fraction")) {
    if (const auto x = json_util::read_number_within(*v, "limit_fraction", issues, Sign::Any, 0.0,
                                                     1.0, true)) {
      out.settings.limit_fraction = *x;
    }
  }
  if (const auto* v = optional_member(root, "mapping")) {
    // read against the scene later, with paths starting "mapping"
    if (json_util::expect_object(*v, "mapping", issues)) out.mapping_text = v->dump();
  }
}

// The issues of `error` added to `issues`.
void add_issues(std::vector<InputIssue>& issues, const InputError& error) {
  issues.insert(issues.end(), error.issues().begin(), error.issues().end());
}

// What can be read of the three documents; every issue goes to `issues`.
struct Documents {
  std::optional<Scene> scene;
  std::optional<Plan> plan;
  std::optional<TrajectoryMapping> mapping;
};

void read_documents(std::string_view scene_text, std::string_view plan_text,
                    const std::string& mapping_text, std::vector<InputIssue>& issues,
                    Documents& out) {
  try {
    out.scene = detail::parse_scene_of(scene_text);
  } catch (const InputError& error) {
    add_issues(issues, error);
  }
  if (!out.scene) return;  // the plan and the mapping are read against the scene
  try {
    out.plan = parse_plan(plan_text, *out.scene);
  } catch (const InputError& error) {
    add_issues(issues, detail::in_document(error, "plan"));
  }
  if (mapping_text.empty()) return;
  try {
    out.mapping = parse_mapping(mapping_text, *out.scene);
  } catch (const InputError& error) {
    add_issues(issues, error);
  }
}

// time_plan's "settings" are the options here.
Trajectory timed(const Scene& scene, const Plan& plan, const TrajectorySettings& settings) {
  try {
    return time_plan(scene, plan, settings);
  } catch (const InputError& error) {
    std::vector<InputIssue> issues = error.issues();
    for (InputIssue& issue : issues) {
      if (issue.path.rfind("settings", 0) == 0) issue.path = "options" + issue.path.substr(8);
    }
    throw InputError(std::move(issues));
  }
}

// A read plan refused or timed.
TimedPlan time_documents(Documents docs, const TrajectorySettings& settings) {
  Trajectory trajectory = timed(*docs.scene, *docs.plan, settings);
  return {std::move(*docs.scene), std::move(trajectory), std::move(docs.mapping)};
}

// The options, then the documents, all their issues in one answer.
TimedPlan read_and_time(std::string_view scene_text, std::string_view plan_text,
                        std::string_view options_text) {
  std::vector<InputIssue> issues;
  ExportOptions options;
  try {
    options = read_export_options(options_text);
  } catch (const InputError& error) {
    add_issues(issues, error);
  }
  Documents docs;
  read_documents(scene_text, plan_text, options.mapping_text, issues, docs);
  if (!issues.empty()) throw InputError(std::move(issues));
  return time_documents(std::move(docs), options.settings);
}

}  // namespace

ExportOptions read_export_options(std::string_view options_text) {
  ExportOptions options;
  if (options_text.empty()) return options;
  Issues issues;
  if (const std::optional<json_util::Json> doc = json_util::parse_document(options_text, issues)) {
    read_options(*doc, issues, options);
  }
  json_util::close_issues(issues);
  if (json_util::has_errors(issues)) {
    throw detail::in_document(InputError(std::move(issues.errors)), "options");
  }
  return options;
}

TimedPlan time_plan_documents(std::string_view scene_text, std::string_view plan_text,
                              const ExportOptions& options) {
  std::vector<InputIssue> issues;
  Documents docs;
  read_documents(scene_text, plan_text, options.mapping_text, issues, docs);
  if (!issues.empty()) throw InputError(std::move(issues));
  return time_documents(std::move(docs), options.settings);
}

std::string trajectory_text(const TimedPlan& timed, TrajectoryFormat format) {
  if (format == TrajectoryFormat::Csv) {
    return write_trajectory_csv(timed.scene, timed.trajectory, timed.mapping);
  }
  return write_trajectory_json(timed.scene, timed.trajectory, timed.mapping, 2) + "\n";
}

std::string export_trajectory(std::string_view scene_text, std::string_view plan_text,
                              std::string_view options_text) {
  const TimedPlan timed = read_and_time(scene_text, plan_text, options_text);
  return trajectory_text(timed, read_export_options(options_text).format);
}

std::string trajectory_svg(std::string_view scene_text, std::string_view plan_text,
                           std::string_view options_text) {
  const TimedPlan timed = read_and_time(scene_text, plan_text, options_text);
  return render_trajectory_svg(timed.scene, timed.trajectory);
}

std::string trajectory_files(std::string_view scene_text, std::string_view plan_text,
                             std::string_view options_text) {
  const TimedPlan timed = read_and_time(scene_text, plan_text, options_text);
  json_util::OrderedJson out;
  out["json"] = trajectory_text(timed, TrajectoryFormat::Json);
  out["csv"] = trajectory_text(timed, TrajectoryFormat::Csv);
  out["svg"] = render_trajectory_svg(timed.scene, timed.trajectory);
  return json_util::dump_pretty(out, -1);
}

}  // namespace dualarm::api

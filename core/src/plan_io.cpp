#include "dualarm/plan_io.h"

#include "json_util.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <utility>

namespace dualarm {

using json_util::Issues;
using json_util::Json;
using json_util::OrderedJson;

namespace {

constexpr std::string_view kFormat = "dualarm-plan/1";
using json_util::kUnlimited;
constexpr std::size_t kMinWaypoints = 2;

std::optional<std::array<int, 2>> read_pairing(const Json& value, const std::string& path,
                                               Issues& issues) {
  const Json::array_t* list = json_util::read_array(value, path, issues, 2, 2, "entries");
  if (list == nullptr) return std::nullopt;
  const auto g0 = json_util::read_integer((*list)[0], json_util::index_path(path, 0), issues, 0, 1);
  const auto g1 = json_util::read_integer((*list)[1], json_util::index_path(path, 1), issues, 0, 1);
  if (!g0 || !g1) return std::nullopt;
  if (*g0 == *g1) {
    json_util::add_error(issues, path,
                         "the two arms must hold different grasp points (got [" +
                             std::to_string(*g0) + ", " + std::to_string(*g1) + "])");
    return std::nullopt;
  }
  return std::array<int, 2>{static_cast<int>(*g0), static_cast<int>(*g1)};
}

void read_segment(const Json& value, const std::string& path,
                  const std::array<json_util::ArmJoints, 2>& arms, Issues& issues,
                  PlanSegment& out) {
  if (!json_util::expect_object(value, path, issues)) return;
  json_util::warn_unknown_keys(value, path, {"kind", "pairing", "arm", "waypoints"}, issues);

  std::optional<SegmentKind> kind;
  if (const Json* k = json_util::required_member(value, "kind", path, issues)) {
    if (const auto index = json_util::read_choice(*k, path + ".kind", issues, kSegmentKindNames)) {
      kind = static_cast<SegmentKind>(*index);
      out.kind = *kind;
    }
  }
  const bool holds = kind == SegmentKind::Transfer || kind == SegmentKind::OneArmTransit;
  const bool one_arm = kind == SegmentKind::OneArmTransit;

  // A field the kind does not use is reported, never read into the plan.
  const Json* pairing = json_util::optional_member(value, "pairing");
  if (kind && !holds) {
    if (pairing != nullptr) {
      json_util::add_warning(issues, path + ".pairing",
                             "not used by a two_arm_transit segment, ignored");
    }
  } else if (pairing == nullptr) {
    if (kind) {
      json_util::add_error(
          issues, path + ".pairing",
          std::string("required key is missing for a ") + to_string(*kind) + " segment");
    }
  } else if (const auto p = read_pairing(*pairing, path + ".pairing", issues)) {
    out.pairing = *p;
  }

  const Json* arm = json_util::optional_member(value, "arm");
  if (kind && !one_arm) {
    if (arm != nullptr) {
      json_util::add_warning(
          issues, path + ".arm",
          std::string("not used by a ") + to_string(*kind) + " segment, ignored");
    }
  } else if (arm == nullptr) {
    if (kind) {
      json_util::add_error(issues, path + ".arm",
                           "required key is missing for a one_arm_transit segment");
    }
  } else if (const auto a = json_util::read_integer(*arm, path + ".arm", issues, 0, 1)) {
    out.arm = static_cast<int>(*a);
  }

  const Json* waypoints = json_util::required_member(value, "waypoints", path, issues);
  if (waypoints == nullptr) return;
  const std::string waypoints_path = path + ".waypoints";
  const Json::array_t* list = json_util::read_array(*waypoints, waypoints_path, issues,
                                                    kMinWaypoints, kUnlimited, "waypoints");
  if (list == nullptr) return;
  out.waypoints.resize(list->size());
  for (std::size_t w = 0; w < list->size(); ++w) {
    json_util::read_config((*list)[w], json_util::index_path(waypoints_path, w), arms, issues,
                           out.waypoints[w]);
  }
}

void read_stats(const Json& value, Issues& issues, std::map<std::string, double>& out) {
  if (!json_util::expect_object(value, "stats", issues)) return;
  for (auto it = value.begin(); it != value.end(); ++it) {
    const std::string path = json_util::key_path("stats", it.key());
    if (const auto x = json_util::read_number(it.value(), path, issues)) out[it.key()] = *x;
  }
}

OrderedJson plan_to_ordered_json(const Plan& plan) {
  OrderedJson stats = OrderedJson::object();
  for (const auto& [key, value] : plan.stats) stats[key] = value;
  OrderedJson segments = OrderedJson::array();
  for (const PlanSegment& s : plan.segments) {
    OrderedJson segment = {{"kind", to_string(s.kind)}};
    if (s.kind != SegmentKind::TwoArmTransit) segment["pairing"] = s.pairing;
    if (s.kind == SegmentKind::OneArmTransit) segment["arm"] = s.arm;
    OrderedJson waypoints = OrderedJson::array();
    for (const Config& c : s.waypoints) waypoints.push_back(json_util::config_to_json(c));
    segment["waypoints"] = std::move(waypoints);
    segments.push_back(std::move(segment));
  }
  return {{"format", kFormat},         {"scene", plan.scene},
          {"planner", plan.planner},   {"status", to_string(plan.status)},
          {"message", plan.message},   {"seed", plan.seed},
          {"stats", std::move(stats)}, {"segments", std::move(segments)}};
}

// FNV-1a 64, fed the canonical text piece by piece so that no copy of a large plan is built.
struct Fnv1a {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  void add(std::string_view bytes) {
    for (const char c : bytes) {
      hash ^= static_cast<unsigned char>(c);
      hash *= 0x100000001b3ULL;
    }
  }
};

// The JSON text of a string, with bytes that are not UTF-8 replaced as the writers do.
std::string quoted(const std::string& s) {
  return Json(s).dump(-1, ' ', false, nlohmann::detail::error_handler_t::replace);
}

// An object's members in the tree's order, those `skip` names left out, each value written by
// `add(key, value)`.
template <class Skip, class Add>
void add_object(const Json& object, Fnv1a& out, Skip skip, Add add) {
  out.add("{");
  bool first = true;
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (skip(it.key())) continue;
    if (!first) out.add(",");
    first = false;
    out.add(quoted(it.key()));
    out.add(":");
    add(it.key(), it.value());
  }
  out.add("}");
}

// Canonical text: sorted keys (the tree keeps them so), no spaces, %.17g for floating point so
// that 2 and 2.0 agree, integers exactly (seeds exceed a double's 53 bits), null for what JSON
// cannot hold (the writers do the same).
void add_value(const Json& value, Fnv1a& out) {
  switch (value.type()) {
    case Json::value_t::object:
      add_object(
          value, out, [](const std::string&) { return false; },
          [&](const std::string&, const Json& member) { add_value(member, out); });
      return;
    case Json::value_t::array: {
      out.add("[");
      bool first = true;
      for (const Json& item : value) {
        if (!first) out.add(",");
        first = false;
        add_value(item, out);
      }
      out.add("]");
      return;
    }
    case Json::value_t::string:
      out.add(quoted(value.get_ref<const std::string&>()));
      return;
    case Json::value_t::boolean:
      out.add(value.get<bool>() ? "true" : "false");
      return;
    case Json::value_t::number_integer:
      out.add(std::to_string(value.get<std::int64_t>()));
      return;
    case Json::value_t::number_unsigned:
      out.add(std::to_string(value.get<std::uint64_t>()));
      return;
    case Json::value_t::number_float: {
      const double x = value.get<double>();
      if (!std::isfinite(x)) {
        out.add("null");
        return;
      }
      char text[32];
      const int n = std::snprintf(text, sizeof text, "%.17g", x);
      out.add(std::string_view(text, static_cast<std::size_t>(n)));
      return;
    }
    default:
      out.add("null");
      return;
  }
}

// "time_ms" and every phase time: the only things that differ between two runs of a plan.
bool is_timing_stat(std::string_view key) {
  constexpr std::string_view kSuffix = "_ms";
  return key.size() >= kSuffix.size() && key.substr(key.size() - kSuffix.size()) == kSuffix;
}

std::string document_digest(const Json& root) {
  Fnv1a out;
  const auto add_stat = [&](const std::string&, const Json& stat) { add_value(stat, out); };
  add_object(
      root, out, [](const std::string& key) { return key == "$schema"; },
      [&](const std::string& key, const Json& member) {
        if (key == "stats" && member.is_object()) {
          add_object(member, out, is_timing_stat, add_stat);
        } else {
          add_value(member, out);
        }
      });
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(out.hash));
  return hex;
}

}  // namespace

PlanReadResult read_plan(std::string_view text, const Scene& scene) {
  PlanReadResult result;
  Issues issues;
  const auto finish = [&]() { return json_util::take_issues(result, issues); };

  const std::optional<Json> doc = json_util::parse_object_document(
      text,
      {"$schema", "format", "scene", "planner", "status", "message", "seed", "stats", "segments"},
      issues);
  if (!doc) return finish();
  const Json& root = *doc;
  json_util::read_format_header(root, kFormat, issues);

  Plan plan;
  if (const Json* name = json_util::required_member(root, "scene", "", issues)) {
    plan.scene = json_util::read_string(*name, "scene", issues, 0, kUnlimited).value_or("");
  }
  if (const Json* planner = json_util::required_member(root, "planner", "", issues)) {
    plan.planner = json_util::read_string(*planner, "planner", issues, 0, kUnlimited).value_or("");
  }
  std::optional<PlanStatus> status;
  if (const Json* s = json_util::required_member(root, "status", "", issues)) {
    if (const auto index = json_util::read_choice(*s, "status", issues, kPlanStatusNames)) {
      status = static_cast<PlanStatus>(*index);
      plan.status = *status;
    }
  }
  if (const Json* message = json_util::optional_member(root, "message")) {
    plan.message = json_util::read_string(*message, "message", issues, 0, kUnlimited).value_or("");
  }
  if (const Json* seed = json_util::optional_member(root, "seed")) {
    plan.seed = json_util::read_unsigned(*seed, "seed", issues).value_or(0);
  }
  if (const Json* stats = json_util::optional_member(root, "stats")) {
    read_stats(*stats, issues, plan.stats);
  }

  const Json* segments = json_util::optional_member(root, "segments");
  if (segments == nullptr && status == PlanStatus::Solved) {
    json_util::add_error(issues, "segments", "required key is missing for a solved plan");
  }
  if (segments != nullptr) {
    if (const Json::array_t* list = json_util::expect_array(*segments, "segments", issues)) {
      if (status && *status != PlanStatus::Solved && !list->empty()) {
        json_util::add_error(issues, "segments",
                             std::string("only a solved plan carries segments (got ") +
                                 std::to_string(list->size()) + " with status \"" +
                                 to_string(*status) + "\")");
      } else {
        std::array<json_util::ArmJoints, 2> arms;
        for (std::size_t i = 0; i < 2; ++i) {
          arms[i].joints = scene.arms[i].links.size();
          arms[i].name = scene.arms[i].name;
        }
        plan.segments.resize(list->size());
        for (std::size_t k = 0; k < list->size(); ++k) {
          read_segment((*list)[k], json_util::index_path("segments", k), arms, issues,
                       plan.segments[k]);
        }
      }
    }
  }

  if (!json_util::has_errors(issues)) result.plan = std::move(plan);
  return finish();
}

Plan parse_plan(std::string_view text, const Scene& scene) {
  PlanReadResult r = read_plan(text, scene);
  return json_util::read_or_throw(r.plan, r.errors);
}

nlohmann::json plan_to_json(const Plan& plan) {
  return Json(plan_to_ordered_json(plan));
}

std::string write_plan(const Plan& plan, int indent) {
  return json_util::dump_pretty(plan_to_ordered_json(plan), indent);
}

std::string plan_digest(const Plan& plan) {
  return document_digest(plan_to_json(plan));
}

std::string plan_document_digest(std::string_view text) {
  Issues issues;
  const std::optional<Json> doc = json_util::parse_document(text, issues);
  if (doc && json_util::expect_object(*doc, "", issues)) {
    if (const Json* format = json_util::required_member(*doc, "format", "", issues)) {
      json_util::read_choice(*format, "format", issues, {kFormat});
    }
  }
  json_util::close_issues(issues);
  if (json_util::has_errors(issues)) throw InputError(std::move(issues.errors));
  return document_digest(*doc);
}

}  // namespace dualarm

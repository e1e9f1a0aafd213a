// The options of plan, one row each in rows(): name, planners, type and range, label and doc, and
// where the value goes in PlanOptions; most rows come from the lists the settings structs declare
// their fields with (settings_field.h). Reading with range checks, the checks of settings given
// as structs, defaults, normalising, the key list and planOptionSchema all come from the table.

#include "api_detail.h"
#include "dualarm/api.h"
#include "json_util.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace dualarm::api {
namespace {

using json_util::Issues;
using json_util::Json;
using json_util::OrderedJson;
using json_util::Sign;

// The planners an option applies to: bit p - 1 for planner p.
using PlannerSet = unsigned;
constexpr PlannerSet kP1 = 1;
constexpr PlannerSet kP2 = 2;
constexpr PlannerSet kP3 = 4;
constexpr PlannerSet kEvery = kP1 | kP2 | kP3;

bool applies(PlannerSet set, int planner) {
  return planner >= 1 && planner <= 3 && ((set >> (planner - 1)) & 1U) != 0;
}

enum class Kind { Planner, Grid, Seed, Boolean, Integer, Number, Choice };

// Where a row's value is kept, as the document writes it (a choice as its index, an angle in
// degrees): get reads it from the options, set writes a value the row has read and checked.
struct Access {
  Json (*get)(const PlanOptions&) = nullptr;
  void (*set)(PlanOptions&, const Json&) = nullptr;
};

template <class T>
Json encode(const T& v) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<std::int64_t>(v);
  } else {
    return v;
  }
}

template <class T>
void decode(const Json& j, T& out) {
  if constexpr (std::is_enum_v<T>) {
    out = static_cast<T>(j.get<std::int64_t>());
  } else {
    out = j.get<T>();
  }
}

// The member at the end of `path` from PlanOptions, such as &PlanOptions::planner2 then
// &Planner2Settings::cgrasp then &CgraspSettings::max_cells.
template <auto... Path>
constexpr Access field() {
  return {[](const PlanOptions& o) { return encode((o.*....*Path)); },
          [](PlanOptions& o, const Json& j) { decode(j, (o.*....*Path)); }};
}

constexpr Access kGrid{[](const PlanOptions& o) {
                         const Planner1Settings& p = o.planner1;
                         return Json::array({p.grid_x, p.grid_y, p.grid_theta});
                       },
                       [](PlanOptions& o, const Json& j) {
                         o.planner1.grid_x = j[0].get<int>();
                         o.planner1.grid_y = j[1].get<int>();
                         o.planner1.grid_theta = j[2].get<int>();
                       }};

// In the order of each enum, so that a choice's index casts to it.
const std::initializer_list<std::string_view> kArbitrationNames = {"min_plus_max", "sum"};
const std::initializer_list<std::string_view> kBarPotentialNames = {"control_points", "cobj_nf1"};
const std::initializer_list<std::string_view> kPlacementNames = {"run_ends", "roomiest"};
const std::initializer_list<std::string_view> kSuccessorNames = {"goal_then_size", "index"};

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Row {
  std::string_view name;
  PlannerSet planners = kEvery;
  Kind kind = Kind::Number;
  // Integer: [int_lo, int_hi]. Number: finite, of `sign`, at least lo (more than lo when
  // open_low), at most hi.
  std::int64_t int_lo = 0;
  std::int64_t int_hi = 0;
  Sign sign = Sign::Any;
  std::optional<double> lo{};
  double hi = kInfinity;
  bool open_low = false;
  const std::initializer_list<std::string_view>* choices = nullptr;  // Choice
  std::string_view unit{};                                           // of the value, or none
  bool degrees = false;  // kept in radians, written in degrees
  // Where each planner keeps it (one Access for the options every planner shares).
  Access p1{};
  Access p2{};
  Access p3{};
  std::string_view label{};  // a few words for a form
  std::string_view doc{};    // one line: what it does

  const Access& at(int planner) const { return planner == 2 ? p2 : planner == 3 ? p3 : p1; }
  // The value `planner` keeps, as the document writes it.
  Json get(int planner, const PlanOptions& o) const {
    const Json kept = at(planner).get(o);
    return degrees ? Json(kept.get<double>() * 180.0 / kPi) : kept;
  }
  // Keeps a value the row has read and checked.
  void set(int planner, PlanOptions& o, const Json& v) const {
    at(planner).set(o, degrees ? Json(v.get<double>() * kPi / 180.0) : v);
  }

  // The row with a unit; in degrees (under `key`, its field's name ending in _rad); under a key
  // other than its field's name.
  constexpr Row with_unit(std::string_view u) const {
    Row r = *this;
    r.unit = u;
    return r;
  }
  constexpr Row in_degrees(std::string_view key = {}) const {
    Row r = (key.empty() ? *this : keyed(key)).with_unit("deg");
    r.degrees = true;
    return r;
  }
  constexpr Row keyed(std::string_view key) const {
    Row r = *this;
    r.name = key;
    return r;
  }
};

constexpr Row integer(std::int64_t lo, std::int64_t hi) {
  Row r;
  r.kind = Kind::Integer;
  r.int_lo = lo;
  r.int_hi = hi;
  return r;
}

constexpr Row number(Sign sign, std::optional<double> lo = {}, double hi = kInfinity,
                     bool open_low = false) {
  Row r;
  r.kind = Kind::Number;
  r.sign = sign;
  r.lo = lo;
  r.hi = hi;
  r.open_low = open_low;
  return r;
}

Row kind(Kind k) {
  Row r;
  r.kind = k;
  return r;
}

// One of kPlanners; any other integer is "unknown planner 4 (available: 1, 2, 3)".
Row planner_number() {
  Row r =
      integer(std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());
  r.kind = Kind::Planner;
  return r;
}

Row choice(const std::initializer_list<std::string_view>& names) {
  Row r = kind(Kind::Choice);
  r.choices = &names;
  return r;
}

// The row of `type` with its name (unless keyed), planners, where it goes, label and doc.
Row row(Row type, std::string_view name, PlannerSet planners, Access p1, Access p2, Access p3,
        std::string_view label, std::string_view doc) {
  if (type.name.empty()) type.name = name;
  type.planners = planners;
  type.p1 = p1;
  type.p2 = p2;
  type.p3 = p3;
  type.label = label;
  type.doc = doc;
  return type;
}

// Each planner's settings, and the options that every planner shares.
using O = PlanOptions;
using P1 = Planner1Settings;
using P2 = Planner2Settings;
using P3 = Planner3Settings;
template <auto... Path>
constexpr Access one = field<Path...>();
constexpr Access none{};

// The rows of the lists the settings structs declare their fields with (settings_field.h): the
// options every planner shares (api.h), and each planner's own.
#define DUALARM_SHARED_ROW(type, name, value, range, label, doc) \
  row(range, #name, kEvery, one<&O::name>, one<&O::name>, one<&O::name>, label, doc),
#define DUALARM_PLANNER1_ROW(type, name, value, range, label, doc) \
  row(range, #name, kP1, one<&O::planner1, &P1::name>, none, none, label, doc),
#define DUALARM_PLANNER2_ROW(type, name, value, range, label, doc) \
  row(range, #name, kP2, none, one<&O::planner2, &P2::name>, none, label, doc),
#define DUALARM_PLANNER3_ROW(type, name, value, range, label, doc) \
  row(range, #name, kP3, none, none, one<&O::planner3, &P3::name>, label, doc),
// and of the groups several planners hold: the arbitration, the transits, the grasp grids
#define DUALARM_ARBITRATION_ROW(type, name, value, range, label, doc)                          \
  row(range, #name, kP1 | kP3, one<&O::planner1, &P1::arbitration, &ArbitrationOptions::name>, \
      none, one<&O::planner3, &P3::arbitration, &ArbitrationOptions::name>, label, doc),
#define DUALARM_TRANSIT_ROW(type, name, value, range, label, doc)                   \
  row(range, #name, kEvery, one<&O::planner1, &P1::transit, &TransitOptions::name>, \
      one<&O::planner2, &P2::transit, &TransitOptions::name>,                       \
      one<&O::planner3, &P3::transit, &TransitOptions::name>, label, doc),
#define DUALARM_GRASP_GRID_ROW(type, name, value, range, label, doc)                          \
  row(range, #name, kP2 | kP3, none, one<&O::planner2, &P2::cgrasp, &GraspGridOptions::name>, \
      one<&O::planner3, &P3::chain, &GraspGridOptions::name>, label, doc),

// Bounds past which a setting is surely a mistake; the reasons are in docs/api.md. The rows are
// in docs/api.md's order, the lists' among the others.
const std::vector<Row>& rows() {
  // a list's rows, each with its comma, then the next row, which clang-format would join
  // clang-format off
  static const std::vector<Row> table = {
      DUALARM_PLAN_PLANNER_OPTION(DUALARM_SHARED_ROW)
      row(kind(Kind::Grid), "grid", kP1, kGrid, none, none, "grid NX×NY×NΘ",
          "cells of the bar's grid over the workspace's width and height and over a full turn"),
      DUALARM_PLAN_RUN_OPTIONS(DUALARM_SHARED_ROW)
      DUALARM_PLANNER1_REGRASP_OPTIONS(DUALARM_PLANNER1_ROW)
      DUALARM_ARBITRATION_OPTIONS(DUALARM_ARBITRATION_ROW)
      DUALARM_PLANNER3_BAR_OPTION(DUALARM_PLANNER3_ROW)
      DUALARM_PLANNER1_CLOSENESS_OPTIONS(DUALARM_PLANNER1_ROW)
      DUALARM_TRANSIT_STEP_OPTION(DUALARM_TRANSIT_ROW)
      DUALARM_PLANNER1_OPTIONS(DUALARM_PLANNER1_ROW)
      DUALARM_TRANSIT_SHORTCUTS_OPTION(DUALARM_TRANSIT_ROW)
      DUALARM_GRASP_GRID_OPTIONS(DUALARM_GRASP_GRID_ROW)
      DUALARM_PLANNER2_OPTIONS(DUALARM_PLANNER2_ROW)
      DUALARM_PLANNER3_OPTIONS(DUALARM_PLANNER3_ROW)
      DUALARM_PLAN_PROGRESS_OPTION(DUALARM_SHARED_ROW)
  };
  // clang-format on
  return table;
}
#undef DUALARM_SHARED_ROW
#undef DUALARM_PLANNER1_ROW
#undef DUALARM_PLANNER2_ROW
#undef DUALARM_PLANNER3_ROW
#undef DUALARM_ARBITRATION_ROW
#undef DUALARM_TRANSIT_ROW
#undef DUALARM_GRASP_GRID_ROW

// The row's value at `path`, read and checked as the document writes it; nothing when refused.
std::optional<Json> read_value(const Row& r, const Json& v, const std::string& path,
                               Issues& issues) {
  switch (r.kind) {
    case Kind::Planner:
    case Kind::Integer: {
      const auto x = json_util::read_integer(v, path, issues, r.int_lo, r.int_hi);
      if (!x) return std::nullopt;
      if (r.kind == Kind::Planner && !detail::is_planner(*x)) {
        add_error(issues, path, detail::unknown_planner(*x));
        return std::nullopt;
      }
      return Json(*x);
    }
    case Kind::Grid: {
      const auto* cells = json_util::read_array(v, path, issues, 3, 3, "entries [nx, ny, ntheta]");
      if (cells == nullptr) return std::nullopt;
      const auto nx =
          json_util::read_integer((*cells)[0], path + "[0]", issues, kMinGridCells, kMaxGridCells);
      const auto ny =
          json_util::read_integer((*cells)[1], path + "[1]", issues, kMinGridCells, kMaxGridCells);
      const auto nt = json_util::read_integer((*cells)[2], path + "[2]", issues, kMinThetaCells,
                                              kMaxThetaCells);
      if (!nx || !ny || !nt) return std::nullopt;
      return Json::array({*nx, *ny, *nt});
    }
    case Kind::Seed: {
      const auto x = json_util::read_unsigned(v, path, issues);
      return x ? std::optional<Json>(Json(*x)) : std::nullopt;
    }
    case Kind::Boolean: {
      const auto b = json_util::read_boolean(v, path, issues);
      return b ? std::optional<Json>(Json(*b)) : std::nullopt;
    }
    case Kind::Number: {
      const auto x = json_util::read_number_within(v, path, issues, r.sign, r.lo, r.hi, r.open_low);
      return x ? std::optional<Json>(Json(*x)) : std::nullopt;
    }
    case Kind::Choice: {
      const auto k = json_util::read_choice(v, path, issues, *r.choices);
      return k ? std::optional<Json>(Json(static_cast<std::int64_t>(*k))) : std::nullopt;
    }
  }
  return std::nullopt;
}

// A kept value as the document writes it: a choice by its name.
Json document_value(const Row& r, const Json& kept) {
  if (r.kind != Kind::Choice) return kept;
  const auto k = kept.get<std::int64_t>();
  const auto n = static_cast<std::int64_t>(r.choices->size());
  // an enum value of no name (cast by a C++ caller) is refused as the number it is
  return k >= 0 && k < n ? Json(std::string(*(r.choices->begin() + k))) : kept;
}

// The planner whose default a row reports for a document of `planner`: that planner when the
// row applies to it, else the first it applies to.
int default_planner(const Row& r, int planner) {
  if (applies(r.planners, planner)) return planner;
  for (const int p : kPlanners) {
    if (applies(r.planners, p)) return p;
  }
  return kPlanners.front();
}

// "unknown key (the options are planner, grid, ...)" for each key of no row: a misspelt setting
// would otherwise be silently ignored.
void refuse_unknown_keys(const Json& root, Issues& issues) {
  static const std::string known = [] {
    std::string names;
    for (const Row& r : rows()) names += (names.empty() ? "" : ", ") + std::string(r.name);
    return names;
  }();
  for (auto it = root.begin(); it != root.end(); ++it) {
    const auto is_key = [&](const Row& r) { return r.name == it.key(); };
    if (std::none_of(rows().begin(), rows().end(), is_key)) {
      add_error(issues, json_util::key_path("", it.key()),
                "unknown key (the options are " + known + ")");
    }
  }
}

void read_options(const Json& root, Issues& issues, PlanOptions& out) {
  if (!json_util::expect_object(root, "", issues)) return;
  refuse_unknown_keys(root, issues);
  for (const Row& r : rows()) {
    const Json* v = json_util::optional_member(root, r.name);
    if (v == nullptr) continue;
    const std::optional<Json> value = read_value(r, *v, std::string(r.name), issues);
    if (!value) continue;
    for (const int p : kPlanners) {
      if (applies(r.planners, p)) r.set(p, out, *value);
    }
  }
}

// JSON has no infinity: an unbounded side is left out of the schema.
void put_bound(Json& out, const char* key, double x) {
  if (std::isfinite(x)) out[key] = x;
}

Json schema_row(const Row& r) {
  static const char* const kTypes[] = {"planner", "grid",   "seed",  "boolean",
                                       "integer", "number", "choice"};
  Json j;
  j["name"] = r.name;
  Json planners = Json::array();
  Json defaults = Json::object();
  const PlanOptions options;
  for (const int p : kPlanners) {
    if (!applies(r.planners, p)) continue;
    planners.push_back(p);
    defaults[std::to_string(p)] = document_value(r, r.get(p, options));
  }
  j["planners"] = std::move(planners);
  j["type"] = kTypes[static_cast<int>(r.kind)];
  if (r.kind == Kind::Integer) {
    j["min"] = r.int_lo;
    j["max"] = r.int_hi;
  } else if (r.kind == Kind::Number) {
    if (r.lo) put_bound(j, "min", *r.lo);
    if (!r.lo && r.sign != Sign::Any) j["min"] = 0.0;
    j["min_exclusive"] = r.lo ? r.open_low : r.sign == Sign::Positive;
    put_bound(j, "max", r.hi);
  } else if (r.kind == Kind::Grid) {
    j["min"] = {kMinGridCells, kMinGridCells, kMinThetaCells};
    j["max"] = {kMaxGridCells, kMaxGridCells, kMaxThetaCells};
  } else if (r.kind == Kind::Choice) {
    j["choices"] = *r.choices;
  } else if (r.kind == Kind::Planner) {
    j["choices"] = kPlanners;
  }
  if (!r.unit.empty()) j["unit"] = r.unit;
  j["defaults"] = std::move(defaults);
  j["label"] = r.label;
  j["doc"] = r.doc;
  return j;
}

}  // namespace

std::vector<std::string_view> plan_option_keys() {
  std::vector<std::string_view> keys;
  for (const Row& r : rows()) keys.push_back(r.name);
  return keys;
}

PlanOptions read_plan_options(std::string_view options_text) {
  PlanOptions options;
  if (options_text.empty()) return options;
  Issues issues;
  if (const std::optional<Json> doc = json_util::parse_document(options_text, issues)) {
    read_options(*doc, issues, options);
  }
  json_util::close_issues(issues);
  if (json_util::has_errors(issues)) {
    throw detail::in_document(InputError(std::move(issues.errors)), "options");
  }
  return options;
}

void check_plan_options(const PlanOptions& options) {
  Issues issues;
  for (const Row& r : rows()) {
    // the planner's own settings and those of every planner; of an unknown planner, its number
    const bool number = r.kind == Kind::Planner;
    if (!number && !applies(r.planners, options.planner)) continue;
    const Json value = document_value(r, r.get(number ? 1 : options.planner, options));
    read_value(r, value, std::string(r.name), issues);
  }
  if (json_util::has_errors(issues)) {
    throw detail::in_document(InputError(std::move(issues.errors)), "options");
  }
}

std::string normalized_plan_options(std::string_view options_text) {
  // refuses what cannot be read, with its paths
  const int planner = read_plan_options(options_text).planner;
  // A key that several planners share gives the default of the document's planner: what that
  // planner runs with when the key is left out (Planner 3 sums the ends' potentials).
  const PlanOptions defaults;
  OrderedJson out;
  for (const Row& r : rows()) {
    const Json value = document_value(r, r.get(default_planner(r, planner), defaults));
    out[std::string(r.name)] = OrderedJson::parse(value.dump());
  }
  // the document's values as it wrote them: degrees converted twice might not come back exactly
  if (!options_text.empty()) {
    const auto doc = OrderedJson::parse(options_text.begin(), options_text.end());
    for (auto it = doc.begin(); it != doc.end(); ++it) out[it.key()] = it.value();
  }
  return out.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string plan_option_schema() {
  Json out = Json::array();
  for (const Row& r : rows()) out.push_back(schema_row(r));
  return out.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace dualarm::api

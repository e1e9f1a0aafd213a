#include "support.h"

#include "dualarm/api.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

using namespace dualarm;
using namespace dualarm::test;
using nlohmann::json;

namespace {

// A bound as docs/api.md writes it: 100000, but 1e8 for a large power of ten.
std::string bound_text(const json& v) {
  if (v.is_number_integer() || v.is_number_unsigned()) {
    const double x = v.get<double>();
    const double e = std::log10(x);
    if (x >= 1e6 && e == std::floor(e)) return "1e" + std::to_string(static_cast<int>(e));
  }
  char text[32];
  std::snprintf(text, sizeof text, "%g", v.get<double>());
  return text;
}

// The type column of docs/api.md's options table for a schema row.
std::string type_text(const json& row) {
  const std::string type = row["type"];
  if (type == "planner") return "integer";
  if (type == "grid") return "`[nx, ny, ntheta]` integers";
  if (type == "seed") return "unsigned 64-bit integer";
  if (type == "boolean") return "boolean";
  if (type == "choice") {
    std::string t;
    for (const auto& c : row["choices"]) {
      t += t.empty() ? "`" : " or `";
      t += c.dump();
      t += "`";
    }
    return t;
  }
  // built by +=: GCC 12 warns falsely (-Wrestrict) on a literal + a string temporary
  std::string t = type == "integer" ? "integer, " : "number";
  const bool open = type == "number" && row["min_exclusive"].get<bool>();
  if (row.contains("min") && row.contains("max")) {
    if (type == "number") t += open ? ", > " : ", ";
    t += bound_text(row["min"]);
    t += open ? " and at most " : " to ";
    t += bound_text(row["max"]);
  } else if (row.contains("max")) {
    t += ", at most ";
    t += bound_text(row["max"]);
  } else {
    t += open ? " > " : " >= ";
    t += bound_text(row["min"]);
  }
  return t;
}

std::string value_text(const json& v) {
  if (v.is_number()) return bound_text(v);
  if (v.is_array()) {
    std::string t = "[";
    for (const auto& x : v) {
      if (t.size() > 1) t += ", ";
      t += value_text(x);
    }
    t += "]";
    return t;
  }
  return v.dump();
}

// The default column: the first planner's default, then each other planner's that differs.
std::string default_text(const json& row) {
  const auto& defaults = row["defaults"];
  const std::string first = value_text(defaults.begin().value());
  std::string t = "`";
  t += first;
  t += "`";
  for (auto it = std::next(defaults.begin()); it != defaults.end(); ++it) {
    const std::string other = value_text(it.value());
    if (other == first) continue;
    t += " (Planner ";
    t += it.key();
    t += ": `";
    t += other;
    t += "`)";
  }
  return t;
}

std::string trimmed(const std::string& s) {
  std::string t = s;
  while (!t.empty() && t.back() == ' ') t.pop_back();
  const auto a = t.find_first_not_of(' ');
  return a == std::string::npos ? std::string() : t.erase(0, a);
}

}  // namespace

TEST_CASE("docs/api.md's options table has the table's keys, types and defaults, in its order",
          "[plan_options]") {
  const json schema = json::parse(api::plan_option_schema());
  std::istringstream doc(read_repo_file("docs/api.md"));
  std::string line;
  while (std::getline(doc, line) && line != "### Plan options") {
  }
  std::vector<std::vector<std::string>> table;
  bool in_table = false;
  while (std::getline(doc, line)) {
    if (line.rfind("| `", 0) == 0) {
      in_table = true;
      // key, type and default: the first three cells
      std::vector<std::string> cells;
      std::istringstream row(line.substr(1));
      std::string cell;
      while (cells.size() < 3 && std::getline(row, cell, '|')) cells.push_back(trimmed(cell));
      table.push_back(cells);
    } else if (in_table) {
      break;
    }
  }
  REQUIRE(table.size() == schema.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    const json& row = schema[i];
    INFO(row.dump());
    const std::string key = table[i][0];
    CHECK(key.substr(1, key.size() - 2) == row["name"].get<std::string>());
    CHECK(table[i][1] == type_text(row));
    CHECK(table[i][2] == default_text(row));
  }
}

TEST_CASE("the schema has one row per key with a label, a doc and each planner's default",
          "[plan_options]") {
  const json schema = json::parse(api::plan_option_schema());
  const std::vector<std::string_view> keys = api::plan_option_keys();
  REQUIRE(schema.size() == keys.size());
  const json normalized = json::parse(api::normalized_plan_options(R"({"planner": 3})"));
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const json& row = schema[i];
    INFO(row.dump());
    CHECK(row["name"] == std::string(keys[i]));
    CHECK_FALSE(row["label"].get<std::string>().empty());
    CHECK_FALSE(row["doc"].get<std::string>().empty());
    CHECK(row["defaults"].size() == row["planners"].size());
    // a Planner 3 document reports Planner 3's defaults for the keys that apply to it
    if (row["defaults"].contains("3") && row["name"] != "planner") {
      CHECK(normalized[row["name"].get<std::string>()] == row["defaults"]["3"]);
    }
  }
  CHECK(schema[0]["choices"] == json::array({1, 2, 3}));
}

TEST_CASE("settings out of range in C++ are refused with the reader's messages, in its units",
          "[plan_options]") {
  api::PlanOptions options;
  CHECK_NOTHROW(api::check_plan_options(options));
  options.planner1.transit.step_rad = 1.0;
  options.planner1.grid_theta = 4;
  options.planner3.walk_probability = 2.0;  // Planner 3's: not checked for Planner 1
  CHECK_THROWS_WITH(api::check_plan_options(options),
                    "options.grid[2]: must be from 8 to 720 (got 4)\n"
                    "options.transit_step_deg: must be from 0.5 to 30 (got 57.29577951308232)");
  options = {};
  options.planner = 2;
  options.planner2.cgrasp.closeness_increments = 0.0;
  options.planner2.successor_order = static_cast<SuccessorOrder>(7);
  CHECK_THROWS_WITH(api::check_plan_options(options),
                    "options.closeness_increments: must be > 0 (got 0.0)\n"
                    "options.successor_order: must be \"goal_then_size\" or \"index\", got number");
  options = {};
  options.planner = 4;
  CHECK_THROWS_WITH(api::check_plan_options(options),
                    "options.planner: unknown planner 4 (available: 1, 2, 3)");
}

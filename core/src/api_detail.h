#pragma once
// Shared by the api's two files: api.cpp (documents in and out) and api_plan.cpp (running a
// planner), kept apart so that a program using only the first does not link every planner.

#include "dualarm/scene.h"
#include "dualarm/scene_io.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace dualarm::api::detail {

// With two documents in play, every path names its document so that "format: ..." is not
// ambiguous: "scene.arms[1]: ...", "options.grid: ...", "plan: ...".
InputError in_document(const InputError& error, std::string_view document);
// parse_scene with every path starting with "scene".
Scene parse_scene_of(std::string_view scene_text);

// "1, 2, 3": the numbers of kPlanners.
std::string planner_list();
bool is_planner(std::int64_t number);
// "unknown planner 4 (available: 1, 2, 3)".
std::string unknown_planner(std::int64_t number);

}  // namespace dualarm::api::detail

#pragma once
/// Reading and writing `dualarm-plan/1` documents.

#include "dualarm/plan.h"
#include "dualarm/scene_io.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <string_view>

namespace dualarm {

/// Reads a plan document: structure and types only (the path checker judges the motion).
/// Throws InputError with the JSON path of every problem. Arm vectors must have as many values as
/// the scene's arms have joints, so the scene is needed.
Plan parse_plan(std::string_view text, const Scene& scene);

nlohmann::json plan_to_json(const Plan& plan);
std::string write_plan(const Plan& plan, int indent = 2);

}  // namespace dualarm

#pragma once
/// Reading and writing `dualarm-plan/1` documents.

#include "dualarm/plan.h"
#include "dualarm/scene_io.h"

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dualarm {

/// What reading a plan found; `parse_plan` is the throwing form.
struct PlanReadResult {
  std::optional<Plan> plan;          // set when there is no error
  std::vector<InputIssue> errors;    // every rule broken (hostile-input limits stop at the first)
  std::vector<InputIssue> warnings;  // ignored extra keys and fields that do not apply
};

/// Reads a plan document: structure and types only (the path checker judges the motion).
/// Arm vectors must have as many values as the scene's arms have joints, so the scene is needed.
PlanReadResult read_plan(std::string_view text, const Scene& scene);

/// The same, throwing InputError with the JSON path of every problem.
Plan parse_plan(std::string_view text, const Scene& scene);

/// Writes every field a plan and each segment's kind use (a pairing for transfers and one-arm
/// transits, an arm for one-arm transits); read_plan(write_plan(p), scene) gives p back.
nlohmann::json plan_to_json(const Plan& plan);
std::string write_plan(const Plan& plan, int indent = 2);

/// A fingerprint of everything a plan says except how long it took: FNV-1a 64 (16 hex digits) of
/// its document with the stats whose key ends in "_ms" left out, keys sorted, floating-point
/// numbers written with %.17g and integers exactly. Equal plans from any machine give equal
/// digests; golden tests pin them.
std::string plan_digest(const Plan& plan);

/// The same digest of a plan document's text, read without a scene: it must be a JSON object whose
/// `format` is "dualarm-plan/1" (a top-level `$schema` is left out too). Throws InputError.
std::string plan_document_digest(std::string_view text);

}  // namespace dualarm

// libFuzzer target of the plan reader and the path checker: any input is read against the
// check-basic fixture scene without crash, hang or leak, and every message is valid UTF-8; a plan
// that is accepted is written, read back and written again to the same text, its digest is the
// digest of its document, and the path checker certifies it against the fixture scene the plan
// names (check-basic when it names none of them) without crashing and within its own contract.

#include "dualarm/api.h"
#include "dualarm/check.h"
#include "dualarm/plan_io.h"
#include "dualarm/scene_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <string_view>
#include <vector>

constexpr const char* kFuzzTarget = "plan_reader_fuzz";

#include "fuzz_support.h"

namespace {

// The fixture scenes of tests/data/plans: every arm has 2 joints, so a plan reads alike in each.
constexpr const char* kReadScene = "check-basic";
constexpr const char* kSceneNames[] = {"check-basic", "check-turn", "check-above",
                                       "check-above-same"};

// About a second under the sanitizers even when one stretch of failures runs through every
// motion (so max_violations does not stop the check): a motion longer than this many samples is
// refused as "structure", a motion's proof stops after kMaxProof configurations, and the check
// stops after kMaxMotions calls of keep_going (one per motion and one per 256 configurations of a
// proof). The fixtures need up to 1055 samples per motion and 80 motions.
constexpr long kMaxSamplesPerMotion = 1500;
constexpr long kMaxProof = 4096;
constexpr int kMaxMotions = 100;
constexpr int kMaxViolations = 4;

std::map<std::string, dualarm::Scene> load_scenes() {
  std::map<std::string, dualarm::Scene> scenes;
  for (const char* name : kSceneNames) {
    const std::string path =
        std::string(DUALARM_SOURCE_DIR) + "/tests/data/scenes/" + name + ".json";
    std::ifstream file(path, std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
    if (!file) fail("cannot read a fixture scene", path);
    scenes.emplace(name, dualarm::parse_scene(text));
  }
  return scenes;
}

const std::map<std::string, dualarm::Scene>& scenes() {
  static const std::map<std::string, dualarm::Scene> loaded = load_scenes();
  return loaded;
}

// What check.h promises of every report.
void require_report_contract(const dualarm::CheckReport& report, const dualarm::Plan& plan,
                             const std::string& written) {
  static const std::vector<std::string> rules = {
      "start",       "goal",      "continuity",  "bar-moves", "closure",
      "holding-arm", "collision", "joint-limit", "structure", "status"};
  if (report.violations.size() > static_cast<std::size_t>(kMaxViolations))
    fail("the checker reported more violations than max_violations", written);
  if (report.valid && (!report.violations.empty() || report.stopped))
    fail("the checker called a plan valid with violations or unchecked motions", written);
  if (!report.valid && report.violations.empty() && !report.stopped)
    fail("the checker refused a plan without a violation", written);
  for (const dualarm::Violation& v : report.violations) {
    require_printable(v.message);
    if (std::find(rules.begin(), rules.end(), v.rule) == rules.end())
      fail("a violation names an unknown rule", v.rule + "\n" + written);
    if (v.message.empty()) fail("a violation has no message", v.rule + "\n" + written);
    if (v.segment < -1 || v.segment >= static_cast<int>(plan.segments.size()))
      fail("a violation's segment is outside the plan", v.message + "\n" + written);
    const int waypoints =
        v.segment < 0
            ? 0
            : static_cast<int>(plan.segments[static_cast<std::size_t>(v.segment)].waypoints.size());
    if (v.waypoint < -1 || v.waypoint >= waypoints || (v.segment < 0 && v.waypoint != -1))
      fail("a violation's waypoint is outside its segment", v.message + "\n" + written);
    if (!(v.t >= 0.0 && v.t <= 1.0) || (v.t > 0.0 && v.waypoint + 1 >= waypoints))
      fail("a violation's t is outside its motion", v.message + "\n" + written);
  }
  const std::string answer = dualarm::api::check_report_json(report);
  if (!nlohmann::json::accept(answer)) fail("the checker's JSON answer does not parse", answer);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& fixtures = scenes();
  const dualarm::Scene& read_scene = fixtures.at(kReadScene);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const dualarm::PlanReadResult first = dualarm::read_plan(text, read_scene);
  require_printable(first.errors);
  require_printable(first.warnings);
  if (!first.plan) {
    if (first.errors.empty()) fail("a plan was rejected without an error", std::string(text));
    return 0;
  }
  if (!first.errors.empty()) fail("a plan was accepted with errors", first.errors[0].text());
  const dualarm::Plan& plan = *first.plan;

  const std::string written = dualarm::write_plan(plan);
  const dualarm::PlanReadResult second = dualarm::read_plan(written, read_scene);
  if (!second.plan) {
    fail("a written plan does not read back",
         second.errors.empty() ? written : second.errors[0].text());
  }
  if (!second.warnings.empty())
    fail("a written plan reads with warnings", second.warnings[0].text());
  if (dualarm::write_plan(*second.plan) != written)
    fail("a plan read back writes differently", written);
  if (dualarm::plan_digest(plan) != dualarm::plan_document_digest(written))
    fail("a plan's digest differs from its document's", written);

  const auto named = fixtures.find(plan.scene);
  const dualarm::Scene& scene = named == fixtures.end() ? read_scene : named->second;
  dualarm::CheckSettings settings;
  settings.max_violations = kMaxViolations;
  settings.max_samples_per_motion = kMaxSamplesPerMotion;
  settings.proof.max_evaluations = kMaxProof;
  int motions = 0;
  settings.keep_going = [&motions] { return ++motions <= kMaxMotions; };
  require_report_contract(dualarm::check_plan(scene, plan, settings), plan, written);
  return 0;
}

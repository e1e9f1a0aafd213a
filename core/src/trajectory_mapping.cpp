#include "dualarm/trajectory_mapping.h"

#include "json_util.h"
#include "trajectory_columns.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <set>
#include <utility>

namespace dualarm {
namespace {

using json_util::add_error;
using json_util::Issues;
using json_util::Json;

constexpr std::string_view kMappingFormat = "dualarm-mapping/1";
constexpr std::size_t kMaxNameChars = 100;  // as the scene's names
constexpr std::size_t kMaxRealJoints = 32;  // more than any lab arm has

// Every path of a mapping document starts with "mapping", whatever document carried it.
InputError in_mapping(std::vector<InputIssue> issues) {
  for (InputIssue& issue : issues) {
    const bool index = !issue.path.empty() && issue.path.front() == '[';
    issue.path = "mapping" + std::string(issue.path.empty() || index ? "" : ".") + issue.path;
  }
  return InputError(std::move(issues));
}

bool is_joint(const ArmMapping& arm, const std::string& name) {
  return std::find(arm.joints.begin(), arm.joints.end(), name) != arm.joints.end();
}

// The scene arm that `arm` names, or -1.
int read_scene_arm(const Json& value, const std::string& path, const Scene& scene, Issues& issues) {
  int scene_arm = -1;
  if (const Json* arm = json_util::required_member(value, "arm", path, issues)) {
    const std::string arm_path = path + ".arm";
    if (const auto name = json_util::read_string(*arm, arm_path, issues, 1, kMaxNameChars)) {
      for (int i = 0; i < 2; ++i) {
        if (scene_arm < 0 && scene.arms[static_cast<std::size_t>(i)].name == *name) scene_arm = i;
      }
      if (scene_arm < 0) {
        add_error(issues, arm_path,
                  "names no arm of the scene (its arms are " +
                      json_util::quote(scene.arms[0].name) + " and " +
                      json_util::quote(scene.arms[1].name) + "; got " + json_util::quote(*name) +
                      ")");
      }
    }
  }
  return scene_arm;
}

// The real arm's joints, in the controller's order, each named once; false when they are not.
bool read_joints(const Json& value, const std::string& path, Issues& issues, ArmMapping& out) {
  const Json* joints = json_util::required_member(value, "joints", path, issues);
  if (joints == nullptr) return false;
  const std::string joints_path = path + ".joints";
  const Json::array_t* list =
      json_util::read_array(*joints, joints_path, issues, 1, kMaxRealJoints, "joint names");
  if (list == nullptr) return false;
  bool joints_ok = true;
  for (std::size_t k = 0; k < list->size(); ++k) {
    const std::string joint_path = json_util::index_path(joints_path, k);
    auto name = json_util::read_string((*list)[k], joint_path, issues, 1, kMaxNameChars);
    if (!name) {
      joints_ok = false;
      continue;
    }
    if (is_joint(out, *name)) {
      add_error(issues, joint_path, "names joint " + json_util::quote(*name) + " twice");
      joints_ok = false;
    }
    out.joints.push_back(std::move(*name));
  }
  return joints_ok;
}

// What one map entry asks of the other entries and the real arm's joints.
struct MapCheck {
  int planar_joints = kMaxLinks;  // of the scene arm (kMaxLinks when it is not known)
  bool joints_ok = false;         // the real arm's joints were read whole
  std::vector<bool> seen;         // per planar joint: mapped already
  std::set<std::string> driven;   // the real joints mapped so far
};

// One entry of `map`: real = sign * planar + offset.
JointMapping read_map_entry(const Json& entry, const std::string& entry_path, const ArmMapping& out,
                            Issues& issues, MapCheck& check) {
  json_util::refuse_unknown_keys(entry, entry_path, {"planar", "joint", "sign", "offset"}, "keys",
                                 issues);
  JointMapping m;
  if (const Json* planar = json_util::required_member(entry, "planar", entry_path, issues)) {
    const auto p = json_util::read_integer(*planar, entry_path + ".planar", issues, 0,
                                           check.planar_joints - 1);
    if (p) {
      m.planar = static_cast<int>(*p);
      if (check.seen[static_cast<std::size_t>(*p)]) {
        add_error(issues, entry_path + ".planar",
                  "planar joint " + std::to_string(*p) + " is mapped twice");
      }
      check.seen[static_cast<std::size_t>(*p)] = true;
    }
  }
  if (const Json* joint = json_util::required_member(entry, "joint", entry_path, issues)) {
    const std::string joint_path = entry_path + ".joint";
    if (auto name = json_util::read_string(*joint, joint_path, issues, 1, kMaxNameChars)) {
      if (check.joints_ok && !is_joint(out, *name)) {
        add_error(issues, joint_path,
                  "names no joint of " + json_util::quote(out.name) + " (got " +
                      json_util::quote(*name) + ")");
      } else if (!check.driven.insert(*name).second) {
        add_error(issues, joint_path, "joint " + json_util::quote(*name) + " is driven twice");
      }
      m.joint = std::move(*name);
    }
  }
  if (const Json* sign = json_util::required_member(entry, "sign", entry_path, issues)) {
    const std::string sign_path = entry_path + ".sign";
    if (const auto x = json_util::read_number(*sign, sign_path, issues)) {
      if (*x == 1.0 || *x == -1.0) {
        m.sign = *x;
      } else {
        add_error(issues, sign_path,
                  "must be 1 or -1 (got " + json_util::format_value(*sign) + ")");
      }
    }
  }
  if (const Json* offset = json_util::optional_member(entry, "offset")) {
    if (const auto x = json_util::read_number(*offset, entry_path + ".offset", issues)) {
      m.offset = *x;
    }
  }
  return m;
}

// `map`: one entry per planar joint of the scene arm, each driving a real joint once.
void read_map(const Json& value, const std::string& path, const Scene& scene, int scene_arm,
              Issues& issues, ArmMapping& out, MapCheck& check) {
  const Json* map = json_util::required_member(value, "map", path, issues);
  if (map == nullptr) return;
  const std::string map_path = path + ".map";
  const Json::array_t* list = json_util::read_array(*map, map_path, issues, 1,
                                                    static_cast<std::size_t>(kMaxLinks), "entries");
  if (list == nullptr) return;
  check.seen.assign(static_cast<std::size_t>(kMaxLinks), false);
  for (std::size_t k = 0; k < list->size(); ++k) {
    const Json& entry = (*list)[k];
    const std::string entry_path = json_util::index_path(map_path, k);
    if (!json_util::expect_object(entry, entry_path, issues)) continue;
    out.mapped.push_back(read_map_entry(entry, entry_path, out, issues, check));
  }
  if (scene_arm < 0) return;
  for (int p = 0; p < check.planar_joints; ++p) {
    if (!check.seen[static_cast<std::size_t>(p)]) {
      add_error(issues, map_path,
                "planar joint " + std::to_string(p) + " of arm " +
                    json_util::quote(scene.arms[static_cast<std::size_t>(scene_arm)].name) +
                    " is not mapped (every one of its " + std::to_string(check.planar_joints) +
                    " joints must be)");
    }
  }
}

// `hold`: the other joints, at fixed values, in the document's order.
std::vector<std::pair<std::string, double>> read_hold(const Json& value, const std::string& path,
                                                      const ArmMapping& out, const MapCheck& check,
                                                      Issues& issues) {
  std::vector<std::pair<std::string, double>> held;
  const Json* hold = json_util::optional_member(value, "hold");
  const std::string hold_path = path + ".hold";
  if (hold == nullptr || !json_util::expect_object(*hold, hold_path, issues)) return held;
  for (auto it = hold->begin(); it != hold->end(); ++it) {
    const std::string joint_path = json_util::key_path(hold_path, it.key());
    const auto x = json_util::read_number(it.value(), joint_path, issues);
    if (check.joints_ok && !is_joint(out, it.key())) {
      add_error(
          issues, joint_path,
          "names no joint of " + json_util::quote(out.name) + " (its joints are listed in joints)");
    } else if (check.driven.count(it.key()) > 0) {
      add_error(issues, joint_path,
                "joint " + json_util::quote(it.key()) + " is both driven by map and held");
    }
    if (x) held.emplace_back(it.key(), *x);
  }
  return held;
}

// The joints of one real arm, read into `out`; false when something was wrong.
bool read_arm_mapping(const Json& value, const std::string& path, const Scene& scene,
                      Issues& issues, int& scene_arm, ArmMapping& out) {
  if (!json_util::expect_object(value, path, issues)) return false;
  const std::size_t errors_before = issues.errors.size();
  json_util::refuse_unknown_keys(value, path, {"arm", "name", "joints", "map", "hold"}, "keys",
                                 issues);
  scene_arm = read_scene_arm(value, path, scene, issues);
  if (const Json* name = json_util::required_member(value, "name", path, issues)) {
    if (auto text = json_util::read_string(*name, path + ".name", issues, 1, kMaxNameChars)) {
      out.name = std::move(*text);
    }
  }
  MapCheck check;
  check.joints_ok = read_joints(value, path, issues, out);
  if (scene_arm >= 0)
    check.planar_joints = scene.arms[static_cast<std::size_t>(scene_arm)].joints();
  read_map(value, path, scene, scene_arm, issues, out, check);
  const std::vector<std::pair<std::string, double>> held =
      read_hold(value, path, out, check, issues);
  // every real joint driven or held, held ones kept in the controller's order
  if (check.joints_ok) {
    for (const std::string& joint : out.joints) {
      const auto h = std::find_if(held.begin(), held.end(),
                                  [&](const auto& entry) { return entry.first == joint; });
      if (h != held.end()) {
        out.held.push_back(*h);
      } else if (check.driven.count(joint) == 0) {
        add_error(issues, path + ".joints",
                  "joint " + json_util::quote(joint) + " is neither driven by map nor held");
      }
    }
  }
  return issues.errors.size() == errors_before;
}

}  // namespace

TrajectoryMapping parse_mapping(std::string_view text, const Scene& scene) {
  Issues issues;
  TrajectoryMapping mapping;
  const std::optional<Json> doc = json_util::parse_document(text, issues);
  if (doc && json_util::expect_object(*doc, "", issues)) {
    json_util::refuse_unknown_keys(*doc, "", {"format", "description", "arms"}, "keys", issues);
    if (const Json* format = json_util::required_member(*doc, "format", "", issues)) {
      if (!format->is_string() || format->get_ref<const std::string&>() != kMappingFormat) {
        add_error(issues, "format",
                  "must be \"dualarm-mapping/1\" (got " + json_util::format_value(*format) + ")");
      }
    }
    if (const Json* description = json_util::optional_member(*doc, "description")) {
      json_util::read_string(*description, "description", issues, 0, 2000);
    }
    const Json* arms = json_util::required_member(*doc, "arms", "", issues);
    const Json::array_t* list =
        arms ? json_util::read_array(*arms, "arms", issues, 2, 2, "entries, one per scene arm")
             : nullptr;
    if (list != nullptr) {
      std::array<bool, 2> have{false, false};
      bool all_read = true;
      for (std::size_t k = 0; k < 2; ++k) {
        const std::string path = json_util::index_path("arms", k);
        int scene_arm = -1;
        ArmMapping arm;
        all_read = read_arm_mapping((*list)[k], path, scene, issues, scene_arm, arm) && all_read;
        if (scene_arm < 0) continue;
        auto index = static_cast<std::size_t>(scene_arm);
        // two scene arms of one name: the document's first entry of that name is arm 0
        if (have[index] && scene.arms[0].name == scene.arms[1].name) index = 1;
        if (have[index]) {
          add_error(issues, path + ".arm",
                    "arm " + json_util::quote(scene.arms[index].name) + " is mapped twice");
          all_read = false;
          continue;
        }
        have[index] = true;
        mapping.arms[index] = std::move(arm);
      }
      if (all_read && mapping.arms[0].name == mapping.arms[1].name) {
        add_error(issues, "arms[1].name",
                  "must differ from the other real arm's name (both are " +
                      json_util::quote(mapping.arms[0].name) + ")");
      } else if (all_read) {
        // the export's column names: unique, and none of them "time" or a grip column
        std::set<std::string> names = {"time"};
        const std::optional<TrajectoryMapping> m = mapping;
        for (std::size_t arm = 0; arm < 2; ++arm) names.insert(columns::grip_column(scene, m, arm));
        for (std::size_t arm = 0; arm < 2; ++arm) {
          for (const std::string& name : columns::arm_joint_names(scene, m, arm)) {
            if (!names.insert(name).second) {
              add_error(issues, json_util::index_path("arms", arm) + ".joints",
                        "the joint name " + json_util::quote(name) +
                            " would be used twice in the export (with 'time' and the "
                            "'<arm>_grip' columns)");
            }
          }
        }
      }
    }
  }
  json_util::close_issues(issues);
  if (json_util::has_errors(issues)) throw in_mapping(std::move(issues.errors));
  return mapping;
}

}  // namespace dualarm

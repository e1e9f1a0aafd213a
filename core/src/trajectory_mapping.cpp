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

// The joints of one real arm, read into `out`; false when something was wrong.
bool read_arm_mapping(const Json& value, const std::string& path, const Scene& scene,
                      Issues& issues, int& scene_arm, ArmMapping& out) {
  if (!json_util::expect_object(value, path, issues)) return false;
  const std::size_t errors_before = issues.errors.size();
  json_util::refuse_unknown_keys(value, path, {"arm", "name", "joints", "map", "hold"}, "keys",
                                 issues);

  scene_arm = -1;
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
  if (const Json* name = json_util::required_member(value, "name", path, issues)) {
    if (auto text = json_util::read_string(*name, path + ".name", issues, 1, kMaxNameChars)) {
      out.name = std::move(*text);
    }
  }

  // the real arm's joints, in the controller's order, each named once
  bool joints_ok = false;
  if (const Json* joints = json_util::required_member(value, "joints", path, issues)) {
    const std::string joints_path = path + ".joints";
    const Json::array_t* list =
        json_util::read_array(*joints, joints_path, issues, 1, kMaxRealJoints, "joint names");
    if (list != nullptr) {
      joints_ok = true;
      for (std::size_t k = 0; k < list->size(); ++k) {
        const std::string joint_path = json_util::index_path(joints_path, k);
        auto name = json_util::read_string((*list)[k], joint_path, issues, 1, kMaxNameChars);
        if (!name) {
          joints_ok = false;
          continue;
        }
        if (std::find(out.joints.begin(), out.joints.end(), *name) != out.joints.end()) {
          add_error(issues, joint_path, "names joint " + json_util::quote(*name) + " twice");
          joints_ok = false;
        }
        out.joints.push_back(std::move(*name));
      }
    }
  }
  const auto is_joint = [&](const std::string& name) {
    return std::find(out.joints.begin(), out.joints.end(), name) != out.joints.end();
  };
  const int planar_joints =
      scene_arm >= 0 ? scene.arms[static_cast<std::size_t>(scene_arm)].joints() : kMaxLinks;

  // one entry per planar joint: real = sign * planar + offset
  std::set<std::string> driven;
  if (const Json* map = json_util::required_member(value, "map", path, issues)) {
    const std::string map_path = path + ".map";
    const Json::array_t* list = json_util::read_array(
        *map, map_path, issues, 1, static_cast<std::size_t>(kMaxLinks), "entries");
    if (list != nullptr) {
      std::vector<bool> seen(static_cast<std::size_t>(kMaxLinks), false);
      for (std::size_t k = 0; k < list->size(); ++k) {
        const Json& entry = (*list)[k];
        const std::string entry_path = json_util::index_path(map_path, k);
        if (!json_util::expect_object(entry, entry_path, issues)) continue;
        json_util::refuse_unknown_keys(entry, entry_path, {"planar", "joint", "sign", "offset"},
                                       "keys", issues);
        JointMapping m;
        if (const Json* planar = json_util::required_member(entry, "planar", entry_path, issues)) {
          const auto p = json_util::read_integer(*planar, entry_path + ".planar", issues, 0,
                                                 planar_joints - 1);
          if (p) {
            m.planar = static_cast<int>(*p);
            if (seen[static_cast<std::size_t>(*p)]) {
              add_error(issues, entry_path + ".planar",
                        "planar joint " + std::to_string(*p) + " is mapped twice");
            }
            seen[static_cast<std::size_t>(*p)] = true;
          }
        }
        if (const Json* joint = json_util::required_member(entry, "joint", entry_path, issues)) {
          const std::string joint_path = entry_path + ".joint";
          if (auto name = json_util::read_string(*joint, joint_path, issues, 1, kMaxNameChars)) {
            if (joints_ok && !is_joint(*name)) {
              add_error(issues, joint_path,
                        "names no joint of " + json_util::quote(out.name) + " (got " +
                            json_util::quote(*name) + ")");
            } else if (!driven.insert(*name).second) {
              add_error(issues, joint_path,
                        "joint " + json_util::quote(*name) + " is driven twice");
            }
            m.joint = std::move(*name);
          }
        }
        if (const Json* sign = json_util::required_member(entry, "sign", entry_path, issues)) {
          const std::string sign_path = entry_path + ".sign";
          if (const auto s = json_util::read_number(*sign, sign_path, issues)) {
            if (*s == 1.0 || *s == -1.0) {
              m.sign = *s;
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
        out.mapped.push_back(std::move(m));
      }
      if (scene_arm >= 0) {
        for (int p = 0; p < planar_joints; ++p) {
          if (!seen[static_cast<std::size_t>(p)]) {
            add_error(issues, map_path,
                      "planar joint " + std::to_string(p) + " of arm " +
                          json_util::quote(scene.arms[static_cast<std::size_t>(scene_arm)].name) +
                          " is not mapped (every one of its " + std::to_string(planar_joints) +
                          " joints must be)");
          }
        }
      }
    }
  }

  // the other joints, at fixed values
  std::vector<std::pair<std::string, double>> held;
  if (const Json* hold = json_util::optional_member(value, "hold")) {
    const std::string hold_path = path + ".hold";
    if (json_util::expect_object(*hold, hold_path, issues)) {
      for (auto it = hold->begin(); it != hold->end(); ++it) {
        const std::string joint_path = json_util::key_path(hold_path, it.key());
        const auto x = json_util::read_number(it.value(), joint_path, issues);
        if (joints_ok && !is_joint(it.key())) {
          add_error(issues, joint_path,
                    "names no joint of " + json_util::quote(out.name) +
                        " (its joints are listed "
                        "in joints)");
        } else if (driven.count(it.key()) > 0) {
          add_error(issues, joint_path,
                    "joint " + json_util::quote(it.key()) + " is both driven by map and held");
        }
        if (x) held.emplace_back(it.key(), *x);
      }
    }
  }
  // every real joint driven or held, held ones kept in the controller's order
  if (joints_ok) {
    for (const std::string& joint : out.joints) {
      const auto h = std::find_if(held.begin(), held.end(),
                                  [&](const auto& entry) { return entry.first == joint; });
      if (h != held.end()) {
        out.held.push_back(*h);
      } else if (driven.count(joint) == 0) {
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

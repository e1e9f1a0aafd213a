#include "trajectory_columns.h"

#include <algorithm>

namespace dualarm {
namespace columns {
namespace {

// Two real arms with a joint name in common: every name is then prefixed with its arm's.
bool prefixed(const TrajectoryMapping& mapping) {
  for (const std::string& a : mapping.arms[0].joints) {
    for (const std::string& b : mapping.arms[1].joints) {
      if (a == b) return true;
    }
  }
  return false;
}

}  // namespace

std::string scene_arm_label(const Scene& scene, std::size_t arm) {
  const bool same = scene.arms[0].name == scene.arms[1].name;
  return same ? scene.arms[arm].name + std::to_string(arm + 1) : scene.arms[arm].name;
}

std::string output_arm_name(const Scene& scene, const std::optional<TrajectoryMapping>& mapping,
                            std::size_t arm) {
  return mapping ? mapping->arms[arm].name : scene_arm_label(scene, arm);
}

std::vector<std::string> arm_joint_names(const Scene& scene,
                                         const std::optional<TrajectoryMapping>& mapping,
                                         std::size_t arm) {
  std::vector<std::string> names;
  if (!mapping) {
    for (int k = 1; k <= scene.arms[arm].joints(); ++k) {
      names.push_back(scene_arm_label(scene, arm) + "_joint" + std::to_string(k));
    }
    return names;
  }
  const bool prefix = prefixed(*mapping);
  for (const std::string& joint : mapping->arms[arm].joints) {
    names.push_back(prefix ? mapping->arms[arm].name + "_" + joint : joint);
  }
  return names;
}

std::string grip_column(const Scene& scene, const std::optional<TrajectoryMapping>& mapping,
                        std::size_t arm) {
  return output_arm_name(scene, mapping, arm) + "_grip";
}

double entry_or_zero(const std::vector<double>& values, std::size_t k) {
  return k < values.size() ? values[k] : 0.0;
}

JointVectors sample_vectors(const TrajectorySample& sample,
                            const std::optional<TrajectoryMapping>& mapping) {
  JointVectors out;
  for (std::size_t arm = 0; arm < 2; ++arm) {
    const std::vector<double>& q = sample.config.arms[arm];
    const std::vector<double>& v = sample.velocity[arm];
    const std::vector<double>& a = sample.acceleration[arm];
    if (!mapping) {
      for (std::size_t k = 0; k < q.size(); ++k) {
        out.positions.push_back(q[k]);
        out.velocities.push_back(entry_or_zero(v, k));
        out.accelerations.push_back(entry_or_zero(a, k));
      }
      continue;
    }
    const ArmMapping& m = mapping->arms[arm];
    for (const std::string& joint : m.joints) {
      const auto driven = std::find_if(m.mapped.begin(), m.mapped.end(),
                                       [&](const JointMapping& j) { return j.joint == joint; });
      if (driven != m.mapped.end()) {
        const auto p = static_cast<std::size_t>(driven->planar);
        out.positions.push_back(driven->sign * entry_or_zero(q, p) + driven->offset);
        out.velocities.push_back(driven->sign * entry_or_zero(v, p));
        out.accelerations.push_back(driven->sign * entry_or_zero(a, p));
        continue;
      }
      const auto held = std::find_if(m.held.begin(), m.held.end(),
                                     [&](const auto& h) { return h.first == joint; });
      out.positions.push_back(held != m.held.end() ? held->second : 0.0);
      out.velocities.push_back(0.0);
      out.accelerations.push_back(0.0);
    }
  }
  return out;
}

const char* kind_text(GripKind kind) {
  return kind == GripKind::Grasp ? "grasp" : "release";
}

}  // namespace columns

std::vector<std::string> trajectory_joint_names(const Scene& scene,
                                                const std::optional<TrajectoryMapping>& mapping) {
  std::vector<std::string> names = columns::arm_joint_names(scene, mapping, 0);
  const std::vector<std::string> second = columns::arm_joint_names(scene, mapping, 1);
  names.insert(names.end(), second.begin(), second.end());
  return names;
}

}  // namespace dualarm

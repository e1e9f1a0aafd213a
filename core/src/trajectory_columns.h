#pragma once
// The columns of a trajectory export: each arm's name and joint names, with or without a mapping
// onto real arms, and a sample's joint vectors in that order. Internal to the core.

#include "dualarm/scene.h"
#include "dualarm/trajectory.h"
#include "dualarm/trajectory_mapping.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace dualarm::columns {

// A scene arm's name in the export's columns: its name, with its number (1 or 2) after it when
// both arms have the same name.
std::string scene_arm_label(const Scene& scene, std::size_t arm);

// The name of each arm as the export calls it: the real arm's, or the scene's without a mapping.
std::string output_arm_name(const Scene& scene, const std::optional<TrajectoryMapping>& mapping,
                            std::size_t arm);

// Arm `arm`'s joint names in the export: "<arm>_joint<k>", or the real arm's joints (prefixed with
// its name when both real arms share a joint name).
std::vector<std::string> arm_joint_names(const Scene& scene,
                                         const std::optional<TrajectoryMapping>& mapping,
                                         std::size_t arm);

// "<arm>_grip"
std::string grip_column(const Scene& scene, const std::optional<TrajectoryMapping>& mapping,
                        std::size_t arm);

struct JointVectors {
  std::vector<double> positions;
  std::vector<double> velocities;
  std::vector<double> accelerations;
};

// values[k], or 0 past its end.
double entry_or_zero(const std::vector<double>& values, std::size_t k);

// Both arms' joints in the export's order: the planar ones, or each real arm's full vector.
JointVectors sample_vectors(const TrajectorySample& sample,
                            const std::optional<TrajectoryMapping>& mapping);

// "grasp" or "release"
const char* kind_text(GripKind kind);

}  // namespace dualarm::columns

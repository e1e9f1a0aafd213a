#pragma once
/// The optional mapping of each planar joint onto a named joint of a real arm
/// (`dualarm-mapping/1`, docs/trajectory-format.md), and the joint names a trajectory export
/// gives its controller.

#include "dualarm/scene.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dualarm {

/// One planar joint driving one joint of a real arm: real = sign * planar + offset.
struct JointMapping {
  int planar = 0;       // index of the planar joint in its arm
  std::string joint;    // the real arm's joint name
  double sign = 1.0;    // +1 or -1
  double offset = 0.0;  // rad
};

/// A real arm standing in for one planar arm: its full joint list in controller order, each joint
/// either driven by a planar joint or held at a value.
struct ArmMapping {
  std::string name;                                  // the real arm's name
  std::vector<std::string> joints;                   // every joint of the real arm, in order
  std::vector<JointMapping> mapped;                  // one per planar joint of the scene's arm
  std::vector<std::pair<std::string, double>> held;  // the other joints, at fixed values (rad)
};

struct TrajectoryMapping {
  std::array<ArmMapping, 2> arms;  // for scene arm 0 and arm 1
};

/// Reads a `dualarm-mapping/1` document for `scene` (each scene arm named by its `arm` key, every
/// planar joint mapped exactly once, every real joint mapped or held exactly once, signs +-1,
/// finite offsets and values). Throws InputError with paths starting "mapping".
TrajectoryMapping parse_mapping(std::string_view text, const Scene& scene);

/// The controller's joint names: with a mapping, each real arm's joints in order; without one,
/// "<arm name>_joint<k>" (k from 1) for both arms.
std::vector<std::string> trajectory_joint_names(const Scene& scene,
                                                const std::optional<TrajectoryMapping>& mapping);

}  // namespace dualarm

#pragma once
// Numbers and poses in sentences for a person: messages, errors and labels. Internal to the core.

#include "dualarm/scene.h"

#include <string>

namespace dualarm::detail {

/// A number as "%.6g" prints it: "1e-06", "0.25", "60", "inf".
std::string number_text(double v);

/// A bar pose as "(x, y, theta deg)": metres, and the angle in degrees for a reader.
std::string pose_text(const Pose& p);

}  // namespace dualarm::detail

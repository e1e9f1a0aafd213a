#include "dualarm/trajectory_io.h"

#include <stdexcept>

namespace dualarm {}  // namespace dualarm

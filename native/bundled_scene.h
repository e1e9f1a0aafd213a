#pragma once
// A scene of the source tree the tool was built from (DUALARM_SOURCE_DIR, defined per target),
// for the benchmark tools.

#include "dualarm/scene.h"
#include "dualarm/scene_io.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dualarm::cli {

inline Scene bundled_scene(const std::string& relative) {
  const std::string path = std::string(DUALARM_SOURCE_DIR) + "/" + relative;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str());
}

}  // namespace dualarm::cli

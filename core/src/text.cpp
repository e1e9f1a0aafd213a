#include "text.h"

#include "dualarm/geometry.h"

#include <cstdio>

namespace dualarm::detail {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Built by +=: GCC 12 warns falsely (-Wrestrict) on a literal + a string temporary.
std::string pose_text(const Pose& p) {
  std::string s = "(";
  s += number_text(p.x);
  s += ", ";
  s += number_text(p.y);
  s += ", ";
  s += number_text(p.theta * 180.0 / kPi);
  s += " deg)";
  return s;
}

}  // namespace dualarm::detail

#pragma once
// Text that goes into SVG documents.

#include <cstddef>
#include <string>
#include <string_view>

namespace dualarm {

/// Names are untrusted: markup escaped (attributes are double-quoted), control bytes other than
/// tab and invalid UTF-8 replaced, so that XML 1.0 can hold the result; past `max_bytes` an
/// ellipsis ends it.
std::string xml_text(std::string_view s, std::size_t max_bytes = std::string_view::npos);

/// Coordinates: fixed-point with at most 2 decimals and no trailing zeros, so that the output is
/// byte-stable; not finite gives 0, and values are clamped to +-1e7 (nothing drawable lies
/// farther).
std::string svg_number(double v);

}  // namespace dualarm

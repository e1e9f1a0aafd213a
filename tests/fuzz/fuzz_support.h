#pragma once
// What the fuzz targets share: a failure that names the target and aborts (libFuzzer keeps the
// input), and the check that a message is valid UTF-8. A target defines kFuzzTarget, its name,
// before it includes this file.

#include "dualarm/scene_io.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "%s: %s\n%s\n", kFuzzTarget, what, detail.c_str());
  std::abort();
}

void require_printable(const std::string& text) {
  try {
    (void)nlohmann::json(text).dump();
  } catch (const nlohmann::json::exception&) {
    fail("a message is not valid UTF-8", text);
  }
}

void require_printable(const std::vector<dualarm::InputIssue>& issues) {
  for (const dualarm::InputIssue& issue : issues) require_printable(issue.text());
}

}  // namespace

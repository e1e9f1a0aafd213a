// libFuzzer target of the scene reader: any input is read without crash, hang or leak; a scene
// that is accepted is written, read back and written again to the same text; every message is
// valid UTF-8, because the CLI and the wasm module put messages into JSON answers.

#include "dualarm/scene_io.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scene_reader_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

void require_printable(const std::vector<dualarm::InputIssue>& issues) {
  for (const dualarm::InputIssue& issue : issues) {
    try {
      (void)nlohmann::json(issue.text()).dump();
    } catch (const nlohmann::json::exception&) {
      fail("a message is not valid UTF-8", issue.text());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const dualarm::SceneReadResult first = dualarm::read_scene(text);
  require_printable(first.errors);
  require_printable(first.warnings);
  if (!first.scene) {
    if (first.errors.empty()) fail("a scene was rejected without an error", std::string(text));
    return 0;
  }
  if (!first.errors.empty()) fail("a scene was accepted with errors", first.errors[0].text());

  const std::string written = dualarm::write_scene(*first.scene);
  const dualarm::SceneReadResult second = dualarm::read_scene(written);
  if (!second.scene) {
    fail("a written scene does not read back",
         second.errors.empty() ? written : second.errors[0].text());
  }
  if (!second.warnings.empty())
    fail("a written scene reads with warnings", second.warnings[0].text());
  if (dualarm::write_scene(*second.scene) != written) {
    fail("a scene read back writes differently", written);
  }
  return 0;
}

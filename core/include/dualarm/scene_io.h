#pragma once
/// Reading and writing `dualarm-scene/1` documents. The only place scenes meet JSON.

#include "dualarm/scene.h"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace dualarm {

constexpr std::size_t kMaxDocumentBytes = 16u * 1024u * 1024u;  // 16 MiB
constexpr int kMaxNestingDepth = 64;

/// One problem found in a document: its JSON path (`arms[1].links[2]`) and the rule it breaks.
struct InputIssue {
  std::string path;     // empty for the whole document
  std::string message;  // "link length must be > 0"

  std::string text() const;  // "arms[1].links[2]: link length must be > 0"
};

/// Bad external input: thrown once at the door with every issue found.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<InputIssue> issues);
  const std::vector<InputIssue>& issues() const { return issues_; }

 private:
  std::vector<InputIssue> issues_;
};

/// What reading a scene found; `parse_scene` is the throwing form.
struct SceneReadResult {
  std::optional<Scene> scene;        // set when there is no error
  std::vector<InputIssue> errors;    // every rule broken (hostile-input limits stop at the first)
  std::vector<InputIssue> warnings;  // ignored extra keys
};

/// Checks size and nesting depth of a JSON text without building a tree.
/// Returns an issue when the text is over `max_bytes` or nested deeper than `max_depth`.
std::optional<InputIssue> check_document_limits(std::string_view text,
                                                std::size_t max_bytes = kMaxDocumentBytes,
                                                int max_depth = kMaxNestingDepth);

/// What check_document_limits says of a document of `bytes` bytes over `max_bytes`: "document is
/// 20.0 MiB, over the 16 MiB limit"; without `bytes` (a stream cut at the limit), "document is
/// more than the 16 MiB limit".
std::string document_size_message(std::optional<std::uint64_t> bytes,
                                  std::size_t max_bytes = kMaxDocumentBytes);

/// Reads a scene document with every rule and default of the spec, including the check that
/// start and goal are collision-free and within joint limits.
SceneReadResult read_scene(std::string_view text);
/// The same, throwing InputError on any error.
Scene parse_scene(std::string_view text);

/// Writes a scene with every default made explicit; read_scene(write_scene(s)) gives s back.
nlohmann::json scene_to_json(const Scene& scene);
std::string write_scene(const Scene& scene, int indent = 2);

}  // namespace dualarm

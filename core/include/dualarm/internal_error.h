#pragma once
/// The third tier of outcome, beside a plan's status (no path: `failed`) and InputError (input
/// refused before any planning): the core broke its own invariant, such as a plan a planner built
/// that its own path checker rejects. Never the input's fault, never a status; the CLI exits 4
/// with its message and the wasm module throws it as an Error.

#include <stdexcept>
#include <string>

namespace dualarm {

class InternalError : public std::logic_error {
 public:
  /// what() is "internal error: " + `what`.
  explicit InternalError(const std::string& what) : std::logic_error("internal error: " + what) {}
};

}  // namespace dualarm

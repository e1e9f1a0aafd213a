// The JavaScript door of the core: registers the api functions with embind. No logic here.

#include "dualarm/api.h"

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <exception>
#include <string>

namespace {

using emscripten::val;

// The one place C++ errors become JS Errors, with the same message text. The Error is returned,
// not thrown: in Emscripten 3.1.6 a JS throw through the embind frames would skip the destructors
// of the arguments (the scene text, up to 16 MiB) on every bad input. dualarm_post.js throws it.
template <class F>
val guarded(F&& f) {
  try {
    return val(f());
  } catch (const std::exception& e) {
    return val::global("Error").new_(std::string(e.what()));
  } catch (...) {
    return val::global("Error").new_(std::string("unknown C++ exception"));
  }
}

val validate_scene(const std::string& scene) {
  return guarded([&] { return dualarm::api::validate_scene(scene); });
}

val describe_scene(const std::string& scene) {
  return guarded([&] { return dualarm::api::describe_scene(scene); });
}

val check_plan(const std::string& scene, const std::string& plan) {
  return guarded([&] { return dualarm::api::check_plan(scene, plan); });
}

val render_svg(const std::string& scene, const std::string& plan) {
  return guarded([&] { return dualarm::api::render_svg(scene, plan); });
}

val version() {
  return guarded([] { return dualarm::api::version(); });
}

}  // namespace

EMSCRIPTEN_BINDINGS(dualarm) {
  emscripten::function("validateScene", &validate_scene);
  emscripten::function("describeScene", &describe_scene);
  emscripten::function("checkPlan", &check_plan);
  emscripten::function("renderSvg", &render_svg);
  emscripten::function("version", &version);
}

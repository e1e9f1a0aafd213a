// The JavaScript door of the core: registers the api functions with embind. No logic here.

#include "dualarm/api.h"
#include "dualarm/scene_io.h"

#include <emscripten/bind.h>
#include <emscripten/heap.h>
#include <emscripten/val.h>

#include <exception>
#include <new>
#include <string>
#include <string_view>

namespace {

using emscripten::val;

// The one place C++ errors become JS Errors, with the same message text. The Error is returned,
// not thrown: in Emscripten 3.1.6 a JS throw through the embind frames would skip the destructors
// of the arguments (the scene text, up to 16 MiB) on every bad input. dualarm_post.js throws it.
// Running out of memory unwinds like any exception, so the module stays usable after it.
template <class F>
val guarded(F&& f) {
  try {
    return val(f());
  } catch (const std::bad_alloc&) {
    const std::size_t limit_mib = emscripten_get_heap_max() / (1024u * 1024u);
    return val::global("Error").new_(
        std::string("out of memory: the module ran out of memory (limit ") +
        std::to_string(limit_mib) + " MiB); smaller input or settings may fit");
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

// `on_progress` is a JS function (fraction, phase) or undefined/null; a falsy return cancels.
// dualarm_post.js catches what the function throws, so no JS exception unwinds C++ frames.
val plan(const std::string& scene, const std::string& options, val on_progress) {
  return guarded([&] {
    dualarm::ProgressFn progress;
    if (!on_progress.isUndefined() && !on_progress.isNull()) {
      progress = [&on_progress](double fraction, std::string_view phase) {
        return on_progress(fraction, std::string(phase)).as<bool>();
      };
    }
    return dualarm::api::plan(scene, options, progress);
  });
}

val plan_digest(const std::string& plan) {
  return guarded([&] { return dualarm::api::plan_digest(plan); });
}

val encode_link(const std::string& scene, const std::string& settings, const std::string& base) {
  return guarded([&] { return dualarm::api::encode_link(scene, settings, base); });
}

val read_plan_options(const std::string& options) {
  return guarded([&] { return dualarm::api::normalized_plan_options(options); });
}

val plan_option_schema() {
  return guarded([] { return dualarm::api::plan_option_schema(); });
}

val export_trajectory(const std::string& scene, const std::string& plan,
                      const std::string& options) {
  return guarded([&] { return dualarm::api::export_trajectory(scene, plan, options); });
}

val trajectory_svg(const std::string& scene, const std::string& plan, const std::string& options) {
  return guarded([&] { return dualarm::api::trajectory_svg(scene, plan, options); });
}

val trajectory_files(const std::string& scene, const std::string& plan,
                     const std::string& options) {
  return guarded([&] { return dualarm::api::trajectory_files(scene, plan, options); });
}

val version() {
  return guarded([] { return dualarm::api::version(); });
}

val build_info() {
  return guarded([] { return dualarm::api::build_info(); });
}

}  // namespace

EMSCRIPTEN_BINDINGS(dualarm) {
  // dualarm_post.js passes on no more of a text than this and one unit more: embind copies it all.
  emscripten::constant("maxTextBytes", static_cast<double>(dualarm::kMaxDocumentBytes));
  emscripten::function("validateScene", &validate_scene);
  emscripten::function("describeScene", &describe_scene);
  emscripten::function("checkPlan", &check_plan);
  emscripten::function("renderSvg", &render_svg);
  emscripten::function("plan", &plan);
  emscripten::function("planDigest", &plan_digest);
  emscripten::function("encodeLink", &encode_link);
  emscripten::function("readPlanOptions", &read_plan_options);
  emscripten::function("planOptionSchema", &plan_option_schema);
  emscripten::function("exportTrajectory", &export_trajectory);
  emscripten::function("trajectorySvg", &trajectory_svg);
  emscripten::function("trajectoryFiles", &trajectory_files);
  emscripten::function("version", &version);
  emscripten::function("buildInfo", &build_info);
}

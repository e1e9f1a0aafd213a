// The `dualarm` command line: one function per verb, each a thin shell around the api layer, so
// the CLI and the wasm module give the same answers and the same messages.

#include "bench_table.h"
#include "dualarm/api.h"
#include "dualarm/plan_io.h"
#include "dualarm/scene_gen.h"
#include "dualarm/scene_io.h"
#include "file_io.h"
#include "terminal.h"

#include <unistd.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dualarm::cli {
namespace {

// Exit codes, the same for every verb.
constexpr int kExitOk = 0;
constexpr int kExitRejected = 1;     // the scene or plan was read and judged invalid
constexpr int kExitUnusable = 2;     // usage error, unreadable file, input that cannot be read
constexpr int kExitWriteFailed = 3;  // an output could not be written (full disk, closed stdout)
constexpr int kExitInternal = 4;     // the core broke its own invariant (InternalError)

// A verb: its subcommand, and what to do once the command line has been parsed.
struct Verb {
  CLI::App* command = nullptr;
  std::function<int()> run;
};

// The text of a document file; one over the size limit is refused with its own size, every path
// starting with its document ("scene", "plan", ...) as in the api's messages.
std::string read_document(const std::string& path, const std::string& document) {
  try {
    return read_text_file(path, kMaxDocumentBytes);
  } catch (const FileTooLong& error) {
    throw InputError({{document, document_size_message(error.bytes())}});
  }
}

// A SCENE argument that holds "#scene=" is a share link (docs/link-format.md), not a file name.
bool is_link(const std::string& argument) {
  return argument.find(kLinkFragment) != std::string::npos;
}

// The scene and settings of SCENE: a link's texts, or the file's text and no settings.
LinkTexts read_scene_argument(const std::string& argument) {
  if (!is_link(argument)) return {read_document(argument, "scene"), ""};
#if DUALARM_LINK_DECODER
  return api::decode_link(argument);
#else
  throw FileError("this dualarm was built without the link decoder (DUALARM_LINK_DECODER): '" +
                  argument + "' is a link");
#endif
}

// Whether two output paths name one file (through links and ".." too).
bool same_file(const std::string& a, const std::string& b) {
  if (a == "-" || b == "-") return false;
  std::error_code error;
  const auto first = std::filesystem::weakly_canonical(std::filesystem::absolute(a), error);
  const auto second = std::filesystem::weakly_canonical(std::filesystem::absolute(b), error);
  return !error && first == second;
}

// Bad input of every kind ends here with its message on stderr.
int guarded(const std::function<int()>& run) {
  try {
    return run();
  } catch (const FileError& error) {
    std::cerr << error.what() << '\n';
  } catch (const WriteError& error) {
    std::cerr << error.what() << '\n';
    return kExitWriteFailed;
  } catch (const InputError& error) {
    std::cerr << error.what() << '\n';
  } catch (const InternalError& error) {
    std::cerr << error.what() << '\n';
    return kExitInternal;
  } catch (const std::exception& error) {
    std::cerr << "dualarm: " << error.what() << '\n';
  }
  return kExitUnusable;
}

Verb add_validate(CLI::App& app) {
  struct Options {
    std::string scene;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("validate", "Check a scene document against every rule");
  command->add_option("SCENE", options->scene, "Scene file (dualarm-scene/1)")->required();
  command->add_flag("--json", options->json, "Print the api's JSON answer instead of text");
  command->footer(
      "Prints 'valid: <name>' on stdout, or every error on stderr (one per line, 'path: rule').\n"
      "Warnings go to stderr. Exit 0 valid, 1 invalid scene, 2 unreadable file or bad usage,\n"
      "3 stdout could not be written.");
  return {command, [options] {
            std::string text;
            SceneReadResult result;
            try {
              text = read_text_file(options->scene, kMaxDocumentBytes);
              result = api::validate_scene_result(text);
            } catch (const FileTooLong& error) {
              // judged like any document over the limit, with the file's own size
              result.errors.push_back({"", document_size_message(error.bytes())});
            }
            const bool valid = result.scene.has_value();
            if (options->json) {
              std::cout << api::validate_result_json(result, text) << '\n';
            } else {
              for (const InputIssue& error : result.errors) std::cerr << error.text() << '\n';
              for (const InputIssue& warning : result.warnings) {
                std::cerr << "warning: " << warning.text() << '\n';
              }
              if (valid) std::cout << "valid: " << result.scene->name << '\n';
            }
            return valid ? kExitOk : kExitRejected;
          }};
}

Verb add_check(CLI::App& app) {
  struct Options {
    std::string scene;
    std::string plan;
    bool json = false;
    int max_violations = CheckSettings{}.max_violations;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("check", "Certify a plan against a scene (path checker)");
  command->add_option("SCENE", options->scene, "Scene file (dualarm-scene/1)")->required();
  command->add_option("PLAN", options->plan, "Plan file (dualarm-plan/1)")->required();
  command->add_flag("--json", options->json, "Print the api's JSON answer instead of text");
  command
      ->add_option("--max-violations", options->max_violations, "Stop after this many violations")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  command->footer(
      "Every straight motion is proven free of collision over its whole length, not only at\n"
      "samples (docs/plan-format.md); N counts the configurations the proof computed.\n"
      "Prints 'valid: plan accepted (N samples)', or 'invalid: ...' and one line per violation:\n"
      "'segment S, waypoint W (t=T): rule: message' (0-based indices).\n"
      "Exit 0 valid, 1 invalid plan, 2 unusable input (unreadable file, invalid scene,\n"
      "malformed plan) or bad usage, 3 stdout could not be written.");
  return {command, [options] {
            const std::string scene = read_document(options->scene, "scene");
            const std::string plan = read_document(options->plan, "plan");
            CheckSettings settings;
            settings.max_violations = options->max_violations;
            const CheckReport report = api::check_plan_report(scene, plan, settings);
            if (options->json) {
              std::cout << api::check_report_json(report) << '\n';
            } else if (report.valid) {
              std::cout << "valid: plan accepted (" << report.samples << " samples)\n";
            } else {
              const auto count = report.violations.size();
              std::cout << "invalid: plan rejected (" << count
                        << (count == 1 ? " violation, " : " violations, ") << report.samples
                        << " samples"
                        << (static_cast<long>(count) >= options->max_violations
                                ? "; stopped at --max-violations"
                                : "")
                        << ")\n";
              for (const Violation& v : report.violations) {
                std::cout << violation_place(v, "plan") << ": " << v.rule << ": " << v.message
                          << '\n';
              }
            }
            return report.valid ? kExitOk : kExitRejected;
          }};
}

Verb add_render(CLI::App& app) {
  struct Options {
    std::string scene;
    std::string plan;
    std::string output;
    RenderSettings settings;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("render", "Draw a scene, or a plan as a filmstrip, to an SVG file");
  command
      ->add_option("SCENE", options->scene,
                   "Scene file (dualarm-scene/1), or a share link (...#scene=...)")
      ->required();
  command->add_option("PLAN", options->plan, "Plan file (dualarm-plan/1); omit to draw the scene");
  command->add_option("-o,--output", options->output, "SVG file to write ('-' for stdout)")
      ->required();
  command->add_option("--columns", options->settings.columns, "Filmstrip panels per row")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  command
      ->add_option("--between", options->settings.between_events,
                   "Filmstrip panels between two events")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  command->footer(
      "The scene: start solid, goal dashed. A plan: one panel per event (start, grasp, ungrasp,\n"
      "regrasp, swap, goal) and evenly spaced panels between them. A plan that is not solved is\n"
      "drawn as its scene with the planner's status. A link's settings are not used.\n"
      "Exit 0 written, 2 unreadable or invalid input, unwritable output or bad usage (nothing is\n"
      "written), 3 the SVG could not be written whole (an old file stays).");
  return {command, [options] {
            check_output(options->output);
            const std::string scene = read_scene_argument(options->scene).scene_text;
            std::string plan;
            if (!options->plan.empty()) {
              plan = read_document(options->plan, "plan");
              // an empty plan text means "no plan" to the api; an empty file is a mistake
              if (plan.empty())
                throw FileError("cannot read '" + options->plan + "': file is empty");
            }
            const std::string svg = api::render_svg_with(scene, plan, options->settings);
            write_text_file(options->output, svg);
            if (options->output != "-") std::cout << "wrote " << options->output << '\n';
            return kExitOk;
          }};
}

// "128x128x120" -> {128, 128, 120}, each within the api's limits.
std::optional<std::array<int, 3>> parse_grid(const std::string& text) {
  std::array<int, 3> cells{};
  std::size_t at = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    std::size_t end = k < 2 ? text.find('x', at) : text.size();
    if (end == std::string::npos || end == at || end - at > 4) return std::nullopt;
    const std::string part = text.substr(at, end - at);
    if (!std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return std::nullopt;
    cells[k] = std::stoi(part);
    at = end + 1;
  }
  return cells;
}

CLI::Validator grid_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto cells = parse_grid(text);
        if (!cells) return "must be NXxNYxNTHETA, such as 128x128x120 (got " + text + ")";
        const bool ok = (*cells)[0] >= api::kMinGridCells && (*cells)[0] <= api::kMaxGridCells &&
                        (*cells)[1] >= api::kMinGridCells && (*cells)[1] <= api::kMaxGridCells &&
                        (*cells)[2] >= api::kMinThetaCells && (*cells)[2] <= api::kMaxThetaCells;
        if (ok) return "";
        std::string rule = "NX and NY must be ";
        rule += std::to_string(api::kMinGridCells);
        rule += " to ";
        rule += std::to_string(api::kMaxGridCells);
        rule += ", NTHETA ";
        rule += std::to_string(api::kMinThetaCells);
        rule += " to ";
        rule += std::to_string(api::kMaxThetaCells);
        rule += " (got " + text + ")";
        return rule;
      },
      "NXxNYxNTHETA");
}

// What --planner's numbers are, for plan and bench. The validator accepts what the api runs.
constexpr const char* kPlannerHelp =
    "1 (the paper's first: 2-link arms above the bar's plane), 2 (its second: 2-link arms in "
    "the bar's plane, joint stops allowed) or 3 (its third: redundant 3-link arms in the bar's "
    "plane, randomized, so --seed matters)";

CLI::Validator planner_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        for (const int p : api::kPlanners) {
          if (text == std::to_string(p)) return "";
        }
        std::string names;
        for (const int p : api::kPlanners) {
          if (!names.empty()) names += ", ";
          names += std::to_string(p);
        }
        return "unknown planner " + text + " (available: " + names + ")";
      },
      "PLANNER");
}

// CLI11 would read "-1" as 2^64 - 1 into an unsigned seed; from_chars refuses it and overflow.
CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t seed = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
        const bool whole = error == std::errc() && end == text.data() + text.size();
        return whole ? "" : "must be an unsigned 64-bit integer (got " + text + ")";
      },
      "UINT64");
}

CLI::Validator positive_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double x = 0.0;
        const bool number = CLI::detail::lexical_cast(text, x);
        return number && x > 0.0 && std::isfinite(x) ? "" : "must be > 0 (got " + text + ")";
      },
      "SECONDS");
}

// "8.2 ms", "31 ms", "12.5 s": enough digits to compare runs at a glance.
std::string duration_text(double ms) {
  char text[32];
  if (ms < 10.0) {
    std::snprintf(text, sizeof text, "%.1f ms", ms);
  } else if (ms < 10000.0) {
    std::snprintf(text, sizeof text, "%.0f ms", ms);
  } else {
    std::snprintf(text, sizeof text, "%.1f s", ms / 1000.0);
  }
  return text;
}

std::string count_text(double n, const char* noun) {
  char text[64];
  std::snprintf(text, sizeof text, "%.0f %s%s", n, noun, n == 1.0 ? "" : "s");
  return text;
}

// "solved in 8.2 ms: 2 regrasps, 5 segments" or "failed in 31 ms: <message>".
std::string plan_summary(const Plan& plan, double measured_ms) {
  const auto time = plan.stats.find("time_ms");
  std::string line = to_string(plan.status);
  line += " in ";
  line += duration_text(time != plan.stats.end() ? time->second : measured_ms);
  line += ": ";
  if (plan.status != PlanStatus::Solved) return line + plan.message;
  const auto regrasps = plan.stats.find("regrasps");
  line += count_text(regrasps != plan.stats.end() ? regrasps->second : 0.0, "regrasp");
  line += ", ";
  line += count_text(static_cast<double>(plan.segments.size()), "segment");
  return line;
}

Verb add_plan(CLI::App& app) {
  struct Options {
    std::string scene;
    std::string output = "-";
    std::string options_file;
    int planner = 1;
    std::string grid;
    double time_limit_s = 0.0;
    std::uint64_t seed = 0;
    bool no_regrasps = false;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("plan", "Plan a scene and write the plan document");
  command
      ->add_option("SCENE", options->scene,
                   "Scene file (dualarm-scene/1), or a share link (...#scene=...) whose settings "
                   "are the base options")
      ->required();
  CLI::Option* planner = command
                             ->add_option("--planner", options->planner,
                                          std::string("Planner to run: ") + kPlannerHelp)
                             ->check(planner_validator());
  CLI::Option* grid = command
                          ->add_option("--grid", options->grid,
                                       "Planner 1's bar grid NXxNYxNTHETA (default 128x128x120)")
                          ->check(grid_validator());
  CLI::Option* time_limit =
      command->add_option("--time-limit", options->time_limit_s, "Seconds before status timeout")
          ->check(positive_validator());
  CLI::Option* seed =
      command
          ->add_option("--seed", options->seed,
                       "Random seed (default 1): Planner 3 draws every choice from it, Planner 2 "
                       "its jump points; Planner 1 ignores it")
          ->check(seed_validator());
  command->add_flag("--no-regrasps", options->no_regrasps,
                    "Planner 1: keep one grasp type along the whole bar path");
  command->add_option("--options", options->options_file,
                      "Options file (JSON object, see docs/api.md), in place of a link's "
                      "settings; the flags above override it");
  command->add_option("-o,--output", options->output, "Plan file to write ('-' for stdout)")
      ->capture_default_str();
  command->add_flag("--json", options->json,
                    "Write the api's compact one-line JSON instead of the indented document");
  command->footer(
      "Writes the plan whatever its status, then prints one line on stderr: 'solved in 8.2 ms:\n"
      "2 regrasps, 5 segments' or 'failed in 31 ms: <why>'. On a terminal a progress bar shows\n"
      "the phase; Ctrl-C cancels (status cancelled, the plan is still written).\n"
      "Options: a link's settings, or --options FILE instead when given; the flags override\n"
      "either, key by key.\n"
      "Exit 0 solved, 1 not solved (failed, timeout, cancelled, invalid_scene), 2 unusable input\n"
      "(unreadable file, invalid scene, options out of range, a broken link, unwritable output)\n"
      "or bad usage, refused before planning (nothing is written), 3 the plan could not be\n"
      "written whole (an old file stays), 4 internal error: the planner broke its own invariant,\n"
      "such as a plan its checker rejects (a bug to report; nothing is written).");
  return {command, [options, planner, grid, time_limit, seed] {
            check_output(options->output);
            const LinkTexts input = read_scene_argument(options->scene);
            const std::string& scene = input.scene_text;
            // an options file replaces a link's settings; the flags go over either
            const std::string option_text = options->options_file.empty()
                                                ? input.settings_text
                                                : read_document(options->options_file, "options");
            // the flags given override the options file, key by key
            const auto adjust = [&](api::PlanOptions& o) {
              if (planner->count() > 0) o.planner = options->planner;
              if (grid->count() > 0) {
                const auto cells = parse_grid(options->grid).value();
                o.planner1.grid_x = cells[0];
                o.planner1.grid_y = cells[1];
                o.planner1.grid_theta = cells[2];
              }
              if (time_limit->count() > 0) o.time_limit_s = options->time_limit_s;
              if (seed->count() > 0) o.seed = options->seed;
              if (options->no_regrasps) o.planner1.allow_regrasps = false;
            };
            ProgressBar bar;
            const auto progress = [&bar](double fraction, std::string_view phase) {
              if (InterruptGuard::interrupted()) return false;
              bar.update(fraction, phase);
              return true;
            };
            const auto started = std::chrono::steady_clock::now();
            Plan plan;
            {
              const InterruptGuard guard;
              plan = api::plan_result(scene, option_text, adjust, progress,
                                      [] { return InterruptGuard::interrupted(); });
            }
            bar.clear();
            const double measured_ms = std::chrono::duration<double, std::milli>(
                                           std::chrono::steady_clock::now() - started)
                                           .count();
            const std::string text = options->json ? api::plan_json(plan) : write_plan(plan, 2);
            write_text_file(options->output, text + "\n");
            std::cerr << plan_summary(plan, measured_ms) << '\n';
            return plan.status == PlanStatus::Solved ? kExitOk : kExitRejected;
          }};
}

CLI::Validator rate_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double x = 0.0;
        const bool number = CLI::detail::lexical_cast(text, x) && std::isfinite(x);
        if (number && x >= api::kMinRateHz && x <= api::kMaxRateHz) return "";
        char range[64];
        std::snprintf(range, sizeof range, "must be from %g to %g", api::kMinRateHz,
                      api::kMaxRateHz);
        return std::string(range) + " samples per second (got " + text + ")";
      },
      "HZ");
}

CLI::Validator blend_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double x = 0.0;
        const bool number = CLI::detail::lexical_cast(text, x) && std::isfinite(x);
        if (number && x >= 0.0 && x <= api::kMaxBlendDeviation) return "";
        char range[64];
        std::snprintf(range, sizeof range, "must be from 0 to %g", api::kMaxBlendDeviation);
        return std::string(range) + " (got " + text + ")";
      },
      "DEV");
}

CLI::Validator format_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return text == "json" || text == "csv"
                   ? ""
                   : "unknown format '" + text + "' (formats: json, csv)";
      },
      "json|csv");
}

// "wrote trajectory.json (12.34 s, 1235 samples at 100 Hz, 6 grip events)".
std::string export_summary(const Trajectory& trajectory) {
  char text[160];
  std::snprintf(text, sizeof text, "%.2f s, %ld samples at %g Hz, %ld grip event%s",
                trajectory.duration, static_cast<long>(trajectory.samples.size()),
                trajectory.rate_hz, static_cast<long>(trajectory.events.size()),
                trajectory.events.size() == 1 ? "" : "s");
  return text;
}

Verb add_export(CLI::App& app) {
  struct Options {
    std::string scene;
    std::string plan;
    std::string output;
    std::string format = "json";
    double rate_hz = TrajectorySettings{}.rate_hz;
    double blend = TrajectorySettings{}.blend_deviation;
    std::string mapping;
    std::string plot;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "export", "Time a solved plan and write the joint trajectory for the lab's controllers");
  command
      ->add_option("SCENE", options->scene,
                   "Scene file (dualarm-scene/1), or a share link (...#scene=...)")
      ->required();
  command->add_option("PLAN", options->plan, "Plan file (dualarm-plan/1), solved")->required();
  command->add_option("--format", options->format, "json (dualarm-trajectory/1) or csv")
      ->check(format_validator())
      ->capture_default_str();
  command->add_option("--rate", options->rate_hz, "Samples per second, 1 to 10000")
      ->check(rate_validator())
      ->capture_default_str();
  command
      ->add_option("--blend", options->blend,
                   "How far (rad, m) a corner's blend may leave the path, 0 to 1; 0 stops at "
                   "every waypoint")
      ->check(blend_validator())
      ->capture_default_str();
  command->add_option("--mapping", options->mapping,
                      "Mapping file (dualarm-mapping/1): the real arms' full joint vectors");
  command->add_option("-o,--output", options->output, "Trajectory file to write ('-' for stdout)")
      ->required();
  command->add_option("--plot", options->plot,
                      "SVG file to write: every joint's position and velocity over time");
  command->footer(
      "Times the plan (both arms on one clock, every joint within its max_velocity and\n"
      "max_acceleration, a stop at every grasp and release) and writes it: JSON shaped like ROS\n"
      "trajectory_msgs/JointTrajectory with the grip events and segments, or CSV with one row per\n"
      "sample (docs/trajectory-format.md). Prints 'wrote OUT (...)' and 'wrote PLOT', on\n"
      "stderr when either is '-' (standard output).\n"
      "Exit 0 written, 2 unusable input (unreadable file, invalid scene, malformed plan or\n"
      "mapping, a plan that is not solved or that the path checker rejects, its violation\n"
      "named), output that cannot be written, or bad usage. Nothing is written on exit 2.\n"
      "3 a file could not be written whole: neither file is replaced.");
  return {command, [options] {
            if (options->output == "-" && options->plot == "-")
              throw FileError("-o and --plot cannot both be '-' (standard output)");
            check_output(options->output);
            if (!options->plot.empty()) {
              check_output(options->plot);
              if (same_file(options->output, options->plot))
                throw FileError("-o and --plot name the same file ('" + options->plot + "')");
            }
            const std::string scene = read_scene_argument(options->scene).scene_text;
            const std::string plan = read_document(options->plan, "plan");
            api::ExportOptions settings;
            settings.format =
                options->format == "csv" ? api::TrajectoryFormat::Csv : api::TrajectoryFormat::Json;
            settings.settings.rate_hz = options->rate_hz;
            settings.settings.blend_deviation = options->blend;
            if (!options->mapping.empty()) {
              settings.mapping_text = read_document(options->mapping, "mapping");
              // an empty mapping text means "no mapping" to the api; an empty file is a mistake
              if (settings.mapping_text.empty())
                throw FileError("cannot read '" + options->mapping + "': file is empty");
            }
            const api::TimedPlan timed = api::time_plan_documents(scene, plan, settings);
            // both texts before either file, so that nothing is written when one fails
            const std::string text = api::trajectory_text(timed, settings.format);
            const std::string svg =
                options->plot.empty() ? "" : render_trajectory_svg(timed.scene, timed.trajectory);
            std::vector<Output> outputs{{options->output, text}};
            if (!options->plot.empty()) outputs.push_back({options->plot, svg});
            write_outputs(outputs);
            // what goes to standard output keeps it to itself
            const bool piped = options->output == "-" || options->plot == "-";
            std::ostream& said = piped ? std::cerr : std::cout;
            if (options->output != "-") {
              said << "wrote " << options->output << " (" << export_summary(timed.trajectory)
                   << ")\n";
            }
            if (!options->plot.empty() && options->plot != "-") {
              said << "wrote " << options->plot << '\n';
            }
            return kExitOk;
          }};
}

// Issues of an unreadable scene, every path starting with "scene" as in the api's two-document
// functions.
std::vector<InputIssue> scene_issues(std::string_view text) {
  std::vector<InputIssue> issues = api::validate_scene_result(text).errors;
  for (InputIssue& issue : issues) {
    const bool index = !issue.path.empty() && issue.path.front() == '[';
    issue.path = "scene" + std::string(issue.path.empty() || index ? "" : ".") + issue.path;
  }
  return issues;
}

Verb add_link(CLI::App& app) {
  struct Options {
    std::string scene;
    std::string options_file;
    std::string base = "http://127.0.0.1:8080/";
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "link", "Print a share link that opens the scene and settings in the page");
  command->add_option("SCENE", options->scene, "Scene file (dualarm-scene/1)")->required();
  command->add_option("--options", options->options_file,
                      "Options file (JSON object, see docs/api.md) carried as the link's settings");
  command->add_option("--base", options->base, "The page's address, before '#scene='")
      ->capture_default_str();
  command->footer(
      "Prints BASE#scene=PAYLOAD (docs/link-format.md), the same link as the page's 'Copy link'.\n"
      "The scene and the options are validated first; without --options the settings are {}.\n"
      "Exit 0 printed, 2 unreadable or invalid scene or options, a link past the size limits,\n"
      "or bad usage, 3 stdout could not be written.");
  return {command, [options] {
            const std::string scene = read_document(options->scene, "scene");
            const std::string option_text = options->options_file.empty()
                                                ? ""
                                                : read_document(options->options_file, "options");
            // both documents are read before either is refused, as by `plan`
            std::vector<InputIssue> issues = scene_issues(scene);
            try {
              api::read_plan_options(option_text);
            } catch (const InputError& error) {
              issues.insert(issues.end(), error.issues().begin(), error.issues().end());
            }
            if (!issues.empty()) throw InputError(std::move(issues));
            // the file's own keys, in its order, as compact JSON; read_plan_options has parsed it
            const std::string settings =
                option_text.empty()
                    ? "{}"
                    : nlohmann::ordered_json::parse(option_text.begin(), option_text.end()).dump();
            std::cout << api::encode_link(scene, settings, options->base) << '\n';
            return kExitOk;
          }};
}

// The *.json files of a folder, sorted.
std::vector<std::string> scenes_in(const std::filesystem::path& folder) {
  std::error_code error;
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    if (entry.path().extension() == ".json") files.push_back(entry.path().string());
  }
  if (error) throw FileError("cannot read '" + folder.string() + "': " + error.message());
  std::sort(files.begin(), files.end());
  return files;
}

// The bundled scenes, when the binary runs where it was built from.
std::vector<std::string> bundled_scenes() {
  const std::filesystem::path folder = std::filesystem::path(DUALARM_SOURCE_DIR) / "scenes";
  std::vector<std::string> files;
  try {
    files = scenes_in(folder);
  } catch (const FileError&) {
  }
  if (files.empty()) {
    throw FileError("no scenes in '" + folder.string() + "': give them with --scene FILE");
  }
  return files;
}

Verb add_bench(CLI::App& app) {
  struct Options {
    int runs = 10;
    int seeds = 0;
    std::vector<std::string> scenes;
    std::vector<std::string> scene_dirs;
    int planner = 1;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("bench", "Time a planner on the scenes it applies to, several runs each");
  CLI::Option* runs =
      command->add_option("--runs", options->runs, "Runs per scene, all with seed 1")
          ->check(CLI::Range(1, 100000))
          ->capture_default_str();
  command
      ->add_option("--seeds", options->seeds,
                   "Run seeds 1 to K once each per scene and report the success rate (instead of "
                   "--runs)")
      ->check(CLI::Range(1, 100000))
      ->excludes(runs);
  command->add_option("--scene", options->scenes,
                      "Scene file (repeatable; default: scenes/*.json)");
  command->add_option("--scene-dir", options->scene_dirs,
                      "Every *.json of a folder, sorted, after the --scene files (repeatable)");
  command
      ->add_option("--planner", options->planner, std::string("Planner to time: ") + kPlannerHelp)
      ->check(planner_validator())
      ->capture_default_str();
  command->footer(
      "With --runs: per scene, status, regrasps and the median, min and max of every timing stat\n"
      "of the plan (time_ms and each phase's *_ms), in milliseconds.\n"
      "With --seeds K: per scene, runs, solved, success rate, the median and 95th percentile of\n"
      "time_ms over all runs and over the solved runs, and the runs not solved by status and by\n"
      "message. Scenes outside the planner's assumptions (status invalid_scene) are listed as\n"
      "skipped. Exit 0 done (whatever the statuses), 2 unusable input or bad usage, 3 stdout\n"
      "could not be written.");
  return {command, [options] {
            std::vector<std::string> files = options->scenes;
            for (const std::string& dir : options->scene_dirs) {
              const std::vector<std::string> found = scenes_in(dir);
              if (found.empty()) throw FileError("no scenes in '" + dir + "': no *.json file");
              files.insert(files.end(), found.begin(), found.end());
            }
            if (files.empty()) files = bundled_scenes();
            const bool by_seed = options->seeds > 0;
            const int count = by_seed ? options->seeds : options->runs;
            std::cout << "dualarm bench: planner " << options->planner << ", ";
            if (!by_seed) {
              std::cout << count << (count == 1 ? " run" : " runs") << " per scene";
            } else if (count == 1) {
              std::cout << "seed 1, one run per scene";
            } else {
              std::cout << "seeds 1 to " << count << ", one run each per scene";
            }
            std::cout << ", default options, times in ms\n"
                      << machine_line(
                             cpu_model(),
                             static_cast<unsigned>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN))),
                             api::build_info())
                      << "\n\n"
                      << std::flush;
            std::vector<SceneBench> table;
            for (const std::string& file : files) {
              const std::string text = read_document(file, "scene");
              SceneBench bench;
              bench.scene = std::filesystem::path(file).stem().string();
              for (int r = 0; r < count; ++r) {
                // --runs: seed 1 every time; --seeds: seed r + 1
                const auto seed = static_cast<std::uint64_t>(by_seed ? r + 1 : 1);
                const auto adjust = [&](api::PlanOptions& o) {
                  o.planner = options->planner;
                  o.seed = seed;
                };
                const Plan plan = api::plan_result(text, "", adjust, {});
                if (plan.status == PlanStatus::InvalidScene) {
                  bench.skipped = true;
                  bench.skip_reason = plan.message;
                  break;
                }
                bench.runs.push_back({plan.status, plan.message, plan.stats, plan_digest(plan)});
              }
              table.push_back(std::move(bench));
            }
            std::cout << (by_seed ? seeds_table(table) : bench_table(table));
            return kExitOk;
          }};
}

// Throws FileError unless `dir` is a writable folder, or can be made: its nearest existing
// ancestor is a writable folder.
void check_output_folder(const std::filesystem::path& dir) {
  std::error_code error;
  if (std::filesystem::exists(dir, error)) {
    if (!std::filesystem::is_directory(dir, error))
      throw FileError("cannot write into '" + dir.string() + "': not a folder");
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
      throw FileError("cannot write into '" + dir.string() + "': " + std::strerror(errno));
    return;
  }
  std::filesystem::path ancestor = dir.parent_path();
  while (!ancestor.empty() && !std::filesystem::exists(ancestor, error)) {
    ancestor = ancestor.parent_path();
  }
  if (ancestor.empty()) ancestor = ".";
  if (!std::filesystem::is_directory(ancestor, error)) {
    throw FileError("cannot make the folder '" + dir.string() + "': " + std::strerror(ENOTDIR));
  }
  if (::access(ancestor.c_str(), W_OK | X_OK) != 0) {
    throw FileError("cannot make the folder '" + dir.string() + "': " + std::strerror(errno));
  }
}

Verb add_generate(CLI::App& app) {
  struct Options {
    int count = 1;
    std::uint64_t seed = 1;
    std::string output;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "generate", "Write random scenes of Planner 3's kind (figure-1's arms, random obstacles)");
  command->add_option("--count", options->count, "Scenes to write, k = 1 to N")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  command->add_option("--seed", options->seed, "Random seed of the scenes")
      ->check(seed_validator())
      ->capture_default_str();
  command
      ->add_option("-o,--output", options->output,
                   "Folder to write DIR/random-SEED-k.json into (made when missing)")
      ->required();
  command->footer(
      "Each scene: figure-1's two 3-link arms and 3 m bar in its 10 x 8 m workspace, 1 to 4\n"
      "random rectangles (0.6 to 1.8 m) away from the bases, and a random start and goal at which\n"
      "the arms hold the bar in a free grasp configuration. The same seed gives the same files.\n"
      "Every scene is drawn before the first file is written. Prints 'wrote\n"
      "DIR/random-SEED-k.json' per file. Exit 0 written, 2 a folder that cannot be made or\n"
      "written, or bad usage (nothing is written), 3 a file could not be written whole.");
  return {
      command, [options] {
        const std::filesystem::path dir(options->output);
        check_output_folder(dir);
        // every scene before the first file, so that a refused draw writes nothing
        std::vector<std::pair<std::string, std::string>> files;
        for (int k = 1; k <= options->count; ++k) {
          const Scene scene = generate_scene(options->seed, k);
          files.emplace_back((dir / (scene.name + ".json")).string(), write_scene(scene, 2) + "\n");
        }
        std::error_code error;
        std::filesystem::create_directories(dir, error);
        if (error) {
          throw WriteError("cannot make the folder '" + options->output + "': " + error.message());
        }
        std::vector<Output> outputs;
        for (const auto& [path, text] : files) outputs.push_back({path, text});
        write_outputs(outputs);
        for (const auto& file : files) std::cout << "wrote " << file.first << '\n';
        return kExitOk;
      }};
}

int run_command(int argc, char** argv) {
  CLI::App app{"dualarm: scenes and plans of two planar arms carrying a bar", "dualarm"};
  app.set_version_flag("--version", api::version());
  app.require_subcommand(1);
  app.footer(
      "Run 'dualarm VERB --help' for the options of a verb.\n"
      "Exit 0 done, 1 judged invalid or not solved, 2 bad usage or unusable input (nothing is\n"
      "written), 3 an output could not be written (a full disk, a closed stdout), 4 internal\n"
      "error (a bug of dualarm: the message says which invariant broke).");

  // one line per verb
  std::vector<Verb> verbs;
  verbs.push_back(add_validate(app));
  verbs.push_back(add_check(app));
  verbs.push_back(add_render(app));
  verbs.push_back(add_plan(app));
  verbs.push_back(add_export(app));
  verbs.push_back(add_link(app));
  verbs.push_back(add_bench(app));
  verbs.push_back(add_generate(app));

  // A word that is not a verb would otherwise read as "argument was not expected".
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    bool known = false;
    for (const Verb& verb : verbs) known = known || verb.command->check_name(word);
    if (!known) {
      std::string names;
      for (const Verb& verb : verbs)
        names += (names.empty() ? "" : ", ") + verb.command->get_name();
      std::cerr << "unknown verb '" << word << "' (verbs: " << names << ")\n"
                << "Run with --help for more information.\n";
      return kExitUnusable;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help and --version end here too, with exit code 0
    const int code = app.exit(error);
    return code == 0 ? kExitOk : kExitUnusable;
  }
  for (const Verb& verb : verbs) {
    if (verb.command->parsed()) return guarded(verb.run);
  }
  return kExitUnusable;
}

// Every verb's standard output is checked at the end: output that did not arrive is an error.
int run(int argc, char** argv) {
  // a file size limit (ulimit -f) then fails the write with "File too large", which is reported
  // and leaves the old file, rather than killing the process
  std::signal(SIGXFSZ, SIG_IGN);
  StdoutBuffer buffer;
  std::streambuf* const previous = std::cout.rdbuf(&buffer);
  int code = run_command(argc, argv);
  try {
    finish_stdout();
  } catch (const WriteError& error) {
    std::cerr << error.what() << '\n';
    code = kExitWriteFailed;
  }
  std::cout.rdbuf(previous);
  return code;
}

}  // namespace
}  // namespace dualarm::cli

int main(int argc, char** argv) {
  return dualarm::cli::run(argc, argv);
}

// The `dualarm` command line: one function per verb, each a thin shell around the api layer, so
// the CLI and the wasm module give the same answers and the same messages.

#include "dualarm/api.h"
#include "dualarm/scene_io.h"
#include "file_io.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace dualarm::cli {
namespace {

// Exit codes, the same for every verb.
constexpr int kExitOk = 0;
constexpr int kExitRejected = 1;  // the scene or plan was read and judged invalid
constexpr int kExitUnusable = 2;  // usage error, unreadable file, input that cannot be read

// A verb: its subcommand, and what to do once the command line has been parsed.
struct Verb {
  CLI::App* command = nullptr;
  std::function<int()> run;
};

std::string read_document(const std::string& path) {
  return read_text_file(path, kMaxDocumentBytes);
}

// Bad input of every kind ends here with its message on stderr.
int guarded(const std::function<int()>& run) {
  try {
    return run();
  } catch (const FileError& error) {
    std::cerr << error.what() << '\n';
  } catch (const InputError& error) {
    std::cerr << error.what() << '\n';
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
      "Warnings go to stderr. Exit 0 valid, 1 invalid scene, 2 unreadable file or bad usage.");
  return {command, [options] {
            const std::string text = read_document(options->scene);
            const SceneReadResult result = api::validate_scene_result(text);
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

// "segment 2, waypoint 5 (t=0.40)": indices are 0-based, as in the plan's arrays and in --json.
std::string violation_place(const Violation& v) {
  if (v.segment < 0) return "plan";
  std::string place = "segment " + std::to_string(v.segment);
  if (v.waypoint < 0) return place;
  char t[32];
  std::snprintf(t, sizeof t, "%.2f", v.t);
  return place + ", waypoint " + std::to_string(v.waypoint) + " (t=" + t + ")";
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
      "Prints 'valid: plan accepted (N samples)', or 'invalid: ...' and one line per violation:\n"
      "'segment S, waypoint W (t=T): rule: message' (0-based indices).\n"
      "Exit 0 valid, 1 invalid plan, 2 unusable input (unreadable file, invalid scene,\n"
      "malformed plan) or bad usage.");
  return {command, [options] {
            const std::string scene = read_document(options->scene);
            const std::string plan = read_document(options->plan);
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
                std::cout << violation_place(v) << ": " << v.rule << ": " << v.message << '\n';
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
  command->add_option("SCENE", options->scene, "Scene file (dualarm-scene/1)")->required();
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
      "drawn as its scene with the planner's status.\n"
      "Exit 0 written, 2 unreadable or invalid input, unwritable output or bad usage.");
  return {command, [options] {
            const std::string scene = read_document(options->scene);
            std::string plan;
            if (!options->plan.empty()) {
              plan = read_document(options->plan);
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

int run(int argc, char** argv) {
  CLI::App app{"dualarm: scenes and plans of two planar arms carrying a bar", "dualarm"};
  app.set_version_flag("--version", api::version());
  app.require_subcommand(1);
  app.footer("Run 'dualarm VERB --help' for the options of a verb.");

  // one line per verb
  std::vector<Verb> verbs;
  verbs.push_back(add_validate(app));
  verbs.push_back(add_check(app));
  verbs.push_back(add_render(app));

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

}  // namespace
}  // namespace dualarm::cli

int main(int argc, char** argv) {
  return dualarm::cli::run(argc, argv);
}

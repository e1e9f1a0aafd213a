#include "dualarm/planner1.h"

#include "dualarm/bar_grid.h"
#include "dualarm/internal_error.h"
#include "dualarm/transit.h"
#include "dualarm/validity.h"
#include "planner1_assembly.h"
#include "planner1_bar_search.h"
#include "planner1_grasps.h"
#include "planner1_potential.h"
#include "planner1_regrasps.h"
#include "planner1_stats.h"
#include "planner_run.h"
#include "search.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dualarm {
namespace {

using planner1::ArmsModel;
using planner1::Assembly;
using planner1::BarPath;
using planner1::GraspSet;
using planner1::Run;
using planner1::SearchEnd;
using planner1::Switch;
using planner1::TypeMask;

constexpr double kMaxGridCells = 2.0e8;  // the C_obj grid's cells, a byte each

using detail::number_text;

std::string arm_label(const Scene& scene, int i) {
  const std::string& name = scene.arms[static_cast<std::size_t>(i)].name;
  std::string label = "arm ";
  if (name.empty()) {
    label += std::to_string(i + 1);
  } else {
    label += "'";
    label += name;
    label += "'";
  }
  return label;
}

using detail::pose_text;

// The paper's two assumptions, and the 2-link arms its inverse kinematics needs.
std::optional<std::string> broken_assumption(const Scene& scene) {
  if (scene.arms_layer != ArmsLayer::Above) {
    return std::string(
        "planner 1 needs arms_layer \"above\" (the arms move above the bar's plane); this scene "
        "has \"same\"");
  }
  for (int i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[static_cast<std::size_t>(i)];
    if (arm.joints() != 2) {
      std::string m = "planner 1 needs two 2-link arms; ";
      m += arm_label(scene, i);
      m += " has ";
      m += std::to_string(arm.joints());
      m += " links";
      return m;
    }
  }
  for (int i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[static_cast<std::size_t>(i)];
    for (std::size_t j = 0; j < arm.limits.size(); ++j) {
      if (!arm.limits[j].limited) continue;
      std::string m = "planner 1 needs joints without stops; ";
      m += arm_label(scene, i);
      m += " joint ";
      m += std::to_string(j + 1);
      m += " is limited to [";
      m += number_text(arm.limits[j].lo);
      m += ", ";
      m += number_text(arm.limits[j].hi);
      m += "]";
      return m;
    }
  }
  return std::nullopt;
}

std::string grid_text(const Planner1Settings& s) {
  std::string t = std::to_string(s.grid_x);
  t += "x";
  t += std::to_string(s.grid_y);
  t += "x";
  t += std::to_string(s.grid_theta);
  return t;
}

// A grid the planner cannot hold (docs/api.md, option grid): refused as invalid_scene.
std::optional<std::string> bad_grid(const Planner1Settings& s) {
  const double cells = static_cast<double>(s.grid_x) * s.grid_y * s.grid_theta;
  if (s.grid_x >= 1 && s.grid_y >= 1 && s.grid_theta >= 3 && cells <= kMaxGridCells) return {};
  char count[32];
  std::snprintf(count, sizeof count, "%.0f", cells);
  return "grid " + grid_text(s) + " has " + count +
         " cells; planner 1 needs at least 1x1x3 and at most 2e8 (200000000) cells";
}

// The plan options among the settings are the caller's to keep in range
// (api::check_plan_options); the rest are asserted here.
void assert_settings([[maybe_unused]] const Planner1Settings& s) {
  assert(s.max_bar_expansions >= 1 && s.transit_max_expansions >= 1);
}

// The C_obj grid, its margin making every step between adjacent free cells free; `step` gets
// its increments dx, dy (m) and dtheta (rad).
BarGridSpec grid_spec(const Scene& scene, const Planner1Settings& settings,
                      std::array<double, 3>& step) {
  const Vec2 size = scene.workspace.hi - scene.workspace.lo;
  const double dx = size.x() / settings.grid_x;
  const double dy = size.y() / settings.grid_y;
  const double dtheta = kTwoPi / settings.grid_theta;
  step = {dx, dy, dtheta};
  BarGridSpec spec;
  spec.nx = settings.grid_x;
  spec.ny = settings.grid_y;
  spec.ntheta = settings.grid_theta;
  // the bar's segment points are at most L/2 from its midpoint; the radius rides on the capsule
  spec.margin_m = settings.bar_margin_m >= 0.0
                      ? settings.bar_margin_m
                      : 0.5 * std::max({dx, dy, 0.5 * scene.object.length * dtheta});
  return spec;
}

// Why the bar search found no path, for a person.
std::string no_bar_path(const Scene& scene, const Planner1Settings& settings, const ArmsModel& arms,
                        const BarGrid& grid, const BarPath& path, SearchEnd end) {
  GraspSet set;
  compute_grasp_set(arms, scene.start.object, set);
  if (present_types(arms, set, 0xFF) == 0) {
    return "the arms cannot grasp the bar at its start pose without touching each other";
  }
  compute_grasp_set(arms, scene.goal.object, set);
  if (present_types(arms, set, 0xFF) == 0) {
    return "the arms cannot grasp the bar at its goal pose without touching each other";
  }
  std::string m = "no bar path at ";
  m += grid_text(settings);
  if (end == SearchEnd::Bounded) {
    m += ": the search stopped at max_bar_expansions (";
    m += std::to_string(settings.max_bar_expansions);
    m += ") without reaching the goal";
  } else if (path.accepted == 0) {
    m += ": no free grid cell next to the start pose ";
    m += pose_text(scene.start.object);
    m += " keeps a grasp of the arms";
  } else {
    m += ": the search reached ";
    m += std::to_string(path.accepted);
    m += " of ";
    m += std::to_string(std::count(grid.free.begin(), grid.free.end(), 1));
    m += " free cells without reaching the goal";
  }
  return m;
}

// The types continuing over each step of the bar path, its grasp sets' clearances all known.
std::vector<TypeMask> continuing_steps(const ArmsModel& arms, BarPath& path) {
  const std::size_t n = path.poses.size();
  std::vector<GraspSet>& sets = path.sets;
  for (GraspSet& set : sets) present_types(arms, set, 0xFF);
  std::vector<TypeMask> continues(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (i == 0) {
      continues[i] = path.joins[0];
    } else if (i + 2 == n) {
      continues[i] = path.joins[1];
    } else {
      continues[i] = continuing_types(arms, sets[i], sets[i + 1], 0xFF);
    }
  }
  return continues;
}

// The placements of the grasps assembled, the last one's outcome.
struct Placements {
  Assembly built;
  int tried = 0;
  long expansions = 0;   // transit nodes expanded, over all placements
  bool no_runs = false;  // the first placement found a step no type continues
};

// Transfers along the runs, transits between them; a transit not found rules its regrasp out
// and the grasps are placed again, at most transit_retries times.
Placements assemble_placements(const Scene& scene, const ArmsModel& arms, const Validity& validity,
                               const BarPath& path, const std::vector<TypeMask>& continues,
                               const Planner1Settings& settings, PlanContext& context,
                               std::vector<PlanSegment>& segments) {
  Placements out;
  std::vector<Switch> forbidden;
  for (int attempt = 0;; ++attempt) {
    const std::vector<Run> runs =
        forbidden.empty() && settings.regrasp_placement == RegraspPlacement::RunEnds
            ? planner1::runs_to_ends(continues)
            : planner1::runs_with_room(arms, continues, path.sets, forbidden);
    if (runs.empty()) {
      out.no_runs = forbidden.empty();
      return out;  // else no other placement: the last failure stands
    }
    segments.clear();
    ++out.tried;
    out.built = planner1::assemble(scene, arms, validity, path.poses, path.sets, runs, settings,
                                   context, segments);
    out.expansions += out.built.expansions;
    if (out.built.ok || context.stop_status() != PlanStatus::Solved ||
        attempt >= settings.transit_retries) {
      return out;
    }
    forbidden.push_back(out.built.failed);
  }
}

// Why the last placement's transit was not found, for a person.
std::string no_transit(const Placements& p) {
  std::string m = "no transit path of the arms ";
  m += p.built.purpose;
  m += " at bar pose ";
  m += pose_text(p.built.failed_at);
  m += " after ";
  m += std::to_string(p.built.failed_expansions);
  m += " expansions";
  if (p.tried > 1) {
    m += " (";
    m += std::to_string(p.tried);
    m += " placements of the grasps tried)";
  }
  return m;
}

Plan run_planner1(const Scene& scene, const Planner1Settings& settings, PlanContext& context,
                  planner1::Stats& stats) {
  detail::PlanRun run(scene, "planner1", context);
  Plan& plan = run.plan();

  if (const auto why = broken_assumption(scene)) return run.finish(PlanStatus::InvalidScene, *why);
  if (const auto why = bad_grid(settings)) return run.finish(PlanStatus::InvalidScene, *why);
  assert_settings(settings);
  if (!context.keep_going(0.0, "grid")) return run.stopped("grid");

  // A bar that ends where it starts needs no grasp: one transit takes the arms to their goal.
  {
    const Validity validity(scene, {}, kPlannerProof);
    const TransitSettings transit = detail::transit_settings(settings);
    if (auto ended = run.end_arms_only(validity, transit, true)) return std::move(*ended);
  }

  std::array<double, 3> step{};
  const BarGridSpec spec = grid_spec(scene, settings, step);
  detail::PhaseTimer grid_phase(context, "grid");
  const BarGrid grid = build_bar_grid(scene, spec, [&] { return grid_phase.keep_going(0.0); });
  grid_phase.record(plan);
  if (grid.stopped) return run.stopped("grid construction");

  // NF1 of the control points A and B towards their goal positions
  detail::PhaseTimer potential_phase(context, "potential");
  if (!potential_phase.keep_going(0.2)) return run.stopped("grid construction");
  planner1::BarPotential potential;
  if (!build_bar_potential(scene, settings, potential_phase, potential)) {
    return run.stopped("potential");
  }
  potential_phase.record(plan);

  detail::PhaseTimer bar_phase(context, "bar search", "bar_search");
  const Validity validity(scene, {}, kPlannerProof);
  const ArmsModel arms = planner1::make_arms_model(scene, validity, settings, step);
  BarPath path;
  const SearchEnd end = search_bar_path(
      {scene, settings, grid, potential, arms, validity, bar_phase, 0.25, 0.8}, path);
  bar_phase.record(plan);
  stats.cells_expanded = static_cast<double>(path.expanded);
  if (end == SearchEnd::Stopped) return run.stopped("bar search");
  if (end != SearchEnd::Found) {
    return run.finish(PlanStatus::Failed, no_bar_path(scene, settings, arms, grid, path, end));
  }
  stats.bar_path_cells = static_cast<double>(path.poses.size() - 2);

  const std::vector<TypeMask> continues = continuing_steps(arms, path);
  const detail::PhaseTimer transit_phase(context, "transit");
  const Placements placed =
      assemble_placements(scene, arms, validity, path, continues, settings, context, plan.segments);
  // the bar search only returns paths whose every step some grasp type continues
  if (placed.no_runs)
    throw InternalError("Planner 1's bar path has a step no grasp type continues");
  transit_phase.record(plan);
  stats.transit_expansions = static_cast<double>(placed.expansions);
  stats.grasp_placements = placed.tried;
  if (context.stop_status() != PlanStatus::Solved) return run.stopped("transit search");
  if (!placed.built.ok) return run.finish(PlanStatus::Failed, no_transit(placed));

  return run.certify();
}

}  // namespace

Plan plan_planner1(const Scene& scene, const Planner1Settings& settings, PlanContext& context) {
  planner1::Stats stats;
  Plan plan = run_planner1(scene, settings, context, stats);
  stats.write(plan);
  return plan;
}

}  // namespace dualarm

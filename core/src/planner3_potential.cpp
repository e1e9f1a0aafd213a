#include "planner3_potential.h"

#include "dualarm/detmath.h"
#include "dualarm/geometry.h"
#include "dualarm/kinematics.h"
#include "dualarm/validity.h"
#include "search.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace dualarm::planner3 {
namespace {

// Weight of the grid distance to the goal pose in the bar's potential: it only breaks the ties of
// NF1's whole cells, so that the goal's grid point is the one global minimum.
constexpr double kTieWeight = 1e-3;
// cobj_nf1's mark, while it runs, of a free point not yet reached
constexpr std::uint16_t kOpenSteps = 0xFFFE;

}  // namespace

double comfort_of(const Scene& scene, const Config& q) {
  double comfort = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    for (std::size_t j = 0; j < q.arms[i].size() && j < arm.limits.size(); ++j) {
      const JointLimit& l = arm.limits[j];
      if (!l.limited || !(l.hi > l.lo)) continue;
      const double x = (q.arms[i][j] - 0.5 * (l.lo + l.hi)) / (0.5 * (l.hi - l.lo));
      comfort += x * x;
    }
  }
  return comfort;
}

double bar_potential_at(const Scene& scene, const Chain3Grid& grid, const BarPotential& potential,
                        const Chain3Coords& c) {
  if (!potential.cobj.empty()) {
    // twice the steps: the scale of the two ends' sum, which the other terms' weights assume
    return 2.0 * potential.cobj.steps(c.ix, c.iy, c.itheta);
  }
  const double x = grid.origin.x() + (c.ix + 0.5) * grid.step_m;
  const double y = grid.origin.y() + (c.iy + 0.5) * grid.step_m;
  double s = 0.0;
  double co = 0.0;
  dm::sincos(c.itheta * grid.step_rad, s, co);
  const Segment bar = bar_segment(scene.object, {x, y, c.itheta * grid.step_rad}, s, co);
  const double u = arbitrate(potential.arbitration, potential.value(potential.va, bar.a),
                             potential.value(potential.vb, bar.b));
  const int n = grid.n;
  int dt = std::abs(c.itheta - potential.goal[2]) % n;
  dt = std::min(dt, n - dt);
  return u + kTieWeight *
                 (std::abs(c.ix - potential.goal[0]) + std::abs(c.iy - potential.goal[1]) + dt);
}

double potential_at(const Scene& scene, const Planner3Settings& settings, const Chain3Grid& grid,
                    const BarPotential& potential, const Chain3Coords& c, const Config& q) {
  const double comfort = comfort_of(scene, q);
  double arms = 0.0;
  if (!potential.elbow[0].empty()) {
    ArmPoints p;
    for (std::size_t i = 0; i < 2; ++i) {
      forward_kinematics(scene.arms[i], q.arms[i], p);
      arms +=
          potential.value(potential.elbow[i], p.p[1]) + potential.value(potential.wrist[i], p.p[2]);
    }
  }
  return bar_potential_at(scene, grid, potential, c) + settings.comfort_weight * comfort +
         settings.arm_potential_weight * arms;
}

CobjField cobj_nf1(const BarGrid& bars, const std::array<int, 3>& goal, PlanContext& context,
                   bool& stopped) {
  CobjField f;
  f.nx = bars.spec.nx;
  f.ny = bars.spec.ny;
  f.nt = bars.spec.ntheta;
  const std::size_t px = static_cast<std::size_t>(f.nx) + 2;
  const std::size_t slice = px * (static_cast<std::size_t>(f.ny) + 2);
  // the border rows and columns are blocked: x and y steps need no bounds test
  f.d.assign(slice * static_cast<std::size_t>(f.nt), kUnreachedSteps);
  for (int k = 0; k < f.nt; ++k) {
    for (int j = 0; j < f.ny; ++j) {
      const std::uint8_t* in = bars.free.data() + bars.index(0, j, k);
      std::uint16_t* out = f.d.data() + f.index(0, j, k);
      for (int i = 0; i < f.nx; ++i) out[i] = in[i] != 0 ? kOpenSteps : kUnreachedSteps;
    }
  }
  // kMaxCobjPoints keeps every index within 32 bits
  const auto last = static_cast<std::uint32_t>(slice * static_cast<std::size_t>(f.nt - 1));
  const auto up = static_cast<std::uint32_t>(slice);
  const auto row = static_cast<std::uint32_t>(px);
  std::vector<std::uint32_t> front;
  std::vector<std::uint32_t> next;
  std::uint16_t steps = 0;
  const auto visit = [&](std::uint32_t u) {
    if (f.d[u] != kOpenSteps) return;
    f.d[u] = steps;
    next.push_back(u);
  };
  visit(static_cast<std::uint32_t>(f.index(goal[0], goal[1], goal[2])));
  std::uint32_t work = 0;
  while (!next.empty() && steps + 1 < kOpenSteps) {
    front.swap(next);
    next.clear();
    ++steps;
    for (const std::uint32_t u : front) {
      if ((++work & 0xFFFF) == 0 && !context.keep_going(0.0, "potential")) {
        stopped = true;
        return f;
      }
      visit(u - 1);
      visit(u + 1);
      visit(u - row);
      visit(u + row);
      visit(u >= up ? u - up : u + last);
      visit(u < last ? u + up : u - last);
    }
  }
  std::replace(f.d.begin(), f.d.end(), kOpenSteps, kUnreachedSteps);
  return f;
}

namespace {

// The bar's ends' NF1 (ControlPoints), the grid's free cells, and the goal pose's grid indices.
bool build_workspace_potentials(const Scene& scene, const Planner3Settings& settings,
                                const Chain3Grid& grid, PlanContext& context,
                                BarPotential& potential) {
  const Vec2 size = scene.workspace.hi - scene.workspace.lo;
  const double longer = std::max(size.x(), size.y());
  const int nx =
      std::max(4, static_cast<int>(std::lround(settings.potential_grid * size.x() / longer)));
  const int ny =
      std::max(4, static_cast<int>(std::lround(settings.potential_grid * size.y() / longer)));
  potential.grid = make_workspace_grid(scene, nx, ny);
  const auto keep_going = [&] { return context.keep_going(0.0, "potential"); };
  if (settings.bar_potential == Planner3Settings::BarPotentialKind::ControlPoints) {
    const std::vector<std::uint8_t> free =
        point_free_bitmap(scene, potential.grid, scene.object.radius, keep_going);
    if (free.empty()) return false;
    const Segment goal_ends = bar_segment(scene.object, scene.goal.object);
    potential.va = nf1(potential.grid, free, goal_ends.a);
    potential.vb = nf1(potential.grid, free, goal_ends.b);
  }
  potential.unreached = static_cast<double>(nx) * ny + 1.0;
  potential.free_points = point_free_bitmap(scene, potential.grid, 0.0, keep_going);
  if (potential.free_points.empty()) return false;
  potential.arbitration = settings.arbitration;
  const Pose& g = scene.goal.object;
  potential.goal = {
      std::clamp(static_cast<int>(std::lround((g.x - grid.origin.x()) / grid.step_m - 0.5)), 0,
                 grid.nx - 1),
      std::clamp(static_cast<int>(std::lround((g.y - grid.origin.y()) / grid.step_m - 0.5)), 0,
                 grid.ny - 1),
      detail::wrapped_index(static_cast<int>(std::lround(wrap_angle(g.theta) / grid.step_rad)),
                            grid.n)};
  return true;
}

// The arms' control points: NF1 of each arm's elbow and wrist towards where the free grasp of the
// goal pose (either pairing) with the most comfortable joints has them, by the scan of its
// cross-section.
void build_arm_potentials(const Scene& scene, const Chain3Grid& grid, BarPotential& potential) {
  const Validity v(scene, {}, kPlannerProof);
  double best = 0.0;
  const Config* chosen = nullptr;
  std::array<Chain3Scan, 2> scans;
  std::size_t k = 0;
  for (const std::array<int, 2> p : {std::array<int, 2>{0, 1}, std::array<int, 2>{1, 0}}) {
    scans[k] = chain3_scan_pair(scene, v, grid, scene.goal.object, p);
    for (const Chain3Found& f : scans[k].found) {
      const double c = comfort_of(scene, f.config);
      if (chosen == nullptr || c < best) {
        best = c;
        chosen = &f.config;
      }
    }
    ++k;
  }
  if (chosen != nullptr) {
    for (std::size_t i = 0; i < 2; ++i) {
      const ArmPoints p = forward_kinematics(scene.arms[i], chosen->arms[i]);
      potential.elbow[i] = nf1(potential.grid, potential.free_points, p.p[1]);
      potential.wrist[i] = nf1(potential.grid, potential.free_points, p.p[2]);
    }
  }
}

}  // namespace

PotentialBuild build_potential(const Scene& scene, const Planner3Settings& settings,
                               const Chain3Grid& grid, PlanContext& context,
                               BarPotential& potential) {
  using Outcome = PotentialBuild::Outcome;
  if (!build_workspace_potentials(scene, settings, grid, context, potential)) {
    return {Outcome::Stopped, {}};
  }
  if (settings.bar_potential == Planner3Settings::BarPotentialKind::CobjNf1) {
    const std::int64_t points = std::int64_t{grid.nx} * grid.ny * grid.n;
    if (points > kMaxCobjPoints) {
      return {Outcome::Refused, "planner 3: bar_potential cobj_nf1 needs the bar's grid of " +
                                    std::to_string(grid.nx) + " x " + std::to_string(grid.ny) +
                                    " x " + std::to_string(grid.n) + " = " +
                                    std::to_string(points) + " points, and takes at most " +
                                    std::to_string(kMaxCobjPoints) +
                                    "; choose bar_potential control_points, or fewer "
                                    "cgrasp_cells_per_turn"};
    }
    BarGridSpec spec;
    spec.nx = grid.nx;
    spec.ny = grid.ny;
    spec.ntheta = grid.n;
    spec.cell_m = grid.step_m;
    const BarGrid bars =
        build_bar_grid(scene, spec, [&] { return context.keep_going(0.0, "potential"); });
    if (bars.stopped) return {Outcome::Stopped, {}};
    bool stopped = false;
    potential.cobj = cobj_nf1(bars, potential.goal, context, stopped);
    if (stopped) return {Outcome::Stopped, {}};
  }
  if (settings.arm_potential_weight > 0.0) build_arm_potentials(scene, grid, potential);
  return {};
}

}  // namespace dualarm::planner3

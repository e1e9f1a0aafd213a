#pragma once
// Planner 3's potentials: the bar's (NF1 of its two ends, arbitrated, or NF1 over its own
// configurations on the closed chain's grid), the arms' control points and joint-range comfort,
// and the workspace grid the transits' wavefronts use. Internal to the core.

#include "dualarm/bar_grid.h"
#include "dualarm/chain3.h"
#include "dualarm/large_buffer.h"
#include "dualarm/plan_context.h"
#include "dualarm/planner3.h"
#include "dualarm/scene.h"
#include "dualarm/workspace_potential.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dualarm::planner3 {

// cobj_nf1's value where the bar cannot go: beyond any path's steps
constexpr std::uint16_t kUnreachedSteps = 0xFFFF;
// The most points of the closed chain's (ix, iy, itheta) grid that the CobjNf1 bar potential takes
// (2 bytes each, and a byte for the bar's grid): 32 M, about 100 MB, well within the wasm
// module's 1 GB; figure-1's grid has 1.45 M.
constexpr std::int64_t kMaxCobjPoints = std::int64_t{1} << 25;

// The CobjNf1 bar potential: NF1 over the closed chain's (ix, iy, itheta) points, in steps
// (kUnreachedSteps where the bar is blocked or cut off), with a blocked border around each slice.
struct CobjField {
  int nx = 0;
  int ny = 0;
  int nt = 0;
  LargeBuffer<std::uint16_t> d;

  bool empty() const { return d.empty(); }
  std::size_t index(int ix, int iy, int itheta) const {
    const auto px = static_cast<std::size_t>(nx) + 2;
    const auto py = static_cast<std::size_t>(ny) + 2;
    return (static_cast<std::size_t>(itheta) * py + static_cast<std::size_t>(iy) + 1) * px +
           static_cast<std::size_t>(ix) + 1;
  }
  std::uint16_t steps(int ix, int iy, int itheta) const { return d[index(ix, iy, itheta)]; }
};

// The potentials: the bar's (NF1 of its two ends towards their goal positions, arbitrated, or
// cobj, NF1 over its own configurations), the arms' and the transits' workspace grid.
struct BarPotential {
  WorkspaceGrid grid{};
  std::vector<std::int32_t> va;
  std::vector<std::int32_t> vb;
  double unreached = 0.0;
  ArbitrationOptions arbitration{};
  std::array<int, 3> goal{};  // the goal pose's grid indices (ix, iy, itheta)
  // NF1 of each arm's elbow and wrist towards where a free grasp of the goal pose has them
  // (when their weight is not 0): empty when not used
  std::array<std::vector<std::int32_t>, 2> elbow;
  std::array<std::vector<std::int32_t>, 2> wrist;
  std::vector<std::uint8_t> free_points;  // the grid's cells free of obstacles (radius 0)
  // of the CobjNf1 bar potential, else empty
  CobjField cobj;

  double value(const std::vector<std::int32_t>& v, const Vec2& at) const {
    return nf1_value(grid, v, at, unreached);
  }
};

// The joint-range term: the sum over limited joints of ((q - middle) / half range)^2.
double comfort_of(const Scene& scene, const Config& q);

// The bar's potential at grid point `c`.
double bar_potential_at(const Scene& scene, const Chain3Grid& grid, const BarPotential& potential,
                        const Chain3Coords& c);

// The potential of grid point `c` with configuration `q`: the bar's, plus the joint-range term
// and the arms' control points, weighted by the settings.
double potential_at(const Scene& scene, const Planner3Settings& settings, const Chain3Grid& grid,
                    const BarPotential& potential, const Chain3Coords& c, const Config& q);

// NF1 over the bar's configuration grid: breadth-first steps from the goal's point through the
// points where the bar is free, each of x, y and theta (which wraps) one step either way, front
// by front; kUnreachedSteps where the bar is blocked or cut off from the goal. Polls the context
// every 65536 points (a stop leaves `stopped` set and the field unfinished).
CobjField cobj_nf1(const BarGrid& bars, const std::array<int, 3>& goal, PlanContext& context,
                   bool& stopped);

// What building the potentials came to: built, stopped by the context, or refused (the bar's
// grid too large for CobjNf1, `message` says so).
struct PotentialBuild {
  enum class Outcome { Built, Stopped, Refused };
  Outcome outcome = Outcome::Built;
  std::string message;
};

// Builds every potential of the settings into `potential`, polling `context` as "potential".
PotentialBuild build_potential(const Scene& scene, const Planner3Settings& settings,
                               const Chain3Grid& grid, PlanContext& context,
                               BarPotential& potential);

}  // namespace dualarm::planner3

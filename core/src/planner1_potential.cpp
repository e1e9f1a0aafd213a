#include "planner1_potential.h"

namespace dualarm::planner1 {
namespace {

double control_value(const BarPotential& p, const std::vector<std::int32_t>& v, const Vec2& at) {
  return nf1_value(p.grid, v, at, p.unreached);
}

}  // namespace

bool build_bar_potential(const Scene& scene, const Planner1Settings& settings,
                         detail::PhaseTimer& phase, BarPotential& out) {
  out.grid = make_workspace_grid(scene, settings.grid_x, settings.grid_y);
  const std::vector<std::uint8_t> free = point_free_bitmap(scene, out.grid, scene.object.radius,
                                                           [&] { return phase.keep_going(0.2); });
  if (free.empty()) return false;
  const Segment goal_ends = bar_segment(scene.object, scene.goal.object);
  out.va = nf1(out.grid, free, goal_ends.a);
  out.vb = nf1(out.grid, free, goal_ends.b);
  out.unreached = static_cast<double>(settings.grid_x) * settings.grid_y + 1.0;
  out.half_length = 0.5 * scene.object.length;
  out.arbitration = settings.arbitration;
  return true;
}

double potential_at(const BarPotential& p, const Vec2& mid, double c, double s) {
  const Vec2 half{p.half_length * c, p.half_length * s};
  return arbitrate(p.arbitration, control_value(p, p.va, mid - half),
                   control_value(p, p.vb, mid + half));
}

}  // namespace dualarm::planner1

#include "dualarm/workspace_potential.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>

namespace dualarm {

namespace {

// The cell along one axis holding coordinate t, clamped; clamping in double first keeps the
// conversion defined for far or infinite points.
int axis_cell(double t, double origin, double step, int n) {
  const double c = std::floor((t - origin) / step);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(n - 1)));
}

// Fixed neighbour order (+x, -x, +y, -y), so that every wave visits cells in the same order.
constexpr std::array<std::array<int, 2>, 4> kNeighbours{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};

// The disc collides with the closed polygon when its centre is inside or an edge is within reach.
bool disc_hits_polygon(const Vec2& c, double radius, std::span<const Vec2> polygon) {
  if (point_in_polygon(c, polygon)) return true;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (point_segment_distance(c, {polygon[i], polygon[(i + 1) % n]}) <= radius) return true;
  }
  return false;
}

// The free cell nearest to the goal: breadth-first over all cells from the goal's cell, and in
// the first ring holding free cells, the one whose centre is nearest the goal point (then the
// lowest index). -1 when no cell is free.
int nearest_free_cell(const WorkspaceGrid& grid, const std::vector<std::uint8_t>& free,
                      const Vec2& goal, int start) {
  const std::size_t n = free.size();
  std::vector<std::int32_t> ring(n, -1);
  std::vector<int> queue;
  queue.reserve(n);
  queue.push_back(start);
  ring[static_cast<std::size_t>(start)] = 0;
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int cell = queue[head];
    const std::int32_t depth = ring[static_cast<std::size_t>(cell)];
    // Every cell of the ring that holds the first free cells has been seen once a deeper one
    // comes up.
    if (best >= 0 && depth > ring[static_cast<std::size_t>(best)]) break;
    const int i = cell % grid.nx;
    const int j = cell / grid.nx;
    if (free[static_cast<std::size_t>(cell)] != 0) {
      const double d2 = (grid.centre(i, j) - goal).squaredNorm();
      if (d2 < best_d2 || (d2 == best_d2 && cell < best)) {
        best = cell;
        best_d2 = d2;
      }
      continue;
    }
    for (const auto& [di, dj] : kNeighbours) {
      const int ni = i + di;
      const int nj = j + dj;
      if (ni < 0 || nj < 0 || ni >= grid.nx || nj >= grid.ny) continue;
      const int next = grid.index(ni, nj);
      if (ring[static_cast<std::size_t>(next)] >= 0) continue;
      ring[static_cast<std::size_t>(next)] = depth + 1;
      queue.push_back(next);
    }
  }
  return best;
}

}  // namespace

Vec2 WorkspaceGrid::centre(int i, int j) const {
  return {origin.x() + (i + 0.5) * dx, origin.y() + (j + 0.5) * dy};
}

void WorkspaceGrid::cell_of(const Vec2& p, int& i, int& j) const {
  i = axis_cell(p.x(), origin.x(), dx, nx);
  j = axis_cell(p.y(), origin.y(), dy, ny);
}

WorkspaceGrid make_workspace_grid(const Scene& scene, int nx, int ny) {
  assert(nx > 0 && ny > 0);
  WorkspaceGrid grid;
  grid.nx = nx;
  grid.ny = ny;
  grid.origin = scene.workspace.lo;
  grid.dx = (scene.workspace.hi.x() - scene.workspace.lo.x()) / nx;
  grid.dy = (scene.workspace.hi.y() - scene.workspace.lo.y()) / ny;
  return grid;
}

std::vector<std::uint8_t> point_free_bitmap(const Scene& scene, const WorkspaceGrid& grid,
                                            double radius,
                                            const std::function<bool()>& keep_going) {
  // work in units of 64 box tests or 64 polygon edges, keep_going asked every 4096 units
  constexpr long kWorkPerPoll = 4096;
  const long per_cell = 1 + static_cast<long>(scene.obstacles.size() / 64);
  long work = 0;
  std::vector<std::uint8_t> free(static_cast<std::size_t>(grid.nx) * grid.ny, 0);
  const Aabb& ws = scene.workspace;
  std::vector<Aabb> boxes;
  boxes.reserve(scene.obstacles.size());
  for (const Obstacle& o : scene.obstacles) {
    const Aabb box = points_box(o.polygon);
    boxes.push_back({box.lo - Vec2{radius, radius}, box.hi + Vec2{radius, radius}});
  }
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      if (work >= kWorkPerPoll) {
        work = 0;
        if (keep_going && !keep_going()) return {};
      }
      work += per_cell;
      const Vec2 c = grid.centre(i, j);
      // As in the collision model, touching the wall from inside is free.
      if (c.x() - radius < ws.lo.x() || c.x() + radius > ws.hi.x() || c.y() - radius < ws.lo.y() ||
          c.y() + radius > ws.hi.y()) {
        continue;
      }
      bool hit = false;
      for (std::size_t o = 0; o < scene.obstacles.size() && !hit; ++o) {
        const Aabb& b = boxes[o];
        if (c.x() < b.lo.x() || c.x() > b.hi.x() || c.y() < b.lo.y() || c.y() > b.hi.y()) continue;
        work += 1 + static_cast<long>(scene.obstacles[o].polygon.size() / 64);
        hit = disc_hits_polygon(c, radius, scene.obstacles[o].polygon);
      }
      if (!hit) free[static_cast<std::size_t>(grid.index(i, j))] = 1;
    }
  }
  return free;
}

std::vector<std::int32_t> nf1(const WorkspaceGrid& grid, const std::vector<std::uint8_t>& free,
                              const Vec2& goal) {
  const std::size_t n = static_cast<std::size_t>(grid.nx) * grid.ny;
  assert(free.size() == n);
  std::vector<std::int32_t> value(n, kUnreached);
  int gi = 0;
  int gj = 0;
  grid.cell_of(goal, gi, gj);
  int start = grid.index(gi, gj);
  if (free[static_cast<std::size_t>(start)] == 0)
    start = nearest_free_cell(grid, free, goal, start);
  if (start < 0) return value;

  // Breadth-first wave: each cell gets its ring number, the L1 geodesic distance in cells.
  std::vector<int> queue;
  queue.reserve(n);
  queue.push_back(start);
  value[static_cast<std::size_t>(start)] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int cell = queue[head];
    const std::int32_t next_value = value[static_cast<std::size_t>(cell)] + 1;
    const int i = cell % grid.nx;
    const int j = cell / grid.nx;
    for (const auto& [di, dj] : kNeighbours) {
      const int ni = i + di;
      const int nj = j + dj;
      if (ni < 0 || nj < 0 || ni >= grid.nx || nj >= grid.ny) continue;
      const std::size_t next = static_cast<std::size_t>(grid.index(ni, nj));
      if (free[next] == 0 || value[next] != kUnreached) continue;
      value[next] = next_value;
      queue.push_back(static_cast<int>(next));
    }
  }
  return value;
}

double arbitrate(const ArbitrationOptions& how, double va, double vb) {
  if (va >= kUnreached || vb >= kUnreached) return std::numeric_limits<double>::infinity();
  switch (how.rule) {
    case Arbitration::MinPlusMax:
      return std::min(va, vb) + how.epsilon * std::max(va, vb);
    case Arbitration::Sum:
      return va + vb;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace dualarm

#include "planner2_transfer.h"

#include "planner_run.h"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>

namespace dualarm::planner2 {
namespace {

using detail::unwrapped_near;

// Wrapped distance in grid steps between two cells' (q1, q2, psi), plus one for a change of
// sub-grid: the best-first search's "simple distance function".
long cell_distance(const CgraspGrid& g, long a, long b) {
  const long n = g.n;
  long d = (a / (n * n * n)) != (b / (n * n * n)) ? 1 : 0;
  for (int axis = 0; axis < 3; ++axis) {
    const long da = a % n;
    const long db = b % n;
    const long diff = std::abs(da - db);
    d += std::min(diff, n - diff);
    a /= n;
    b /= n;
  }
  return d;
}

// The neighbours of a cell a transfer may step to: along each axis both ways, in either
// sub-grid, and the other sub-grid's cell of the same base (cgrasp_adjacent decides).
void neighbours(const CgraspGrid& g, long cell, std::vector<long>& out) {
  out.clear();
  const long n = g.n;
  const long base_cells = n * n * n;
  const long base = cell % base_cells;
  const long k = base % n;
  const long j = (base / n) % n;
  const long i = base / (n * n);
  out.push_back(cell < base_cells ? cell + base_cells : cell - base_cells);
  for (int axis = 0; axis < 3; ++axis) {
    for (int dir = -1; dir <= 1; dir += 2) {
      long ii = i;
      long jj = j;
      long kk = k;
      long& v = axis == 0 ? ii : (axis == 1 ? jj : kk);
      v = detail::wrapped_index(v + dir, n);
      const long nb = (ii * n + jj) * n + kk;
      out.push_back(nb);
      out.push_back(nb + base_cells);
    }
  }
}

// One transfer's search: the steps found free or blocked so far, kept over its rounds.
class Transfer {
 public:
  Transfer(const Scene& scene, const ClosedChain& chain, const CgraspGrid& grid,
           detail::PhaseTimer& phase, TransferResult& result)
      : scene_(scene), chain_(chain), grid_(grid), phase_(phase), result_(result) {}

  // Best first by the grid distance to `exit_cell` over the steps not struck out: the cells from
  // `entry_cell` to it, or none when not found (or stopped, or at max_expansions).
  std::optional<std::vector<long>> cells(long entry_cell, long exit_cell, long max_expansions) {
    std::unordered_map<long, long> parent;  // cell -> the cell it was reached from (-1: entry)
    // ties: the first pushed
    detail::BestFirstQueue<long, std::pair<long, long>> open;  // (cell, its parent)
    open.push(cell_distance(grid_, entry_cell, exit_cell), {entry_cell, -1});
    bool reached = false;
    while (!open.empty()) {
      if (!phase_.keep_going(0.9)) return std::nullopt;
      const auto [cell, from] = open.pop().item;
      if (parent.count(cell) != 0) continue;
      if (result_.expanded >= max_expansions) return std::nullopt;
      ++result_.expanded;
      parent.emplace(cell, from);
      if (cell == exit_cell) {
        reached = true;
        break;
      }
      neighbours(grid_, cell, next_);
      for (const long nb : next_) {
        if (parent.count(nb) != 0 || blocked_.count({cell, nb}) != 0 ||
            !cgrasp_adjacent(grid_, cell, nb)) {
          continue;
        }
        open.push(cell_distance(grid_, nb, exit_cell), {nb, cell});
      }
    }
    if (!reached) return std::nullopt;
    std::vector<long> path;
    for (long c = exit_cell; c >= 0; c = parent.at(c)) path.push_back(c);
    std::reverse(path.begin(), path.end());
    return path;
  }

  enum class Steps { Free, Blocked, Failed };

  // Tests the steps of `path` from `entry` in order; the first blocked one is struck out. Failed
  // when stopped or when the entry's own cell cannot be reached.
  Steps test_steps(const Config& entry, const std::vector<long>& path) {
    Config from = entry;
    long at = -1;
    for (const long c : path) {
      // each step is a closed motion tested: a path of hundreds takes milliseconds
      if (!phase_.keep_going(0.9)) return Steps::Failed;
      Config to;
      if (!step_free(at, c, from, to)) return at < 0 ? Steps::Failed : Steps::Blocked;
      from = std::move(to);
      at = c;
    }
    return Steps::Free;
  }

  // Appends the path's cells to `out`, the last waypoint exact where a transit starts, then
  // `exit` when given; false when stopped or a closed motion is refused.
  bool append(const std::vector<long>& path, const Config* exit, std::vector<Config>& out) {
    for (std::size_t m = 0; m < path.size(); ++m) {
      if (!phase_.keep_going(0.9)) return false;
      Config to;
      cgrasp_config(scene_, grid_, path[m], to);
      const bool end = exit == nullptr && m + 1 == path.size();
      const ChainEnd last = end ? ChainEnd::Exact : ChainEnd::DrawnBack;
      if (!chain_.append(unwrapped_near(to, out.back(), scene_), out, last)) return false;
    }
    return exit == nullptr ||
           chain_.append(unwrapped_near(*exit, out.back(), scene_), out, ChainEnd::Exact);
  }

 private:
  // Tests the step from `from` (a configuration, at cell `a`, -1 for the entry) to cell `b`.
  bool step_free(long a, long b, const Config& from, Config& reached) {
    cgrasp_config(scene_, grid_, b, reached);
    reached = unwrapped_near(reached, from, scene_);
    if (good_.count({a, b}) != 0) return true;
    ++result_.steps_tested;
    if (chain_.step_free(from, reached, scratch_)) {
      good_.insert({a, b});
      return true;
    }
    blocked_.insert({a, b});
    return false;
  }

  const Scene& scene_;
  const ClosedChain& chain_;
  const CgraspGrid& grid_;
  detail::PhaseTimer& phase_;
  TransferResult& result_;
  std::set<std::pair<long, long>> blocked_;  // steps (from, to) found not free
  std::set<std::pair<long, long>> good_;     // and found free
  std::vector<long> next_;
  std::vector<Config> scratch_;
};

}  // namespace

TransferResult transfer(const Scene& scene, const ClosedChain& chain, const CgraspGrid& grid,
                        long entry_cell, long exit_cell, const Config* exit, long max_expansions,
                        detail::PhaseTimer& phase, std::vector<Config>& out) {
  TransferResult result;
  Transfer search(scene, chain, grid, phase, result);
  const Config entry = out.back();
  for (;;) {
    ++result.rounds;
    const std::optional<std::vector<long>> path =
        search.cells(entry_cell, exit_cell, max_expansions);
    if (!path) return result;
    const Transfer::Steps steps = search.test_steps(entry, *path);
    if (steps == Transfer::Steps::Failed) return result;
    if (steps == Transfer::Steps::Blocked) continue;
    result.found = search.append(*path, exit, out);
    return result;
  }
}

}  // namespace dualarm::planner2

#include "planner2_jump_points.h"

#include "dualarm/detmath.h"
#include "dualarm/kinematics.h"

#include <cstdint>

namespace dualarm::planner2 {
namespace {

using ArmAngles = std::array<double, 2>;  // rad, one arm's joints

// At one cell's bar pose, both arms' solutions at each grasp point and whether the arm reaches it.
struct CellSolutions {
  std::array<std::array<std::array<ArmAngles, 2>, 2>, 2> sol{};  // [arm][point][elbow]
  std::array<std::array<bool, 2>, 2> reach{};                    // [arm][point]
};

class Scanner {
 public:
  Scanner(const Scene& scene, const Graph& graph, int node,
          const std::vector<std::optional<Reach>>& reached, std::size_t keep, Random& random,
          JumpPoints& out)
      : scene_(scene),
        graph_(graph),
        node_(node),
        p_(graph.grid_of(node)),
        grid_(graph.grids[static_cast<std::size_t>(p_)]),
        base_cells_(static_cast<long>(grid_.n) * grid_.n * grid_.n),
        reached_(reached),
        keep_(keep),
        random_(random),
        out_(out) {
    out_.found.assign(static_cast<std::size_t>(graph.components), Reservoir{});
  }

  bool run(PlanContext& context) {
    const long first = graph_.member_start[static_cast<std::size_t>(node_)];
    const long last = graph_.member_start[static_cast<std::size_t>(node_) + 1];
    CgraspSliceCache slice;
    double dir1 = 0.0;  // direction of arm 1's effector from its base, per slice
    long dir1_slice = -1;
    for (long m = first; m < last; ++m) {
      if (((m - first) & 4095) == 0 && !context.keep_going(0.6, "jump points")) return false;
      const long cell = graph_.members[static_cast<std::size_t>(m)];
      double st = 0.0;
      double ct = 0.0;
      const Pose pose = cgrasp_cell_pose(scene_, grid_, cell, slice, st, ct);
      if (dir1_slice != slice.slice) {
        const Vec2 v = slice.effector - scene_.arms[0].base;
        dir1 = dm::atan2(v.y(), v.x());
        dir1_slice = slice.slice;
      }
      const CellSolutions s = solutions(cell, pose, slice, dir1, st, ct);
      scan_grids(cell, pose, s);
      scan_twin(cell);
    }
    return true;
  }

 private:
  long twin_of(long cell) const {
    return cell < base_cells_ ? cell + base_cells_ : cell - base_cells_;
  }
  bool wanted(int target) const {
    return target != node_ && !reached_[static_cast<std::size_t>(target)];
  }

  // Grasp points in the world, and both arms' solutions to each: arm 1's other posture at the
  // point it holds mirrors the cell's about the line from its base; the rest by inverse
  // kinematics.
  CellSolutions solutions(long cell, const Pose& pose, const CgraspSliceCache& slice, double dir1,
                          double st, double ct) const {
    const std::array<Vec2, 2> gp{grasp_point(scene_.object, pose, 0, st, ct),
                                 grasp_point(scene_.object, pose, 1, st, ct)};
    CellSolutions s;
    {
      const std::size_t held = static_cast<std::size_t>(grid_.pairing[0]);
      const ArmAngles q{wrap_angle(slice.arm1[0]), wrap_angle(slice.arm1[1])};
      s.sol[0][held] = {q, ArmAngles{wrap_angle(2.0 * dir1 - q[0]), -q[1]}};
      s.reach[0][held] = true;
    }
    {
      // arm 2 at the point it holds: both branches from the grid's table (float); a jump point
      // kept has its arm 2 solved exactly when it is tried (exact_jump)
      const std::size_t held = static_cast<std::size_t>(grid_.pairing[1]);
      const ArmAngles own = grid_.arm2_angles(cell);
      const ArmAngles twin_q = grid_.arm2_angles(twin_of(cell));
      const bool plus = cell < base_cells_;
      s.sol[1][held] = {plus ? own : twin_q, plus ? twin_q : own};
      s.reach[1][held] = true;
    }
    for (std::size_t a = 0; a < 2; ++a) {
      const Arm& arm = scene_.arms[a];
      for (std::size_t pt = 0; pt < 2; ++pt) {
        if (pt == static_cast<std::size_t>(grid_.pairing[a])) continue;  // above
        const Ik2Result ik = ik_2link(arm.base, arm.links[0], arm.links[1], gp[pt]);
        s.reach[a][pt] = ik.count > 0;
        for (std::size_t e = 0; e < 2; ++e) {
          s.sol[a][pt][e] = {ik.solutions[e].q1, ik.solutions[e].q2};
        }
      }
    }
    return s;
  }

  // The cells of either grid with the arms as solved at `cell`'s bar pose.
  void scan_grids(long cell, const Pose& pose, const CellSolutions& s) {
    for (int q = 0; q < 2; ++q) {
      const CgraspGrid& other = graph_.grids[static_cast<std::size_t>(q)];
      const std::size_t pt1 = static_cast<std::size_t>(other.pairing[0]);
      const std::size_t pt2 = static_cast<std::size_t>(other.pairing[1]);
      if (!s.reach[0][pt1] || !s.reach[1][pt2]) continue;
      // in the cell's own grid, arm 1 as the cell has it (e1 = 0) leaves only arm 2's other
      // branch, the other cell of its base, found by scan_twin without inverse kinematics
      for (std::size_t e1 = q == p_ ? 1 : 0; e1 < 2; ++e1) {
        const ArmAngles& a1 = s.sol[0][pt1][e1];
        const double psi = wrap_angle(pose.theta - a1[0] - a1[1]);
        const long target_base = cgrasp_base_at(other, a1, psi);
        for (std::size_t e2 = 0; e2 < 2; ++e2) {
          const ArmAngles& a2 = s.sol[1][pt2][e2];
          const long target_cell = cgrasp_cell_at_base(other, target_base, a2);
          if (target_cell < 0) continue;
          const int target = graph_.node_of(q, target_cell);
          if (!wanted(target)) continue;
          offer(target, cell, target_cell, a1, a2, pose);
        }
      }
    }
  }

  // The other cell of `cell`'s base in its own grid: arm 2 on its other branch.
  void scan_twin(long cell) {
    const long twin = twin_of(cell);
    if (grid_.state(twin) != CellState::Free) return;
    const int target = graph_.node_of(p_, twin);
    if (!wanted(target)) return;
    Config t;
    cgrasp_config(scene_, grid_, twin, t);
    offer(target, cell, twin, {t.arms[0][0], t.arms[0][1]}, {t.arms[1][0], t.arms[1][1]}, t.object);
  }

  // A jump point to `target`, kept when the reservoir has room or the draw says so.
  void offer(int target, long from_cell, long cell, const ArmAngles& arm1, const ArmAngles& arm2,
             const Pose& pose) {
    Reservoir& r = out_.found[static_cast<std::size_t>(target)];
    if (r.seen == 0) out_.touched.push_back(target);
    ++r.seen;
    ++out_.count;
    std::size_t slot = r.kept.size();
    if (r.kept.size() >= keep_) {
      const std::uint64_t j = random_.below(static_cast<std::uint64_t>(r.seen));
      if (j >= keep_) return;
      slot = static_cast<std::size_t>(j);
    }
    JumpPoint jp;
    jp.from_cell = from_cell;
    jp.node = target;
    jp.cell = cell;
    jp.pose = pose;
    for (std::size_t i = 0; i < 2; ++i) {
      const ArmAngles& q = i == 0 ? arm1 : arm2;
      jp.arms[i] = {held_joint_angle(scene_.arms[i], 0, q[0]),
                    held_joint_angle(scene_.arms[i], 1, q[1])};
    }
    if (slot == r.kept.size()) {
      r.kept.push_back(jp);
    } else {
      r.kept[slot] = jp;
    }
  }

  const Scene& scene_;
  const Graph& graph_;
  const int node_;
  const int p_;  // the node's grid
  const CgraspGrid& grid_;
  const long base_cells_;
  const std::vector<std::optional<Reach>>& reached_;
  const std::size_t keep_;
  Random& random_;
  JumpPoints& out_;
};

}  // namespace

bool scan_jump_points(const Scene& scene, const Graph& graph, int node,
                      const std::vector<std::optional<Reach>>& reached, std::size_t keep,
                      Random& random, PlanContext& context, JumpPoints& out) {
  Scanner scanner(scene, graph, node, reached, keep, random, out);
  return scanner.run(context);
}

}  // namespace dualarm::planner2

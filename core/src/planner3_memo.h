#pragma once
// What Planner 3's search has learnt of the closed chain's grid, kept because its moves come back
// to the same points again and again. Internal to the core.

#include "dualarm/chain3.h"
#include "dualarm/scene.h"
#include "dualarm/validity.h"

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace dualarm::planner3 {

// What the search has learnt of the grid, kept because down motions and walks come back to the
// same points again and again (every escape from a minimum starts at it, and most descend back
// into it): each point's adjacent points, the potential and collision of a point, and whether
// the transfer step between two adjacent points is free. Each is a function of the grid points
// alone (a point's configuration is the same up to whole turns of the joints without stops,
// which unwrapped_near chooses). Bounded: everything is forgotten when a table is full, so the
// same search makes the same choices whatever it has forgotten, natively and in wasm alike.
class GridMemo {
 public:
  explicit GridMemo(const Chain3Grid& grid)
      : usable_(grid.nx < (1 << 12) && grid.ny < (1 << 12) && grid.n < (1 << 10)) {}

  struct Point {
    bool potential_known = false;
    double u = 0.0;
    bool collision_known = false;
    CollisionResult collision{};  // first_collision's answer
    bool within_limits = false;   // and within_joint_limits's: is_free is both
  };

  // The adjacent points of `c` (chain3_neighbours), or nullptr when the memo is not usable.
  const std::vector<Chain3Coords>* neighbours(const Scene& scene, const Chain3Grid& grid,
                                              const Chain3Coords& c) {
    if (!usable_) return nullptr;
    auto [it, added] = neighbours_.try_emplace(key(c));
    if (added) chain3_neighbours(scene, grid, c, it->second);
    return &it->second;
  }
  Point* point(const Chain3Coords& c) { return usable_ ? &points_[key(c)] : nullptr; }
  // -1 unknown, 0 blocked, 1 free: the step from `from` to its k-th adjacent point
  signed char* step(const Chain3Coords& from, std::size_t k) {
    return usable_ ? &steps_.try_emplace(key(from) * 64 + k, -1).first->second : nullptr;
  }
  // Forgets everything when a table is full; called where no reference into it is held.
  void bound() {
    if (neighbours_.size() > kPoints || points_.size() > kFacts || steps_.size() > kFacts) {
      neighbours_.clear();
      points_.clear();
      steps_.clear();
    }
  }

 private:
  static constexpr std::size_t kPoints = 4'096;  // about 2 KB each
  static constexpr std::size_t kFacts = 131'072;

  // 12 bits each for ix and iy, 10 for itheta and each phi, 2 for the elbows, 1 for the
  // pairing: 57 bits, so that a step's key (times 64, plus the neighbour's index) fits too
  static std::uint64_t key(const Chain3Coords& c) {
    std::uint64_t k = static_cast<std::uint64_t>(c.ix);
    k = (k << 12) | static_cast<std::uint64_t>(c.iy);
    k = (k << 10) | static_cast<std::uint64_t>(c.itheta);
    k = (k << 10) | static_cast<std::uint64_t>(c.iphi[0]);
    k = (k << 10) | static_cast<std::uint64_t>(c.iphi[1]);
    k = (k << 1) | (c.elbow[0] > 0 ? 1u : 0u);
    k = (k << 1) | (c.elbow[1] > 0 ? 1u : 0u);
    return (k << 1) | (c.pairing[0] == 0 ? 0u : 1u);
  }

  bool usable_;
  std::unordered_map<std::uint64_t, std::vector<Chain3Coords>> neighbours_;
  std::unordered_map<std::uint64_t, Point> points_;
  std::unordered_map<std::uint64_t, signed char> steps_;
};

}  // namespace dualarm::planner3

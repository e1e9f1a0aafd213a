#include "dualarm/transit.h"

#include "dualarm/geometry.h"
#include "dualarm/kinematics.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

namespace dualarm {
namespace {

// One joint the search moves: its grid runs from its `from` value in steps of step_rad.
struct GridJoint {
  std::size_t arm = 0;
  std::size_t index = 0;
  bool limited = false;
  double lo = 0.0;    // rad
  double hi = 0.0;    // rad
  double from = 0.0;  // rad, value at offset 0
  double to = 0.0;    // rad, the target as given
};

// What is known of a grid node. Validity is tested lazily, when a node is popped: most nodes
// pushed are never popped, and a node's place in the queue does not depend on its validity.
enum class NodeState : unsigned char {
  Pending,  // queued; not yet tested
  Blocked,  // not free
  Refused,  // free, but no motion to it from an expanded neighbour was free
  Closed,   // reached and expanded
};

// Open-addressing set of grid nodes keyed by their offsets, reduced modulo `period` on the joints
// that wrap by whole grid steps. Only membership is ever asked, so its layout cannot change a
// result.
class NodeTable {
 public:
  NodeTable(std::vector<char> wraps, int period)
      : width_(wraps.size()), wraps_(std::move(wraps)), period_(period), slots_(1024) {
    assert(width_ <= kMaxWidth);
  }

  std::size_t size() const { return nodes_.size(); }
  const int* offsets(std::size_t node) const { return &offsets_[node * width_]; }
  int parent(std::size_t node) const { return nodes_[node].parent; }
  NodeState state(std::size_t node) const { return nodes_[node].state; }
  double clearance(std::size_t node) const { return nodes_[node].clearance; }
  void set_clearance(std::size_t node, double c) { nodes_[node].clearance = c; }
  void set_offsets(std::size_t node, const int* offsets) {
    std::copy(offsets, offsets + width_, offsets_.begin() + static_cast<long>(node * width_));
  }
  void set(std::size_t node, NodeState state, int parent) {
    nodes_[node].state = state;
    nodes_[node].parent = parent;
  }

  // The node at these offsets (or a whole number of turns away on wrapping joints), or -1.
  int find(const int* offsets) const {
    std::array<int, kMaxWidth> k;
    for (std::size_t j = 0; j < width_; ++j) k[j] = key(j, offsets[j]);
    const std::uint64_t h = hash(k.data());
    const std::uint32_t tag = tag_of(h);
    for (std::size_t s = h & mask(); slots_[s].node != kEmpty; s = (s + 1) & mask()) {
      if (slots_[s].tag == tag && same_key(static_cast<std::size_t>(slots_[s].node), k.data())) {
        return slots_[s].node;
      }
    }
    return -1;
  }

  // Adds a node known to be absent, pending; nodes are numbered in insertion order.
  int insert(const int* offsets, int parent) {
    if (2 * (size() + 1) > slots_.size()) grow();
    const int node = static_cast<int>(size());
    offsets_.insert(offsets_.end(), offsets, offsets + width_);
    nodes_.push_back({parent, NodeState::Pending, 0.0});
    place(node);
    return node;
  }

 private:
  static constexpr int kEmpty = -1;
  static constexpr std::size_t kMaxWidth = 2 * kMaxLinks;

  struct Node {
    int parent = -1;
    NodeState state = NodeState::Pending;
    double clearance = 0.0;  // m, of a reached node, for the motion proofs of its neighbours
  };
  // The hash's high half, kept in the slot so that most probes need not read the offsets.
  struct Slot {
    int node = kEmpty;
    std::uint32_t tag = 0;
  };
  static std::uint32_t tag_of(std::uint64_t h) { return static_cast<std::uint32_t>(h >> 32); }

  std::size_t mask() const { return slots_.size() - 1; }

  // Offsets move one step at a time, so they stay within a few turns of 0: a loop beats `%`.
  int key(std::size_t j, int offset) const {
    if (!wraps_[j]) return offset;
    while (offset < 0) offset += period_;
    while (offset >= period_) offset -= period_;
    return offset;
  }

  std::uint64_t hash(const int* keys) const {
    std::uint64_t h = 0x9E3779B97F4A7C15ULL;
    for (std::size_t j = 0; j < width_; ++j) {
      h ^= static_cast<std::uint32_t>(keys[j]);
      h *= 0xBF58476D1CE4E5B9ULL;
      h ^= h >> 29;
    }
    h *= 0x94D049BB133111EBULL;
    return h ^ (h >> 32);
  }

  bool same_key(std::size_t node, const int* keys) const {
    const int* o = &offsets_[node * width_];
    for (std::size_t j = 0; j < width_; ++j) {
      if (key(j, o[j]) != keys[j]) return false;
    }
    return true;
  }

  void place(int node) {
    const int* o = offsets(static_cast<std::size_t>(node));
    std::array<int, kMaxWidth> k;
    for (std::size_t j = 0; j < width_; ++j) k[j] = key(j, o[j]);
    const std::uint64_t h = hash(k.data());
    std::size_t s = h & mask();
    while (slots_[s].node != kEmpty) s = (s + 1) & mask();
    slots_[s] = {node, tag_of(h)};
  }

  void grow() {
    slots_.assign(2 * slots_.size(), Slot{});
    for (std::size_t n = 0; n < size(); ++n) place(static_cast<int>(n));
  }

  std::size_t width_;
  std::vector<char> wraps_;   // per joint
  int period_;                // grid steps in a turn, on wrapping joints
  std::vector<int> offsets_;  // width_ per node, as reached (not reduced)
  std::vector<Node> nodes_;
  std::vector<Slot> slots_;  // size a power of two
};

// Best first: lowest priority, ties to the node inserted first.
struct Open {
  double priority = 0.0;
  int node = 0;
};
struct Later {
  bool operator()(const Open& a, const Open& b) const {
    return a.priority > b.priority || (a.priority == b.priority && a.node > b.node);
  }
};

struct Search {
  const Validity& validity;
  const TransitSettings& settings;
  const Config& from;
  const Config& to;
  std::vector<GridJoint> joints;
  // wrapping joints: a full turn is `period` steps when the step divides 2 pi, so that nodes a
  // turn apart are one node; otherwise offsets stay within a turn either way
  int period = 0;
  bool period_exact = false;
};

double node_value(const GridJoint& g, int offset, double step) {
  return g.from + static_cast<double>(offset) * step;
}

// The target of a joint seen from value v: `to`, or on a wrapping joint its equivalent nearest v.
double target_from(const GridJoint& g, double v) {
  return g.limited ? g.to : nearest_equivalent(g.to, v);
}

void set_node(const Search& s, const int* offsets, Config& c) {
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    const GridJoint& g = s.joints[j];
    c.arms[g.arm][g.index] = node_value(g, offsets[j], s.settings.step_rad);
  }
}

// rad, a joint's share of the paper's simple distance function: its distance to the target,
// modulo 2 pi on a wrapping joint. Rounds by truncation, not std::round (a libm call in the
// hottest loop); the two differ only where both ways round are equally far.
double distance_term(const GridJoint& g, double v) {
  const double d = v - g.to;
  if (g.limited) return std::abs(d);
  const double turns = d / kTwoPi;
  const double k =
      static_cast<double>(static_cast<std::int64_t>(turns + (turns >= 0.0 ? 0.5 : -0.5)));
  return std::abs(d - k * kTwoPi);
}

bool within_one_step(const Search& s, const Config& c) {
  for (const GridJoint& g : s.joints) {
    if (!(distance_term(g, c.arms[g.arm][g.index]) <= s.settings.step_rad)) return false;
  }
  return true;
}

// `to` with each wrapping joint moved by whole turns to the equivalent nearest `near`.
Config goal_near(const Search& s, const Config& near) {
  Config goal = s.to;
  for (const GridJoint& g : s.joints) {
    goal.arms[g.arm][g.index] = target_from(g, near.arms[g.arm][g.index]);
  }
  return goal;
}

// Whether joint j's offset is on the grid: within the limits of a limited joint, within a turn
// either way on a wrapping joint whose turn is not a whole number of steps (one that is wraps
// onto itself in the node table).
bool on_grid(const Search& s, std::size_t j, int offset) {
  const GridJoint& g = s.joints[j];
  if (g.limited) {
    const double v = node_value(g, offset, s.settings.step_rad);
    return g.lo <= v && v <= g.hi;
  }
  return s.period_exact || (offset >= -s.period && offset <= s.period);
}

std::vector<Config> path_to(const Search& s, const NodeTable& table, int last) {
  std::vector<int> chain;
  for (int n = last; n >= 0; n = table.parent(static_cast<std::size_t>(n))) chain.push_back(n);
  std::vector<Config> out;
  out.reserve(chain.size());
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    Config c = s.from;
    set_node(s, table.offsets(static_cast<std::size_t>(*it)), c);
    out.push_back(std::move(c));
  }
  return out;
}

// The grid step taken from a to b: (joint + 1) times its sign.
int step_of(const Search& s, const Config& a, const Config& b) {
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    const GridJoint& g = s.joints[j];
    const double d = b.arms[g.arm][g.index] - a.arms[g.arm][g.index];
    if (d != 0.0) return (d > 0.0 ? 1 : -1) * static_cast<int>(j + 1);
  }
  return 0;
}

// Runs of one grid step in one direction become one straight motion, kept only if the validity
// seam accepts that motion too (its samples are not those of the steps it replaces).
std::vector<Config> merge_collinear(const Search& s, std::vector<Config> nodes) {
  if (nodes.size() < 3) return nodes;
  std::vector<Config> out;
  out.push_back(nodes[0]);
  std::size_t start = 0;
  while (start + 1 < nodes.size()) {
    const int dir = step_of(s, nodes[start], nodes[start + 1]);
    std::size_t end = start + 1;
    while (end + 1 < nodes.size() && step_of(s, nodes[end], nodes[end + 1]) == dir) ++end;
    if (end - start >= 2 && s.validity.is_interior_free(nodes[start], nodes[end])) {
      out.push_back(nodes[end]);
    } else {
      for (std::size_t k = start + 1; k <= end; ++k) out.push_back(nodes[k]);
    }
    start = end;
  }
  return out;
}

}  // namespace

TransitResult plan_transit(const Validity& validity, const Config& from, const Config& to,
                           const TransitSettings& settings, PlanContext& context) {
  assert(settings.step_rad > 0.0);
  assert(from.object.x == to.object.x && from.object.y == to.object.y &&
         from.object.theta == to.object.theta);
  const Scene& scene = *validity.scene;
  Search s{validity, settings, from, to, {}, 0, false};
  for (std::size_t i = 0; i < 2; ++i) {
    if (!settings.moving[i]) {
      assert(from.arms[i] == to.arms[i]);
      continue;
    }
    const Arm& arm = scene.arms[i];
    for (std::size_t k = 0; k < arm.links.size(); ++k) {
      const JointLimit limit = k < arm.limits.size() ? arm.limits[k] : JointLimit{};
      s.joints.push_back({i, k, limit.limited, limit.lo, limit.hi, from.arms[i][k], to.arms[i][k]});
    }
  }
  const double turns = kTwoPi / settings.step_rad;
  s.period = static_cast<int>(std::ceil(turns - 1e-9));
  s.period_exact = std::abs(turns - std::round(turns)) <= 1e-9 * turns;
  if (s.period_exact) s.period = static_cast<int>(std::round(turns));

  TransitResult result;
  if (!validity.is_free(from) || !validity.is_free(to)) return result;

  // the straight motion, the short way round on wrapping joints, often suffices
  const Config direct = goal_near(s, from);
  if (validity.is_motion_free(from, direct)) {
    result.found = true;
    result.waypoints = {from, direct};
    return result;
  }
  // Straight motions again, each wrapping joint either way round, both arms together or one
  // after the other: where the arms are in each other's way, one often passes while the other
  // waits or goes round the other way. At most 3 x 2^4 motions, far cheaper than a grid search.
  if (settings.shortcuts) {
    std::vector<std::size_t> wrapping;
    for (std::size_t j = 0; j < s.joints.size(); ++j) {
      const GridJoint& g = s.joints[j];
      if (!g.limited && direct.arms[g.arm][g.index] != g.from) wrapping.push_back(j);
    }
    const bool both = settings.moving[0] && settings.moving[1];
    const std::size_t ways = std::size_t{1} << std::min<std::size_t>(wrapping.size(), 4);
    for (std::size_t way = 0; way < ways; ++way) {
      Config goal = direct;
      for (std::size_t w = 0; w < wrapping.size() && w < 4; ++w) {
        if ((way >> w & 1u) == 0) continue;
        const GridJoint& g = s.joints[wrapping[w]];
        double& q = goal.arms[g.arm][g.index];
        q += q > g.from ? -kTwoPi : kTwoPi;  // the long way round
      }
      if (way != 0 && validity.is_motion_free(from, goal)) {
        result.found = true;
        result.waypoints = {from, goal};
        return result;
      }
      if (!both) continue;
      for (const std::size_t first : {std::size_t{0}, std::size_t{1}}) {
        Config mid = from;
        mid.arms[first] = goal.arms[first];
        if (validity.is_free(mid) && validity.is_motion_free(from, mid) &&
            validity.is_motion_free(mid, goal)) {
          result.found = true;
          result.waypoints = {from, mid, goal};
          return result;
        }
      }
    }
  }
  if (s.joints.empty()) return result;

  const std::size_t m = s.joints.size();
  std::vector<char> wraps(m);
  for (std::size_t j = 0; j < m; ++j) wraps[j] = !s.joints[j].limited && s.period_exact;
  NodeTable table(std::move(wraps), s.period);
  std::priority_queue<Open, std::vector<Open>, Later> open;
  std::vector<int> zero(m, 0);
  table.insert(zero.data(), -1);
  table.set(0, NodeState::Closed, -1);
  table.set_clearance(0, validity.probe_arms(from).clearance);
  open.push({0.0, 0});

  // scratch reused by every expansion
  Config here = from;
  Config other = from;
  std::vector<int> offsets(m);
  std::vector<double> terms(m);
  const double budget = static_cast<double>(std::max(1L, settings.max_expansions));

  // Is the motion from reached node n (its configuration in `other`) to `here` free?
  auto joined = [&](int n, double here_clearance) {
    return validity.proves_motion_free(other, table.clearance(static_cast<std::size_t>(n)), here,
                                       here_clearance) ||
           validity.is_interior_free(other, here);
  };

  // Makes a pending node `u` (its configuration in `here`) reached or not: free, and joined by a
  // free motion to its parent or, failing that, to another expanded neighbour (first in joint
  // order), as an eager search that tested every motion when it was generated would have it.
  // The bar's pose is from's, free, so probe_arms decides.
  auto reach = [&](int u) {
    const std::size_t uu = static_cast<std::size_t>(u);
    const ArmsProbe probe = validity.probe_arms(here);
    if (!probe.free) {
      table.set(uu, NodeState::Blocked, -1);
      return false;
    }
    table.set_clearance(uu, probe.clearance);
    const int first = table.parent(uu);
    set_node(s, table.offsets(static_cast<std::size_t>(first)), other);
    if (joined(first, probe.clearance)) {
      table.set(uu, NodeState::Closed, first);
      return true;
    }
    for (std::size_t j = 0; j < m; ++j) {
      for (int dir = -1; dir <= 1; dir += 2) {
        offsets.assign(table.offsets(uu), table.offsets(uu) + m);
        offsets[j] += dir;
        if (!on_grid(s, j, offsets[j])) continue;
        const int n = table.find(offsets.data());
        if (n < 0 || n == first || table.state(static_cast<std::size_t>(n)) != NodeState::Closed) {
          continue;
        }
        // a neighbour reached a turn away is not one step from here in joint values
        const int* at = table.offsets(static_cast<std::size_t>(n));
        if (!std::equal(at, at + m, offsets.begin())) continue;
        set_node(s, offsets.data(), other);
        if (joined(n, probe.clearance)) {
          table.set(uu, NodeState::Closed, n);
          return true;
        }
      }
    }
    table.set(uu, NodeState::Refused, -1);
    return false;
  };

  while (!open.empty() && result.expanded < settings.max_expansions) {
    if (!context.keep_going(static_cast<double>(result.expanded) / budget, "transit")) break;
    const int u = open.top().node;
    open.pop();
    set_node(s, table.offsets(static_cast<std::size_t>(u)), here);
    if (u != 0 && !reach(u)) continue;
    ++result.expanded;

    // node 0's goal test is the direct motion, already refused
    if (u != 0 && within_one_step(s, here)) {
      const Config goal = goal_near(s, here);
      const ArmsProbe at_goal = validity.probe_arms(goal);
      if (at_goal.free &&
          (validity.proves_motion_free(here, table.clearance(static_cast<std::size_t>(u)), goal,
                                       at_goal.clearance) ||
           validity.is_interior_free(here, goal))) {
        result.waypoints = merge_collinear(s, path_to(s, table, u));
        result.waypoints.push_back(goal);
        result.found = true;
        return result;
      }
    }

    // 2m neighbours, one step either way on each joint, queued untested by the paper's simple
    // distance function: the sum of the joints' terms, in steps
    double total = 0.0;
    for (std::size_t j = 0; j < m; ++j) {
      const GridJoint& g = s.joints[j];
      terms[j] = distance_term(g, here.arms[g.arm][g.index]);
      total += terms[j];
    }
    for (std::size_t j = 0; j < m; ++j) {
      const GridJoint& g = s.joints[j];
      for (int dir = -1; dir <= 1; dir += 2) {
        // copied each time: an insertion may move the table's storage
        const std::size_t uu = static_cast<std::size_t>(u);
        offsets.assign(table.offsets(uu), table.offsets(uu) + m);
        offsets[j] += dir;
        if (!on_grid(s, j, offsets[j])) continue;
        int n = table.find(offsets.data());
        if (n >= 0 && table.state(static_cast<std::size_t>(n)) != NodeState::Refused) continue;
        if (n < 0) {
          n = table.insert(offsets.data(), u);
        } else {
          // a node refused before may be joined from this one, with the values seen from here
          table.set_offsets(static_cast<std::size_t>(n), offsets.data());
          table.set(static_cast<std::size_t>(n), NodeState::Pending, u);
        }
        const double term = distance_term(g, node_value(g, offsets[j], settings.step_rad));
        open.push({(total - terms[j] + term) / settings.step_rad, n});
      }
    }
  }
  return result;
}

}  // namespace dualarm

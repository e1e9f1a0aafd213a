#pragma once
// The grid search's nodes: an open-addressing set keyed by the nodes' grid offsets, with what is
// known of each node. Internal to the core (core/src/transit_grid.cpp).

#include "dualarm/scene.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace dualarm::detail {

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

}  // namespace dualarm::detail

#pragma once
// The bar search's memory of cells: the types with which each reached cell was accepted, and the
// grasp sets of recently seen cells. Internal to the core.

#include "planner1_grasps.h"
#include "search.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dualarm::planner1 {

// The types with which each reached cell was accepted, by grid index: open addressing with
// linear probing, so a run touches memory in proportion to the cells it reaches, not to the grid
// (fresh pages are costly). Never iterated. Growing rehashes every cell reached (millions at
// 512 x 512 x 720, a few hundred milliseconds), so it polls the search's phase; a stop there leaves
// the table abandoned, every cell seen, and the search stops at its next poll.
class CellTypes {
 public:
  explicit CellTypes(detail::PhaseTimer& phase) : slots_(1u << 12), phase_(phase) {}

  TypeMask get(std::int64_t cell) const {
    if (abandoned_) return 0xFF;
    for (std::size_t at = slot(cell);; at = (at + 1) & (slots_.size() - 1)) {
      if (slots_[at].cell == cell) return slots_[at].types;
      if (slots_[at].cell == kEmpty) return 0;
    }
  }
  void add(std::int64_t cell, TypeMask types) {
    if (abandoned_) return;
    if (2 * (size_ + 1) > slots_.size() && !grow()) return;
    std::size_t at = slot(cell);
    while (slots_[at].cell != kEmpty && slots_[at].cell != cell) {
      at = (at + 1) & (slots_.size() - 1);
    }
    if (slots_[at].cell == kEmpty) ++size_;
    slots_[at].cell = cell;
    slots_[at].types = static_cast<TypeMask>(slots_[at].types | types);
  }
  std::size_t size() const { return size_; }

 private:
  static constexpr std::int64_t kEmpty = -1;
  struct Slot {
    std::int64_t cell = kEmpty;
    TypeMask types = 0;
  };
  std::size_t slot(std::int64_t cell) const {
    // Fibonacci hashing: the top bits of the product spread neighbouring cells apart
    const std::uint64_t h = static_cast<std::uint64_t>(cell) * 0x9E3779B97F4A7C15ull;
    return static_cast<std::size_t>(h >> 20) & (slots_.size() - 1);
  }
  // False when the context said stop during the rehash. The new table is filled a slice at a
  // time between polls: its first touch alone takes tens of milliseconds at millions of slots.
  bool grow() {
    constexpr std::size_t kSlice = std::size_t{1} << 16;
    const std::size_t bigger = slots_.size() * 2;
    std::vector<Slot> old;
    old.reserve(bigger);
    while (old.size() < bigger) {
      if (!phase_.keep_going(0.25)) return abandon();
      old.resize(std::min(bigger, old.size() + kSlice));
    }
    old.swap(slots_);
    size_ = 0;
    for (std::size_t i = 0; i < old.size(); ++i) {
      if ((i & (kSlice - 1)) == kSlice - 1 && !phase_.keep_going(0.25)) return abandon();
      if (old[i].cell != kEmpty) add(old[i].cell, old[i].types);
    }
    return true;
  }
  bool abandon() {
    abandoned_ = true;
    return false;
  }
  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  detail::PhaseTimer& phase_;
  bool abandoned_ = false;
};

// Recently computed grasp sets by cell, direct-mapped: a cell is tested from several neighbours
// and expanded later, and its arms' clearances are the costly part. A slot holds one cell; a
// miss recomputes, so the cache changes no result.
class GraspCache {
 public:
  static constexpr std::size_t kSlots = 2048;
  GraspCache() : cells_(kSlots, -1), sets_(kSlots) {}

  // The slot of `cell`, filled by `compute` on a miss. Valid until the next call.
  template <class Compute>
  GraspSet& get(std::int64_t cell, Compute&& compute) {
    const std::size_t at = slot(cell);
    if (cells_[at] != cell) {
      cells_[at] = cell;
      compute(sets_[at]);
    }
    return sets_[at];
  }
  void put(std::int64_t cell, const GraspSet& set) {
    const std::size_t at = slot(cell);
    cells_[at] = cell;
    sets_[at] = set;
  }

 private:
  static std::size_t slot(std::int64_t cell) {
    const std::uint64_t h = static_cast<std::uint64_t>(cell) * 0x9E3779B97F4A7C15ull;
    return static_cast<std::size_t>(h >> 40) & (kSlots - 1);
  }
  std::vector<std::int64_t> cells_;
  std::vector<GraspSet> sets_;
};

}  // namespace dualarm::planner1

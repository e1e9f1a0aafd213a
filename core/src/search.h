#pragma once
// Pieces every grid search of the planners shares: a best-first queue whose ties are broken by a
// number the caller gives (so the order is the same on every build), the index of a wrapped grid
// axis, and a phase timer that polls the run's context under the phase's name. Internal to the
// core.

#include "dualarm/plan.h"
#include "dualarm/plan_context.h"

#include <cstdint>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace dualarm::detail {

/// Least priority first; among equal priorities, the least tie. With distinct ties (an insertion
/// counter, a node id) the order of pops is fully determined, whatever the standard library.
template <class Priority, class Item>
class BestFirstQueue {
 public:
  struct Entry {
    Priority priority{};
    std::uint64_t tie = 0;
    Item item{};
  };

  void push(Priority priority, std::uint64_t tie, Item item) {
    heap_.push(Entry{priority, tie, std::move(item)});
  }
  /// Pushes with the next insertion number as the tie (first pushed, first popped).
  void push(Priority priority, Item item) { push(priority, pushes_++, std::move(item)); }
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  const Entry& top() const { return heap_.top(); }
  Entry pop() {
    Entry e = heap_.top();
    heap_.pop();
    return e;
  }

 private:
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const {
      return a.priority != b.priority ? a.priority > b.priority : a.tie > b.tie;
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, Later> heap_;
  std::uint64_t pushes_ = 0;
};

/// `v` on a wrapped axis of `n` cells: in [0, n) for any v, negative ones included. A step off
/// either end, the common case in the searches' inner loops, costs no division.
template <class Int>
constexpr Int wrapped_index(Int v, Int n) {
  if (v >= n) {
    v -= n;
  } else if (v < 0) {
    v += n;
  }
  if (v >= 0 && v < n) return v;
  return ((v % n) + n) % n;
}

/// One phase of a plan run: polls the context under the phase's name, and records the phase's
/// time into the plan's stats as `<name>_ms` when it ends.
class PhaseTimer {
 public:
  PhaseTimer(PlanContext& context, const char* name) : PhaseTimer(context, name, name) {}
  /// A phase whose time goes into the stats as `<stat>_ms` ("bar search" as `bar_search_ms`).
  PhaseTimer(PlanContext& context, const char* name, const char* stat)
      : context_(context), name_(name), stat_(stat), t0_(context.elapsed_ms()) {}

  /// The context's keep_going, under this phase's name.
  bool keep_going(double fraction) { return context_.keep_going(fraction, name_); }
  /// Milliseconds since the phase began.
  double elapsed_ms() const { return context_.elapsed_ms() - t0_; }
  /// Writes `<stat>_ms` into `plan`'s stats.
  void record(Plan& plan) const { plan.stats[std::string(stat_) + "_ms"] = elapsed_ms(); }

 private:
  PlanContext& context_;
  const char* name_;
  const char* stat_;
  double t0_;
};

}  // namespace dualarm::detail

#pragma once
/// What a planner run is given besides the scene and its settings: the seed, a time limit,
/// progress reports and cancellation. The core knows nothing of threads, terminals or JavaScript.

#include "dualarm/plan.h"

#include <chrono>
#include <cstdint>
#include <functional>
#include <string_view>

namespace dualarm {

/// Called with the fraction done (0..1, an estimate) and the phase name; returning false cancels.
using ProgressFn = std::function<bool(double fraction, std::string_view phase)>;
/// True once the caller wants the run stopped (a Ctrl-C, a cancel button): asked at every poll,
/// so it must be cheap (read a flag).
using CancelFn = std::function<bool()>;

class PlanContext {
 public:
  PlanContext(std::uint64_t seed = 1, double seconds_allowed = 60.0, ProgressFn progress = {});

  /// Polled in every planner loop: false once the time limit is past or the caller cancelled
  /// (`cancel` said so, or the progress call returned false). Cheap enough to call per
  /// expansion; reports progress at most every `report_interval_s`. The long loops poll it after
  /// a fixed amount of work, so that a stop comes within milliseconds whatever the phase.
  bool keep_going(double fraction, std::string_view phase);
  /// Timeout or Cancelled after keep_going returned false; Solved before.
  PlanStatus stop_status() const { return stop_; }
  double elapsed_ms() const;

  std::uint64_t seed() const { return seed_; }
  double seconds_allowed() const { return seconds_allowed_; }  // before a Timeout

  double report_interval_s = 0.05;  // s, between two progress calls
  CancelFn cancel;                  // asked at every poll when set; true stops with Cancelled

 private:
  std::uint64_t seed_;
  double seconds_allowed_;
  ProgressFn progress_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_report_;
  PlanStatus stop_ = PlanStatus::Solved;
};

}  // namespace dualarm

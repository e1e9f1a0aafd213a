#include "dualarm/plan_context.h"

#include <utility>

namespace dualarm {

PlanContext::PlanContext(std::uint64_t seed, double seconds_allowed, ProgressFn progress)
    : seed_(seed),
      seconds_allowed_(seconds_allowed),
      progress_(std::move(progress)),
      start_(std::chrono::steady_clock::now()),
      last_report_(start_) {}

double PlanContext::elapsed_ms() const {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
      .count();
}

bool PlanContext::keep_going(double fraction, std::string_view phase) {
  if (stop_ != PlanStatus::Solved) return false;
  if (cancel && cancel()) {
    stop_ = PlanStatus::Cancelled;
    return false;
  }
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - start_).count() > seconds_allowed_) {
    stop_ = PlanStatus::Timeout;
    return false;
  }
  if (progress_ && std::chrono::duration<double>(now - last_report_).count() >= report_interval_s) {
    last_report_ = now;
    if (!progress_(fraction, phase)) {
      stop_ = PlanStatus::Cancelled;
      return false;
    }
  }
  return true;
}

}  // namespace dualarm

#pragma once
// What `dualarm plan` does on a terminal: a progress bar redrawn in place on stderr, and Ctrl-C
// turned into a request to cancel that the planner sees through its progress callback.

#include <string>
#include <string_view>

namespace dualarm::cli {

// Catches SIGINT while it lives; a second Ctrl-C kills the process as usual. Restores the previous
// handler when destroyed.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // True once Ctrl-C was pressed.
  static bool interrupted();
};

// "[##########----------]  50% bar search", drawn only when stderr is a terminal.
class ProgressBar {
 public:
  ProgressBar();
  void update(double fraction, std::string_view phase);
  // Erases the bar so that the summary line takes its place.
  void clear();

 private:
  bool enabled_ = false;
  bool drawn_ = false;
  int percent_ = -1;
  std::string phase_;
};

}  // namespace dualarm::cli

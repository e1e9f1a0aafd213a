#include "terminal.h"

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>

namespace dualarm::cli {
namespace {

std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");
struct sigaction g_previous {};

extern "C" void on_interrupt(int) {
  g_interrupted.store(true);
}

constexpr int kBarWidth = 30;  // characters between the brackets

}  // namespace

InterruptGuard::InterruptGuard() {
  g_interrupted.store(false);
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  // one Ctrl-C cancels and the plan is still written; a second one kills as usual
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &g_previous);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_previous, nullptr);
}

bool InterruptGuard::interrupted() {
  return g_interrupted.load();
}

ProgressBar::ProgressBar() : enabled_(isatty(STDERR_FILENO) == 1) {}

void ProgressBar::update(double fraction, std::string_view phase) {
  if (!enabled_) return;
  const double f = std::clamp(fraction, 0.0, 1.0);
  const int percent = static_cast<int>(f * 100.0);
  if (percent == percent_ && phase == phase_) return;
  percent_ = percent;
  phase_ = phase;
  const int filled = static_cast<int>(f * kBarWidth);
  std::string line = "\r[";
  line.append(static_cast<std::size_t>(filled), '#');
  line.append(static_cast<std::size_t>(kBarWidth - filled), '-');
  char number[16];
  std::snprintf(number, sizeof number, "] %3d%% ", percent);
  line += number;
  line += phase_;
  line += "\033[K";  // erase what a longer phase name left
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::clear() {
  if (!drawn_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace dualarm::cli

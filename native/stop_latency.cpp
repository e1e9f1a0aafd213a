// dualarm_stop_latency: how long after a time limit or a cancel each planner returns, per phase.
// Each case is run once to its end (or its cap) to learn how long it takes and when it enters
// each phase; then again with time limits spread over that time and in the middle of every
// phase, and again with cancels at the same times, and the return is timed against the
// deadline, by the wall clock and by the planner's CPU time. The worst overshoot of each planner
// and phase (the last one its progress reported before the deadline) is printed, with a warning
// where it passes the 50 ms goal. It prints figures and exits 0 whatever they are: a loaded
// machine stretches them, so they judge nothing.

#include "bench_table.h"
#include "bundled_scene.h"
#include "dualarm/api.h"
#include "dualarm/planner1.h"
#include "dualarm/planner2.h"
#include "dualarm/planner3.h"
#include "dualarm/scene_gen.h"
#include "dualarm/scene_io.h"

#include <pthread.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

namespace dualarm::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kGoalMs = 50.0;  // the stop latency aimed at

struct Case {
  std::string name;
  int planner = 1;
  Scene scene;
  Planner1Settings p1{};
  Planner2Settings p2{};
  Planner3Settings p3{};
  double cap_s = 1.0;  // s, the reference run's time limit: deadlines fall before it
};

Plan run_case(const Case& c, PlanContext& context) {
  switch (c.planner) {
    case 1:
      return plan_planner1(c.scene, c.p1, context);
    case 2:
      return plan_planner2(c.scene, c.p2, context);
    default:
      return plan_planner3(c.scene, c.p3, context);
  }
}

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The phases of a run as its progress reports name them, by the time each was first reported.
struct Timeline {
  std::vector<std::pair<double, std::string>> starts;  // ms from the start, phase
};

struct Reference {
  double ms = 0.0;
  PlanStatus status = PlanStatus::Solved;
  Timeline timeline;
};

// The case to its end (or its cap), its phases reported every millisecond.
Reference reference_run(const Case& c) {
  Reference r;
  const Clock::time_point t0 = Clock::now();
  PlanContext context(1, c.cap_s, [&](double, std::string_view phase) {
    if (r.timeline.starts.empty() || r.timeline.starts.back().second != phase) {
      r.timeline.starts.emplace_back(ms_since(t0), std::string(phase));
    }
    return true;
  });
  context.report_interval_s = 0.001;
  const Plan plan = run_case(c, context);
  r.ms = ms_since(t0);
  r.status = plan.status;
  return r;
}

enum class Stop { TimeLimit, Cancel };

struct Stopped {
  double overshoot_ms = -1.0;  // negative: the run ended before the deadline
  double cpu_ms = -1.0;        // the CPU time the planner used over that overshoot
  std::string phase;           // the last one reported before the deadline
};

double cpu_ms_of(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

// The CPU time the planning thread uses from a deadline on, read by a second thread at the
// deadline: on a loaded machine the wall clock counts the time others had the CPU too, this
// counts only the work the planner did before it noticed.
class CpuSinceDeadline {
 public:
  explicit CpuSinceDeadline(Clock::time_point deadline) {
    pthread_getcpuclockid(pthread_self(), &clock_);
    watcher_ = std::thread([this, deadline] {
      std::unique_lock<std::mutex> lock(mutex_);
      if (!woken_.wait_until(lock, deadline, [this] { return done_; })) {
        at_deadline_ms_ = cpu_ms_of(clock_);
      }
    });
  }
  CpuSinceDeadline(const CpuSinceDeadline&) = delete;
  CpuSinceDeadline& operator=(const CpuSinceDeadline&) = delete;
  ~CpuSinceDeadline() {
    if (watcher_.joinable()) finish();
  }

  // ms of CPU since the deadline, negative when the deadline had not come.
  double finish() {
    const double now = cpu_ms_of(clock_);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    woken_.notify_all();
    watcher_.join();
    return at_deadline_ms_ < 0.0 ? -1.0 : now - at_deadline_ms_;
  }

 private:
  clockid_t clock_{};
  std::mutex mutex_;
  std::condition_variable woken_;
  bool done_ = false;
  double at_deadline_ms_ = -1.0;
  std::thread watcher_;
};

// A run stopped at `deadline_ms`: by its time limit, or by a cancel as the CLI's Ctrl-C gives it
// (a flag set at the deadline, read at every poll). The phase is followed by progress calls
// every millisecond, which stop nothing.
Stopped stopped_run(const Case& c, Stop kind, double deadline_ms) {
  Stopped out;
  Clock::time_point t0 = Clock::now();
  const double limit_s = kind == Stop::TimeLimit ? deadline_ms / 1000.0 : c.cap_s + 60.0;
  PlanContext context(1, limit_s, [&](double, std::string_view phase) {
    if (out.phase.empty() || ms_since(t0) <= deadline_ms) out.phase = phase;
    return true;
  });
  context.report_interval_s = 0.001;
  if (kind == Stop::Cancel) context.cancel = [&] { return ms_since(t0) >= deadline_ms; };
  t0 = Clock::now();
  CpuSinceDeadline cpu(t0 + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double, std::milli>(deadline_ms)));
  const Plan plan = run_case(c, context);
  const double ms = ms_since(t0);
  const double cpu_ms = cpu.finish();
  const PlanStatus expected = kind == Stop::TimeLimit ? PlanStatus::Timeout : PlanStatus::Cancelled;
  if (plan.status == expected) {
    out.overshoot_ms = ms - deadline_ms;
    out.cpu_ms = std::max(cpu_ms, 0.0);
  }
  if (out.phase.empty()) out.phase = "(start)";
  return out;
}

// Evenly spread over the run, and the middle of every phase (its first stretch), so that a
// short phase is hit too.
std::vector<double> deadlines_of(const Reference& ref, int spread) {
  std::vector<double> out;
  for (int d = 0; d < spread; ++d) out.push_back(ref.ms * (d + 0.5) / spread);
  const auto& starts = ref.timeline.starts;
  std::vector<std::string> seen;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    if (std::find(seen.begin(), seen.end(), starts[i].second) != seen.end()) continue;
    seen.push_back(starts[i].second);
    const double end = i + 1 < starts.size() ? starts[i + 1].first : ref.ms;
    out.push_back(0.5 * (starts[i].first + end));
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Worst {
  double ms = -1.0;      // wall clock
  double cpu_ms = -1.0;  // the planner's CPU time
  std::string where;     // the case and the deadline of the worst wall-clock overshoot
  int runs = 0;
};

std::string figure(double ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", ms);
  return text;
}

std::string padded(const std::string& text, std::size_t width) {
  return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

std::vector<Case> cases(bool quick) {
  std::vector<Case> all;
  const auto add = [&](std::string name, int planner, Scene scene, double cap_s) {
    Case c;
    c.name = std::move(name);
    c.planner = planner;
    c.scene = std::move(scene);
    c.cap_s = cap_s;
    all.push_back(std::move(c));
    return &all.back();
  };
  const ClutterSettings clutter{};  // 1000 obstacles of 1000 vertices
  for (const char* figure : {"figure-2", "figure-3", "p1-wall"}) {
    add(figure, 1, bundled_scene(std::string("scenes/") + figure + ".json"), 2.0);
  }
  Case* fine =
      add("figure-2 at 512x512x720", 1, bundled_scene("scenes/figure-2.json"), quick ? 1.0 : 3.0);
  fine->p1.grid_x = 512;
  fine->p1.grid_y = 512;
  fine->p1.grid_theta = 720;
  add("figure-2 + 1000x1000 clutter", 1,
      add_clutter(bundled_scene("scenes/figure-2.json"), clutter), quick ? 1.0 : 3.0);

  add("figure-4", 2, bundled_scene("scenes/figure-4.json"), 2.0);
  Case* jumps = add("p2-no-swap, 100000 jump points", 2,
                    bundled_scene("tests/data/scenes/p2-no-swap.json"), quick ? 1.0 : 3.0);
  jumps->p2.max_jump_points = 100000;
  add("figure-4 + 1000x1000 clutter", 2,
      add_clutter(bundled_scene("scenes/figure-4.json"), clutter), quick ? 1.0 : 3.0);

  for (const char* figure : {"figure-1", "figure-5"}) {
    add(figure, 3, bundled_scene(std::string("scenes/") + figure + ".json"), 2.0);
  }
  add("figure-1 + 1000x1000 clutter", 3,
      add_clutter(bundled_scene("scenes/figure-1.json"), clutter), quick ? 1.0 : 3.0);
  return all;
}

int run(int argc, char** argv) {
  int deadlines = 4;
  bool quick = false;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--quick") {
      quick = true;
    } else if (arg == "--deadlines" && a + 1 < argc) {
      deadlines = std::max(1, std::atoi(argv[++a]));
    } else {
      std::cerr << "usage: dualarm_stop_latency [--quick] [--deadlines N]\n"
                   "  --quick        heavy cases capped at 1 s (test.sh)\n"
                   "  --deadlines N  time limits and cancels spread over each case's run, besides\n"
                   "                 one in the middle of each phase (default 4)\n";
      return 2;
    }
  }
  std::cout << "dualarm stop latency: per case, " << deadlines
            << " time limits and as many cancels spread over its run, and one of each in the "
               "middle of every phase\n"
            << machine_line(cpu_model(),
                            static_cast<unsigned>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN))),
                            api::build_info())
            << "\n\n"
            << std::flush;
  // worst overshoot by planner, phase and kind
  std::map<std::pair<int, std::string>, std::map<Stop, Worst>> worst;
  for (const Case& c : cases(quick)) {
    const Reference ref = reference_run(c);
    std::cout << "planner " << c.planner << "  " << padded(c.name, 34) << to_string(ref.status)
              << " after " << figure(ref.ms) << " ms;";
    for (const auto& [t, phase] : ref.timeline.starts) std::cout << ' ' << phase;
    std::cout << '\n' << std::flush;
    for (const double deadline : deadlines_of(ref, deadlines)) {
      for (const Stop kind : {Stop::TimeLimit, Stop::Cancel}) {
        const Stopped run = stopped_run(c, kind, deadline);
        if (run.overshoot_ms < 0.0) continue;  // done before the deadline
        Worst& w = worst[{c.planner, run.phase}][kind];
        ++w.runs;
        w.cpu_ms = std::max(w.cpu_ms, run.cpu_ms);
        if (run.overshoot_ms > w.ms) {
          w.ms = run.overshoot_ms;
          w.where = c.name + " at " + figure(deadline) + " ms";
        }
      }
    }
  }
  std::cout << "\nworst overshoot, ms after the deadline: wall clock / the planner's CPU time "
               "(runs stopped there)\n"
            << padded("planner  phase", 32) << padded("time limit", 22) << padded("cancel", 22)
            << "worst case (wall clock)\n";
  std::vector<std::string> warnings;
  for (const auto& [key, kinds] : worst) {
    std::cout << padded("planner " + std::to_string(key.first) + "  " + key.second, 32);
    std::string where;
    double most = -1.0;
    for (const Stop kind : {Stop::TimeLimit, Stop::Cancel}) {
      const auto it = kinds.find(kind);
      if (it == kinds.end()) {
        std::cout << padded("-", 22);
        continue;
      }
      const Worst& w = it->second;
      std::cout << padded(
          figure(w.ms) + " / " + figure(w.cpu_ms) + " (" + std::to_string(w.runs) + ")", 22);
      if (w.ms > most) {
        most = w.ms;
        where = (kind == Stop::TimeLimit ? "time limit: " : "cancel: ") + w.where;
      }
      if (w.ms > kGoalMs) {
        warnings.push_back("warning: planner " + std::to_string(key.first) + ", " + key.second +
                           ": " + (kind == Stop::TimeLimit ? "time limit" : "cancel") +
                           " overshot by " + figure(w.ms) + " ms (goal " + figure(kGoalMs) +
                           " ms), " + w.where);
      }
    }
    std::cout << where << '\n';
  }
  if (!warnings.empty()) std::cout << '\n';
  for (const std::string& w : warnings) std::cout << w << '\n';
  return 0;
}

}  // namespace
}  // namespace dualarm::cli

int main(int argc, char** argv) {
  try {
    return dualarm::cli::run(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << "dualarm_stop_latency: " << error.what() << '\n';
    return 2;
  }
}

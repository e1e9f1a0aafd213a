#include "search.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using dualarm::detail::BestFirstQueue;
using dualarm::detail::PhaseTimer;
using dualarm::detail::wrapped_index;

TEST_CASE("the best-first queue pops the least priority, equal ones first pushed first",
          "[search]") {
  BestFirstQueue<double, std::string> q;
  q.push(2.0, "c");
  q.push(1.0, "a");
  q.push(2.0, "d");
  q.push(1.0, "b");
  q.push(0.5, "first");
  std::vector<std::string> order;
  while (!q.empty()) order.push_back(q.pop().item);
  CHECK(order == std::vector<std::string>{"first", "a", "b", "c", "d"});
}

TEST_CASE("the best-first queue breaks ties by the caller's number when given", "[search]") {
  BestFirstQueue<long, int> q;
  q.push(3, 9, 1);
  q.push(3, 2, 2);
  q.push(1, 50, 3);
  q.push(3, 5, 4);
  REQUIRE(q.size() == 4);
  CHECK(q.top().item == 3);
  std::vector<int> order;
  while (!q.empty()) order.push_back(q.pop().item);
  CHECK(order == std::vector<int>{3, 2, 4, 1});
}

TEST_CASE("a wrapped index is in [0, n) on both sides of the axis", "[search]") {
  CHECK(wrapped_index(0, 120) == 0);
  CHECK(wrapped_index(119, 120) == 119);
  CHECK(wrapped_index(120, 120) == 0);
  CHECK(wrapped_index(-1, 120) == 119);
  CHECK(wrapped_index(-241L, 120L) == 119L);
  CHECK(wrapped_index(365, 120) == 5);
  CHECK(wrapped_index(239, 120) == 119);
  CHECK(wrapped_index(240, 120) == 0);
  CHECK(wrapped_index(-120, 120) == 0);
  CHECK(wrapped_index(-121, 120) == 119);
  for (int v = -500; v <= 500; ++v) CHECK(wrapped_index(v, 7) == ((v % 7) + 7) % 7);
}

TEST_CASE("a phase timer records its time under its name and polls the context", "[search]") {
  dualarm::PlanContext context(1, 60.0);
  std::vector<std::string> phases;
  context.report_interval_s = 0.0;
  dualarm::PlanContext reporting(1, 60.0, [&](double, std::string_view phase) {
    phases.emplace_back(phase);
    return true;
  });
  reporting.report_interval_s = 0.0;
  PhaseTimer timer(reporting, "grid");
  CHECK(timer.keep_going(0.5));
  dualarm::Plan plan;
  timer.record(plan);
  REQUIRE(plan.stats.count("grid_ms") == 1);
  CHECK(plan.stats["grid_ms"] >= 0.0);
  CHECK(phases == std::vector<std::string>{"grid"});

  context.cancel = [] { return true; };
  PhaseTimer stopped(context, "search");
  CHECK_FALSE(stopped.keep_going(0.1));
  CHECK(context.stop_status() == dualarm::PlanStatus::Cancelled);
}

TEST_CASE("a phase timer records its time under the stat name it is given", "[search]") {
  std::vector<std::string> phases;
  dualarm::PlanContext context(1, 60.0, [&](double, std::string_view phase) {
    phases.emplace_back(phase);
    return true;
  });
  context.report_interval_s = 0.0;
  PhaseTimer timer(context, "bar search", "bar_search");
  CHECK(timer.keep_going(0.5));
  dualarm::Plan plan;
  timer.record(plan);
  CHECK(plan.stats.count("bar_search_ms") == 1);
  CHECK(plan.stats.count("bar search_ms") == 0);
  CHECK(phases == std::vector<std::string>{"bar search"});
}

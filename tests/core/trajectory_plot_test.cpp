// The plot of a trajectory: a panel per joint, its limits dashed, the grip events marked. The
// trajectory is real: Planner 1 on figure 2, timed by time_plan.

#include "trajectory_fixtures.h"

#include "dualarm/trajectory_plot.h"

#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>

#include <string>

namespace dualarm {

using namespace trajectory_test;

TEST_CASE("the plot has one panel per joint, its limits dashed and a line per event time",
          "[trajectory_io]") {
  const Scene& scene = figure2();
  const Trajectory& trajectory = figure2_trajectory();
  const std::string svg = render_trajectory_svg(scene, trajectory);
  CHECK_THAT(svg, StartsWith("<?xml"));
  CHECK_THAT(svg, Contains("</svg>\n"));
  CHECK(count_of(svg, "<g class=\"joint\"") == 4);
  CHECK_THAT(svg, Contains(">left joint 1 (no stop)<"));
  CHECK_THAT(svg, Contains(">right joint 2 (no stop)<"));
  CHECK(count_of(svg, "<polyline class=\"position\"") == 4);
  CHECK(count_of(svg, "<polyline class=\"velocity\"") == 4);
  // figure 2's joints have no stops: only +-max_velocity is dashed
  CHECK(count_of(svg, "data-limit=\"max_velocity\"") == 4);
  CHECK(count_of(svg, "data-limit=\"-max_velocity\"") == 4);
  CHECK(count_of(svg, "data-limit=\"lo\"") == 0);
  const std::size_t times = distinct_event_times(trajectory);
  REQUIRE(times >= 2);
  CHECK(count_of(svg, "<g class=\"event-label\"") == times);
  CHECK(count_of(svg, "<line class=\"event\"") == times * 2 * 4);
  CHECK_THAT(svg, Contains(">grasp: left 0, right 1<"));
  CHECK_THAT(svg, Contains(">release: "));
  CHECK_THAT(svg, Contains(">time (s)<"));
  // the same trajectory draws the same bytes
  CHECK(render_trajectory_svg(scene, trajectory) == svg);
}

TEST_CASE("the plot dashes a limited joint's stops", "[trajectory_io]") {
  // figure 1's arms have stops on all three joints; a hand-made trajectory of two samples suffices
  const Scene scene = parse_scene(read_repo_file("scenes/figure-1.json"));
  const Trajectory trajectory = standing_still(scene);
  const std::string svg = render_trajectory_svg(scene, trajectory);
  CHECK(count_of(svg, "<g class=\"joint\"") == 6);
  CHECK(count_of(svg, "data-limit=\"lo\"") == 6);
  CHECK(count_of(svg, "data-limit=\"hi\"") == 6);
  CHECK_THAT(svg, !Contains("(no stop)"));
  CHECK(count_of(svg, "<g class=\"event-label\"") == 0);
}

}  // namespace dualarm

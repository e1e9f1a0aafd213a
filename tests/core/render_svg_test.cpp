#include "dualarm/render_svg.h"

#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>

#include <regex>
#include <string>
#include <vector>

using namespace dualarm;
using Catch::Matchers::Contains;

namespace {

constexpr const char* kScene = R"({
  "format": "dualarm-scene/1",
  "name": "render & test",
  "workspace": {"min": [0, 0], "max": [10, 8]},
  "arms_layer": "above",
  "obstacles": [
    {"name": "<script>", "polygon": [[7, 5.5], [9, 5.5], [9, 7], [7, 7]]},
    {"polygon": [[1, 6], [2, 6], [2, 7]]}
  ],
  "arms": [
    {"name": "left", "base": [3, 1], "links": [2, 2], "radius": 0.05},
    {"name": "right", "base": [7, 1], "links": [2, 2], "radius": 0.05}
  ],
  "object": {"length": 2, "radius": 0.05},
  "start": {"object": [5, 5, 0], "arms": [[1.2, 0.3], [1.9, -0.3]]},
  "goal": {"object": [5, 3, 0], "arms": [[1.0, 0.5], [2.1, -0.5]]}
})";

Config config(std::vector<double> left, std::vector<double> right, Pose object) {
  Config c;
  c.arms = {std::move(left), std::move(right)};
  c.object = object;
  return c;
}

PlanSegment segment(SegmentKind kind, std::vector<Config> waypoints,
                    std::array<int, 2> pairing = {0, 1}, int arm = -1) {
  PlanSegment s;
  s.kind = kind;
  s.pairing = pairing;
  s.arm = arm;
  s.waypoints = std::move(waypoints);
  return s;
}

// Every kind of event once: grasp, one-arm ungrasp and regrasp, ungrasp and swap, release, goal.
// The motions are made up; only their order and lengths matter to the figure.
Plan event_plan() {
  const Config a = config({1.2, 0.3}, {1.9, -0.3}, {5, 5, 0});
  const Config b = config({1.1, 0.4}, {2.0, -0.4}, {5, 5, 0});
  const Config c = config({1.1, 0.4}, {2.0, -0.4}, {5, 4.5, 0.1});
  const Config d = config({1.1, 0.4}, {2.0, -0.4}, {5, 4, 0.2});
  const Config e = config({1.1, 0.4}, {2.3, -0.2}, {5, 4, 0.2});
  const Config f = config({1.1, 0.4}, {2.0, -0.4}, {5, 4, 0.2});
  const Config g = config({1.0, 0.45}, {2.05, -0.45}, {5, 3.5, 0.1});
  const Config h = config({1.3, 0.2}, {1.8, -0.2}, {5, 3.5, 0.1});
  const Config i = config({1.0, 0.5}, {2.1, -0.5}, {5, 3, 0});
  const Config j = config({1.0, 0.5}, {2.1, -0.5}, {5, 3, 0});
  Plan plan;
  plan.scene = "render & test";
  plan.planner = "hand";
  plan.status = PlanStatus::Solved;
  plan.segments = {
      segment(SegmentKind::TwoArmTransit, {a, b}),
      segment(SegmentKind::Transfer, {b, c, d}, {0, 1}),
      segment(SegmentKind::OneArmTransit, {d, e, f}, {0, 1}, 1),
      segment(SegmentKind::Transfer, {f, g}, {0, 1}),
      segment(SegmentKind::TwoArmTransit, {g, h}),
      segment(SegmentKind::Transfer, {h, i}, {1, 0}),
      segment(SegmentKind::TwoArmTransit, {i, config({1.0, 0.5}, {2.1, -0.6}, {5, 3, 0}), j}),
  };
  return plan;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Without a parser: every tag closes in order, and no stray markup characters are left.
bool balanced(const std::string& svg, std::string* why) {
  std::vector<std::string> open;
  std::size_t i = 0;
  while ((i = svg.find('<', i)) != std::string::npos) {
    const auto end = svg.find('>', i);
    if (end == std::string::npos) return *why = "unterminated tag", false;
    const std::string tag = svg.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty()) return *why = "empty tag", false;
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (tag.find('<') != std::string::npos) return *why = "'<' inside a tag", false;
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return *why = "unexpected </" + tag, false;
      open.pop_back();
      continue;
    }
    if (tag.back() == '/') continue;
    open.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
  }
  if (!open.empty()) return *why = "unclosed <" + open.back() + ">", false;
  // an '&' must start an entity
  for (auto at = svg.find('&'); at != std::string::npos; at = svg.find('&', at + 1)) {
    const auto semi = svg.find(';', at);
    if (semi == std::string::npos || semi - at > 6) return *why = "bare '&'", false;
  }
  return true;
}

std::vector<std::string> panels_of(const std::string& svg) {
  std::vector<std::string> panels;
  const std::string mark = "<g class=\"panel\"";
  for (auto at = svg.find(mark); at != std::string::npos;) {
    const auto next = svg.find(mark, at + 1);
    panels.push_back(svg.substr(at, next == std::string::npos ? std::string::npos : next - at));
    at = next;
  }
  return panels;
}

}  // namespace

TEST_CASE("the scene figure is well formed and shows every body", "[render]") {
  const Scene scene = parse_scene(kScene);
  const std::string svg = render_scene_svg(scene);
  std::string why;
  const bool ok = balanced(svg, &why);
  INFO(why);
  CHECK(ok);
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(count(svg, "class=\"obstacle\"") == 2);
  CHECK(count(svg, "<g class=\"arm\"") == 2);       // start, solid
  CHECK(count(svg, "<g class=\"arm goal\"") == 2);  // goal, dashed
  CHECK(count(svg, "<g class=\"bar") == 2);
  CHECK(count(svg, ">A</text>") == 2);
  CHECK(count(svg, ">B</text>") == 2);
  CHECK_THAT(svg, Contains("stroke-dasharray"));
  CHECK_THAT(svg, Contains(" m</text>"));  // the scale bar
}

TEST_CASE("names are escaped for XML", "[render]") {
  const Scene scene = parse_scene(kScene);
  for (const std::string& svg : {render_scene_svg(scene), render_plan_svg(scene, event_plan())}) {
    CHECK_THAT(svg, Contains("&lt;script&gt;"));
    CHECK(svg.find("<script>") == std::string::npos);
    CHECK_THAT(svg, Contains("render &amp; test"));
    std::string why;
    const bool ok = balanced(svg, &why);
    INFO(why);
    CHECK(ok);
  }
}

TEST_CASE("text that is not valid UTF-8 or holds control characters is cleaned", "[render]") {
  Scene scene = parse_scene(kScene);
  scene.name = std::string("a\x01") + "\xff" + "b\"c";
  const std::string svg = render_scene_svg(scene);
  CHECK_THAT(svg, Contains("a ?b&quot;c"));
  CHECK(svg.find('\x01') == std::string::npos);
  CHECK(svg.find('\xff') == std::string::npos);
}

TEST_CASE("the filmstrip has one panel per event and the asked panels between", "[render]") {
  const Scene scene = parse_scene(kScene);
  const Plan plan = event_plan();
  const std::vector<std::string> events = {
      "start",   "grasp", "arm 'right' ungrasps", "arm 'right' regrasps", "ungrasp", "swap",
      "ungrasp", "goal"};

  SECTION("events only") {
    RenderSettings settings;
    settings.between_events = 0;
    const auto panels = panels_of(render_plan_svg(scene, plan, settings));
    REQUIRE(panels.size() == events.size());
    for (size_t i = 0; i < events.size(); ++i) {
      const std::string label = "(" + std::string(1, static_cast<char>('a' + i)) + ") " + events[i];
      CHECK_THAT(panels[i], Contains(label + "</text>"));
    }
  }
  SECTION("two panels between events, captioned with what happens there") {
    RenderSettings settings;
    settings.between_events = 2;
    const auto panels = panels_of(render_plan_svg(scene, plan, settings));
    REQUIRE(panels.size() == events.size() + 2 * (events.size() - 1));
    CHECK_THAT(panels[0], Contains("(a) start<"));
    CHECK_THAT(panels[1], Contains("(b) two-arm transit<"));
    CHECK_THAT(panels[3], Contains("(d) grasp<"));
    CHECK_THAT(panels[4], Contains("(e) transfer<"));
    CHECK_THAT(panels[7], Contains("(h) one-arm transit of arm 'right'<"));
    CHECK_THAT(panels.back(), Contains("(v) goal<"));
  }
}

TEST_CASE("panels sit in a grid of the asked columns", "[render]") {
  const Scene scene = parse_scene(kScene);
  RenderSettings settings;
  settings.between_events = 0;
  settings.columns = 3;
  const auto panels = panels_of(render_plan_svg(scene, event_plan(), settings));
  REQUIRE(panels.size() == 8);
  // same row: same y; the fourth panel starts the second row at the first one's x
  const auto origin = [](const std::string& panel) {
    const auto at = panel.find("translate(");
    return panel.substr(at, panel.find(')', at) - at);
  };
  const auto x_of = [&](const std::string& p) { return origin(p).substr(0, origin(p).find(',')); };
  const auto y_of = [&](const std::string& p) { return origin(p).substr(origin(p).find(',')); };
  CHECK(y_of(panels[0]) == y_of(panels[2]));
  CHECK(y_of(panels[0]) != y_of(panels[3]));
  CHECK(x_of(panels[0]) == x_of(panels[3]));
  CHECK(x_of(panels[1]) != x_of(panels[0]));
}

TEST_CASE("the bar's trace grows from none at the start to the whole path at the goal",
          "[render]") {
  const Scene scene = parse_scene(kScene);
  RenderSettings settings;
  settings.between_events = 1;
  const auto panels = panels_of(render_plan_svg(scene, event_plan(), settings));
  std::vector<std::size_t> lines;
  for (const std::string& panel : panels) {
    const auto from = panel.find("<g class=\"trace\"");
    REQUIRE(from != std::string::npos);
    const auto to = panel.find("</g>", from);
    lines.push_back(count(panel.substr(from, to - from), "<line"));
  }
  CHECK(lines.front() == 0);
  CHECK(lines.back() > 10);
  for (size_t i = 1; i < lines.size(); ++i) CHECK(lines[i] >= lines[i - 1]);
}

TEST_CASE("events at the same place of the path share a panel", "[render]") {
  const Scene scene = parse_scene(kScene);
  Plan plan = event_plan();
  plan.segments.erase(plan.segments.begin());  // start with the transfer: start is also grasp
  RenderSettings settings;
  settings.between_events = 0;
  const auto panels = panels_of(render_plan_svg(scene, plan, settings));
  REQUIRE(panels.size() == 7);
  CHECK_THAT(panels[0], Contains("(a) start, grasp<"));
}

TEST_CASE("a plan that is not solved shows the scene and the planner's status", "[render]") {
  const Scene scene = parse_scene(kScene);
  Plan plan;
  plan.status = PlanStatus::Timeout;
  plan.message = "stopped after 10 s <near the block>";
  const std::string svg = render_plan_svg(scene, plan);
  std::string why;
  const bool ok = balanced(svg, &why);
  INFO(why);
  CHECK(ok);
  CHECK(panels_of(svg).empty());
  CHECK_THAT(svg, Contains("plan timeout: stopped after 10 s &lt;near the block&gt;"));
  CHECK(count(svg, "<g class=\"arm goal\"") == 2);
}

TEST_CASE("a solved plan without waypoints is drawn as its scene", "[render]") {
  const Scene scene = parse_scene(kScene);
  Plan plan;
  plan.status = PlanStatus::Solved;
  const std::string svg = render_plan_svg(scene, plan);
  CHECK(panels_of(svg).empty());
  CHECK_THAT(svg, Contains("plan solved but has no waypoints"));
}

TEST_CASE("the same input gives the same bytes, with fixed number formatting", "[render]") {
  const Scene scene = parse_scene(kScene);
  const std::string once = render_plan_svg(scene, event_plan());
  CHECK(once == render_plan_svg(scene, event_plan()));
  CHECK_FALSE(std::regex_search(once, std::regex("[0-9][eE][-+]?[0-9]")));
  CHECK_FALSE(std::regex_search(once, std::regex("(^|[^a-z])-?(nan|inf)([^a-z]|$)")));
  CHECK(once.find(".000") == std::string::npos);  // at most 2 decimals
}

TEST_CASE("labels go past (z) to (aa)", "[render]") {
  const Scene scene = parse_scene(kScene);
  RenderSettings settings;
  settings.between_events = 4;  // 8 events + 7 * 4 = 36 panels
  const auto panels = panels_of(render_plan_svg(scene, event_plan(), settings));
  REQUIRE(panels.size() == 36);
  CHECK_THAT(panels[25], Contains(">(z) "));
  CHECK_THAT(panels[26], Contains(">(aa) "));
  CHECK_THAT(panels[35], Contains(">(aj) goal<"));
}

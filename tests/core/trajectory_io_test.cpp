// The controller formats of a timed plan: the JSON shaped like ROS JointTrajectory, the CSV that
// agrees with it sample for sample, and the api's door with its refusals. The trajectories are
// real: Planner 1 on figure 2, timed by time_plan.

#include "trajectory_fixtures.h"

#include "dualarm/trajectory_io.h"

#include "dualarm/api.h"
#include "dualarm/plan_io.h"
#include "dualarm/scene_io.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

namespace dualarm {

using namespace trajectory_test;

TEST_CASE("the JSON trajectory is shaped like a ROS JointTrajectory, on one clock",
          "[trajectory_io]") {
  const Scene& scene = figure2();
  const Trajectory& trajectory = figure2_trajectory();
  REQUIRE(trajectory.samples.size() > 10);
  const json doc = json::parse(write_trajectory_json(scene, trajectory, std::nullopt, 2));

  CHECK(doc.at("format") == "dualarm-trajectory/1");
  CHECK(doc.at("scene") == "figure-2");
  CHECK(doc.at("rate_hz").get<double>() == trajectory.rate_hz);
  CHECK(doc.at("duration").get<double>() == trajectory.duration);
  const std::vector<std::string> names = doc.at("joint_names");
  CHECK(names ==
        std::vector<std::string>{"left_joint1", "left_joint2", "right_joint1", "right_joint2"});
  CHECK(doc.at("arms")[1].at("first_joint") == 2);
  CHECK(doc.at("arms")[1].at("joints") == 2);

  const json& points = doc.at("points");
  REQUIRE(points.size() == trajectory.samples.size());
  CHECK(doc.at("object_poses").size() == points.size());
  CHECK(doc.at("grips").size() == points.size());
  double before = -1.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const json& p = points[k];
    INFO("point " << k);
    CHECK(p.size() == 4);
    REQUIRE(p.at("positions").size() == 4);
    REQUIRE(p.at("velocities").size() == 4);
    REQUIRE(p.at("accelerations").size() == 4);
    const json& t = p.at("time_from_start");
    REQUIRE(t.at("sec").is_number_integer());
    REQUIRE(t.at("nanosec").is_number_integer());
    CHECK(t.at("nanosec").get<std::int64_t>() >= 0);
    CHECK(t.at("nanosec").get<std::int64_t>() < 1'000'000'000);
    const double time = seconds(t);
    CHECK(time > before);  // strictly increasing
    before = time;
    CHECK_THAT(time, Catch::Matchers::WithinAbs(static_cast<double>(k) / trajectory.rate_hz, 1e-9));
    CHECK_THAT(time, Catch::Matchers::WithinAbs(trajectory.samples[k].time, 1e-9));
    const TrajectorySample& s = trajectory.samples[k];
    CHECK(p.at("positions")[2].get<double>() == s.config.arms[1][0]);
    CHECK(p.at("velocities")[1].get<double>() == s.velocity[0][1]);
    CHECK(p.at("accelerations")[3].get<double>() == s.acceleration[1][1]);
    CHECK(doc.at("object_poses")[k][2].get<double>() == s.config.object.theta);
    CHECK(doc.at("grips")[k][0].get<bool>() == s.holding[0]);
  }
  CHECK_THAT(seconds(points.back().at("time_from_start")),
             Catch::Matchers::WithinAbs(trajectory.duration, 1e-9));

  // figure 2's two regrasps: grasps and releases of both arms, each at a sample's time
  const json& events = doc.at("events");
  REQUIRE(events.size() == trajectory.events.size());
  REQUIRE(events.size() >= 6);
  std::set<std::string> types;
  for (const json& e : events) {
    types.insert(e.at("type").get<std::string>());
    const auto k = e.at("sample").get<std::size_t>();
    REQUIRE(k < points.size());
    CHECK(e.at("time_from_start") == points[k].at("time_from_start"));
    CHECK_THAT(e.at("time").get<double>(),
               Catch::Matchers::WithinAbs(seconds(points[k].at("time_from_start")), 1e-9));
    const int arm = e.at("arm");
    CHECK(e.at("arm_name") == scene.arms[static_cast<std::size_t>(arm)].name);
    CHECK((e.at("grasp_point") == 0 || e.at("grasp_point") == 1));
  }
  CHECK(types == std::set<std::string>{"grasp", "release"});

  // the plan's segment boundaries, in order, covering the points
  const json& segments = doc.at("segments");
  REQUIRE(segments.size() == figure2_plan().segments.size());
  CHECK(segments.front().at("first_point") == 0);
  CHECK(segments.back().at("last_point") == points.size() - 1);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const json& seg = segments[s];
    INFO("segment " << s);
    CHECK(seg.at("index") == s);
    CHECK(seg.at("kind") == to_string(figure2_plan().segments[s].kind));
    CHECK(seg.at("first_point").get<long>() <= seg.at("last_point").get<long>());
    CHECK(seg.at("start_time").get<double>() <= seg.at("end_time").get<double>());
    CHECK(seg.at("time_scale").get<double>() >= 1.0);
    CHECK(seg.at("pairing").is_null() == (seg.at("kind") == "two_arm_transit"));
    CHECK(seg.at("arm").is_null() == (seg.at("kind") != "one_arm_transit"));
    if (s > 0) CHECK(seg.at("first_point") >= segments[s - 1].at("last_point"));
  }
  // trajectory_to_json is the same document
  CHECK(trajectory_to_json(scene, trajectory, std::nullopt) == doc);
}

TEST_CASE("a mapping gives the real arms' full vectors, with signs, offsets and held joints",
          "[trajectory_io]") {
  const Scene& scene = figure2();
  const Trajectory& trajectory = figure2_trajectory();
  const TrajectoryMapping mapping = parse_mapping(kMapping, scene);
  const json doc = json::parse(write_trajectory_json(scene, trajectory, mapping, -1));
  REQUIRE(doc.at("joint_names").size() == 8);
  CHECK(doc.at("joint_names")[5] == "scara_r_shoulder");
  CHECK(doc.at("arms")[0].at("name") == "scara_l");
  CHECK(doc.at("arms")[0].at("arm") == "left");
  const json& points = doc.at("points");
  REQUIRE(points.size() == trajectory.samples.size());
  bool moved = false;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const TrajectorySample& s = trajectory.samples[k];
    const json& q = points[k].at("positions");
    const json& v = points[k].at("velocities");
    const json& a = points[k].at("accelerations");
    INFO("point " << k);
    REQUIRE(q.size() == 8);
    // left (scara_l): lift held 0.2, shoulder = q0 + 1.5, elbow = -q1, wrist held 0.7
    CHECK(q[0].get<double>() == 0.2);
    CHECK(q[1].get<double>() == s.config.arms[0][0] + 1.5);
    CHECK(q[2].get<double>() == -s.config.arms[0][1]);
    CHECK(q[3].get<double>() == 0.7);
    CHECK(v[1].get<double>() == s.velocity[0][0]);
    CHECK(v[2].get<double>() == -s.velocity[0][1]);
    CHECK(a[2].get<double>() == -s.acceleration[0][1]);
    // right (scara_r): lift 0.1, shoulder = -q0 + 0.5, elbow = q1 - 0.25, wrist -0.3
    CHECK(q[4].get<double>() == 0.1);
    CHECK(q[5].get<double>() == -s.config.arms[1][0] + 0.5);
    CHECK(q[6].get<double>() == s.config.arms[1][1] - 0.25);
    CHECK(q[7].get<double>() == -0.3);
    CHECK(v[5].get<double>() == -s.velocity[1][0]);
    CHECK(a[5].get<double>() == -s.acceleration[1][0]);
    // held joints stand still
    for (const std::size_t held : {0u, 3u, 4u, 7u}) {
      CHECK(v[held].get<double>() == 0.0);
      CHECK(a[held].get<double>() == 0.0);
    }
    moved = moved || s.velocity[0][1] != 0.0;
  }
  CHECK(moved);  // the signs were applied to something
}

TEST_CASE("the CSV and the JSON agree sample for sample, with and without a mapping",
          "[trajectory_io]") {
  const Scene& scene = figure2();
  const Trajectory& trajectory = figure2_trajectory();
  const bool mapped = GENERATE(false, true);
  std::optional<TrajectoryMapping> mapping;
  if (mapped) mapping = parse_mapping(kMapping, scene);
  INFO("mapping: " << mapped);
  const json doc = json::parse(write_trajectory_json(scene, trajectory, mapping, 2));
  const std::string csv = write_trajectory_csv(scene, trajectory, mapping);
  REQUIRE(!csv.empty());
  CHECK(csv.back() == '\n');
  const std::vector<std::string> rows = lines_of(csv);
  REQUIRE(rows.size() == doc.at("points").size() + 1);

  std::vector<std::string> header = {"time"};
  for (const json& name : doc.at("joint_names")) header.push_back(name.get<std::string>());
  header.push_back(mapped ? "scara_l_grip" : "left_grip");
  header.push_back(mapped ? "scara_r_grip" : "right_grip");
  CHECK(split(rows[0], ',') == header);

  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    const std::vector<std::string> fields = split(rows[k + 1], ',');
    const json& point = doc.at("points")[k];
    INFO("row " << k + 1 << ": " << rows[k + 1]);
    REQUIRE(fields.size() == header.size());
    CHECK_THAT(std::strtod(fields[0].c_str(), nullptr),
               Catch::Matchers::WithinAbs(seconds(point.at("time_from_start")), 1e-9));
    const json& q = point.at("positions");
    for (std::size_t j = 0; j < q.size(); ++j) {
      // %.17g and the JSON writer's shortest form both read back to the same double
      CHECK(std::strtod(fields[j + 1].c_str(), nullptr) == q[j].get<double>());
    }
    CHECK(fields[q.size() + 1] == (doc.at("grips")[k][0].get<bool>() ? "1" : "0"));
    CHECK(fields[q.size() + 2] == (doc.at("grips")[k][1].get<bool>() ? "1" : "0"));
  }
}

TEST_CASE("names with commas, quotes and markup are quoted in the CSV and escaped in the plot",
          "[trajectory_io]") {
  const std::string text =
      replaced(read_repo_file("scenes/figure-1.json"), R"("name": "left")", R"("name": "l,\"<&>")");
  const Scene scene = parse_scene(text);
  const Trajectory trajectory = standing_still(scene);
  const std::string csv = write_trajectory_csv(scene, trajectory, std::nullopt);
  CHECK_THAT(
      csv, StartsWith(R"(time,"l,""<&>_joint1","l,""<&>_joint2","l,""<&>_joint3",right_joint1,)"));
  CHECK_THAT(csv, Contains(R"(,"l,""<&>_grip",right_grip)"));
  CHECK(lines_of(csv).size() == 3);
  const std::string svg = render_trajectory_svg(scene, trajectory);
  CHECK_THAT(svg, Contains(">l,&quot;&lt;&amp;&gt; joint 1<"));
  CHECK_THAT(svg, !Contains("<&>"));
  const json doc = json::parse(write_trajectory_json(scene, trajectory, std::nullopt, 2));
  CHECK(doc.at("joint_names")[0] == "l,\"<&>_joint1");
}

TEST_CASE("export_trajectory writes what the format writers write", "[trajectory_io]") {
  const std::string plan = write_plan(figure2_plan());
  const Trajectory& trajectory = figure2_trajectory();
  CHECK(api::export_trajectory(figure2_text(), plan, "") ==
        write_trajectory_json(figure2(), trajectory, std::nullopt, 2) + "\n");
  CHECK(api::export_trajectory(figure2_text(), plan, R"({"format": "csv"})") ==
        write_trajectory_csv(figure2(), trajectory, std::nullopt));
  const std::string options = std::string(R"({"format": "csv", "mapping": )") + kMapping + "}";
  CHECK(api::export_trajectory(figure2_text(), plan, options) ==
        write_trajectory_csv(figure2(), trajectory, parse_mapping(kMapping, figure2())));
  CHECK(api::trajectory_svg(figure2_text(), plan, "") ==
        render_trajectory_svg(figure2(), trajectory));
  // another rate: another clock
  const json doc = json::parse(api::export_trajectory(figure2_text(), plan, R"({"rate_hz": 50})"));
  CHECK(doc.at("rate_hz") == 50.0);
  CHECK(doc.at("points")[1].at("time_from_start").at("nanosec") == 20'000'000);
}

TEST_CASE("export_trajectory refuses what cannot be timed, naming the document and the rule",
          "[trajectory_io]") {
  const std::string basic = read_repo_file("tests/data/scenes/check-basic.json");
  struct Case {
    std::string plan_file;
    std::string options;
    std::string message;
  };
  const Case c = GENERATE(values<Case>({
      {"collision-with-block", "",
       "plan: rejected by the path checker at segment 4, waypoint 1 (t="},
      {"collision-with-block", "", ": collision: "},
      {"closure-off-at-waypoint", "", ": closure: "},
      {"status-failed", "", "plan.status: must be solved to be timed (got failed"},
      {"basic-valid", R"({"speed": 2})", "options.speed: unknown key"},
      {"basic-valid", R"({"rate_hz": 0})", "options.rate_hz: must be from 1 to 10000 (got 0)"},
      {"basic-valid", R"({"format": "xml"})", "options.format: must be \"json\" or \"csv\""},
      {"basic-valid", R"({"limit_fraction": 0})", "options.limit_fraction: must be > 0"},
      {"basic-valid", R"({"blend_deviation": -1})", "options.blend_deviation: must be from 0"},
      {"basic-valid", R"({"mapping": []})", "options.mapping: must be an object"},
      {"basic-valid", R"({"mapping": {"format": "dualarm-mapping/1", "arms": []}})",
       "mapping.arms: must have exactly 2"},
      {"basic-valid", "{", "options: "},
  }));
  const std::string plan = read_repo_file("tests/data/plans/" + c.plan_file + ".json");
  INFO(c.plan_file << " " << c.options);
  CHECK_THROWS_AS(api::export_trajectory(basic, plan, c.options), InputError);
  CHECK_THROWS_WITH(api::export_trajectory(basic, plan, c.options), Contains(c.message));
  CHECK_THROWS_WITH(api::trajectory_svg(basic, plan, c.options), Contains(c.message));
}

TEST_CASE("export_trajectory reports the scene's, the plan's and the options' issues together",
          "[trajectory_io]") {
  const std::string bad_scene = replaced(figure2_text(), "\"links\": [", "\"links\": [-1, ");
  try {
    api::export_trajectory(bad_scene, "{}", R"({"rate_hz": -5})");
    FAIL("accepted");
  } catch (const InputError& error) {
    CHECK_THAT(error.what(), Contains("options.rate_hz: "));
    CHECK_THAT(error.what(), Contains("scene.arms[0].links"));
  }
  const std::string basic = read_repo_file("tests/data/scenes/check-basic.json");
  CHECK_THROWS_WITH(api::export_trajectory(basic, R"({"format": "dualarm-plan/1"})", ""),
                    StartsWith("plan"));
  CHECK_THROWS_WITH(api::export_trajectory(basic, "", ""), StartsWith("plan"));
}

}  // namespace dualarm

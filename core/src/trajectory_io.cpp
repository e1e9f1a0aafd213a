#include "dualarm/trajectory_io.h"

#include "json_util.h"
#include "trajectory_columns.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <utility>

namespace dualarm {
namespace {

using columns::kind_text;
using columns::output_arm_name;
using columns::sample_vectors;
using json_util::OrderedJson;

constexpr std::string_view kTrajectoryFormat = "dualarm-trajectory/1";
constexpr double kNanosPerSecond = 1e9;

// Whole nanoseconds of sample k at `rate_hz`: one rounding of k * 1e9 / rate, exact in doubles up
// to 2^53 ns (104 days), so that sec and nanosec come from the index and the rate alone.
std::int64_t sample_nanos(std::int64_t k, double rate_hz) {
  return std::llround(static_cast<double>(k) * kNanosPerSecond / rate_hz);
}

OrderedJson time_json(std::int64_t nanos) {
  const std::int64_t per_second = 1'000'000'000;
  return {{"sec", nanos / per_second}, {"nanosec", nanos % per_second}};
}

OrderedJson trajectory_document(const Scene& scene, const Trajectory& trajectory,
                                const std::optional<TrajectoryMapping>& mapping) {
  OrderedJson doc;
  doc["format"] = kTrajectoryFormat;
  doc["scene"] = trajectory.scene;
  doc["rate_hz"] = trajectory.rate_hz;
  doc["duration"] = trajectory.duration;
  doc["joint_names"] = trajectory_joint_names(scene, mapping);
  // where each arm's joints are in the vectors, and the name of the arm that carries them
  OrderedJson arms = OrderedJson::array();
  std::size_t first = 0;
  for (std::size_t arm = 0; arm < 2; ++arm) {
    const std::size_t count = columns::arm_joint_names(scene, mapping, arm).size();
    arms.push_back({{"arm", scene.arms[arm].name},
                    {"name", output_arm_name(scene, mapping, arm)},
                    {"first_joint", first},
                    {"joints", count}});
    first += count;
  }
  doc["arms"] = std::move(arms);

  OrderedJson points = OrderedJson::array();
  OrderedJson poses = OrderedJson::array();
  OrderedJson grips = OrderedJson::array();
  for (std::size_t k = 0; k < trajectory.samples.size(); ++k) {
    const TrajectorySample& sample = trajectory.samples[k];
    columns::JointVectors v = sample_vectors(sample, mapping);
    OrderedJson point;
    point["positions"] = std::move(v.positions);
    point["velocities"] = std::move(v.velocities);
    point["accelerations"] = std::move(v.accelerations);
    point["time_from_start"] =
        time_json(sample_nanos(static_cast<std::int64_t>(k), trajectory.rate_hz));
    points.push_back(std::move(point));
    const Pose& p = sample.config.object;
    poses.push_back({p.x, p.y, p.theta});
    grips.push_back({sample.holding[0], sample.holding[1]});
  }
  doc["points"] = std::move(points);
  doc["object_poses"] = std::move(poses);
  doc["grips"] = std::move(grips);

  OrderedJson events = OrderedJson::array();
  for (const TrajectoryEvent& e : trajectory.events) {
    OrderedJson event;
    event["time"] = e.time;
    event["time_from_start"] = time_json(sample_nanos(e.sample, trajectory.rate_hz));
    event["sample"] = e.sample;
    event["arm"] = e.arm;
    event["arm_name"] = scene.arms[static_cast<std::size_t>(e.arm & 1)].name;
    event["type"] = kind_text(e.kind);
    event["grasp_point"] = e.grasp_point;
    events.push_back(std::move(event));
  }
  doc["events"] = std::move(events);

  OrderedJson segments = OrderedJson::array();
  for (std::size_t s = 0; s < trajectory.segments.size(); ++s) {
    const TrajectorySegment& seg = trajectory.segments[s];
    OrderedJson segment;
    segment["index"] = s;
    segment["kind"] = to_string(seg.kind);
    segment["pairing"] = seg.kind == SegmentKind::TwoArmTransit
                             ? OrderedJson(nullptr)
                             : OrderedJson({seg.pairing[0], seg.pairing[1]});
    segment["arm"] =
        seg.kind == SegmentKind::OneArmTransit ? OrderedJson(seg.arm) : OrderedJson(nullptr);
    segment["start_time"] = seg.start_time;
    segment["end_time"] = seg.end_time;
    segment["first_point"] = seg.first_sample;
    segment["last_point"] = seg.last_sample;
    segment["time_scale"] = seg.time_scale;
    segment["blend_deviation"] = seg.blend_deviation;
    segments.push_back(std::move(segment));
  }
  doc["segments"] = std::move(segments);
  return doc;
}

// ---- CSV ----

// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

void append_number(std::string& out, double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  out += text;
}

}  // namespace

nlohmann::json trajectory_to_json(const Scene& scene, const Trajectory& trajectory,
                                  const std::optional<TrajectoryMapping>& mapping) {
  // the ordered document's text read back: the same values, in nlohmann::json's key order
  const std::string text =
      json_util::dump_pretty(trajectory_document(scene, trajectory, mapping), -1);
  return nlohmann::json::parse(text);
}

std::string write_trajectory_json(const Scene& scene, const Trajectory& trajectory,
                                  const std::optional<TrajectoryMapping>& mapping, int indent) {
  const OrderedJson doc = trajectory_document(scene, trajectory, mapping);
  if (indent < 0) return json_util::dump_pretty(doc, -1);
  // one key per line, and one entry per line in the long lists: a point, a pose, an event
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  std::string out = "{";
  bool first = true;
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    out += first ? "\n" : ",\n";
    first = false;
    out += pad + json_util::dump_scalar(OrderedJson(it.key())) + ": ";
    const OrderedJson& value = it.value();
    if (!value.is_array() || value.empty() || !value.front().is_structured()) {
      out += json_util::dump_inline(value);
      continue;
    }
    out += "[";
    for (std::size_t k = 0; k < value.size(); ++k) {
      out += k == 0 ? "\n" : ",\n";
      out += pad + pad;
      out += json_util::dump_inline(value[k]);
    }
    out += "\n" + pad + "]";
  }
  out += "\n}";
  return out;
}

std::string write_trajectory_csv(const Scene& scene, const Trajectory& trajectory,
                                 const std::optional<TrajectoryMapping>& mapping) {
  std::string out = "time";
  for (const std::string& name : trajectory_joint_names(scene, mapping)) {
    out += ',';
    out += csv_field(name);
  }
  for (std::size_t arm = 0; arm < 2; ++arm) {
    out += ',';
    out += csv_field(columns::grip_column(scene, mapping, arm));
  }
  out += '\n';
  for (const TrajectorySample& sample : trajectory.samples) {
    append_number(out, sample.time);
    for (const double q : sample_vectors(sample, mapping).positions) {
      out += ',';
      append_number(out, q);
    }
    out += sample.holding[0] ? ",1" : ",0";
    out += sample.holding[1] ? ",1" : ",0";
    out += '\n';
  }
  return out;
}

}  // namespace dualarm

#include "dualarm/trajectory_io.h"

#include "json_util.h"
#include "svg_text.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <utility>

namespace dualarm {
namespace {

using json_util::add_error;
using json_util::Issues;
using json_util::Json;
using json_util::OrderedJson;

constexpr std::string_view kMappingFormat = "dualarm-mapping/1";
constexpr std::string_view kTrajectoryFormat = "dualarm-trajectory/1";
constexpr std::size_t kMaxNameChars = 100;  // as the scene's names
constexpr std::size_t kMaxRealJoints = 32;  // more than any lab arm has
constexpr double kNanosPerSecond = 1e9;

// ---- the mapping ----

// Every path of a mapping document starts with "mapping", whatever document carried it.
InputError in_mapping(std::vector<InputIssue> issues) {
  for (InputIssue& issue : issues) {
    const bool index = !issue.path.empty() && issue.path.front() == '[';
    issue.path = "mapping" + std::string(issue.path.empty() || index ? "" : ".") + issue.path;
  }
  return InputError(std::move(issues));
}

// The joints of one real arm, read into `out`; false when something was wrong.
bool read_arm_mapping(const Json& value, const std::string& path, const Scene& scene,
                      Issues& issues, int& scene_arm, ArmMapping& out) {
  if (!json_util::expect_object(value, path, issues)) return false;
  const std::size_t errors_before = issues.errors.size();
  json_util::refuse_unknown_keys(value, path, {"arm", "name", "joints", "map", "hold"}, "keys",
                                 issues);

  scene_arm = -1;
  if (const Json* arm = json_util::required_member(value, "arm", path, issues)) {
    const std::string arm_path = path + ".arm";
    if (const auto name = json_util::read_string(*arm, arm_path, issues, 1, kMaxNameChars)) {
      for (int i = 0; i < 2; ++i) {
        if (scene_arm < 0 && scene.arms[static_cast<std::size_t>(i)].name == *name) scene_arm = i;
      }
      if (scene_arm < 0) {
        add_error(issues, arm_path,
                  "names no arm of the scene (its arms are " +
                      json_util::quote(scene.arms[0].name) + " and " +
                      json_util::quote(scene.arms[1].name) + "; got " + json_util::quote(*name) +
                      ")");
      }
    }
  }
  if (const Json* name = json_util::required_member(value, "name", path, issues)) {
    if (auto text = json_util::read_string(*name, path + ".name", issues, 1, kMaxNameChars)) {
      out.name = std::move(*text);
    }
  }

  // the real arm's joints, in the controller's order, each named once
  bool joints_ok = false;
  if (const Json* joints = json_util::required_member(value, "joints", path, issues)) {
    const std::string joints_path = path + ".joints";
    const Json::array_t* list =
        json_util::read_array(*joints, joints_path, issues, 1, kMaxRealJoints, "joint names");
    if (list != nullptr) {
      joints_ok = true;
      for (std::size_t k = 0; k < list->size(); ++k) {
        const std::string joint_path = json_util::index_path(joints_path, k);
        auto name = json_util::read_string((*list)[k], joint_path, issues, 1, kMaxNameChars);
        if (!name) {
          joints_ok = false;
          continue;
        }
        if (std::find(out.joints.begin(), out.joints.end(), *name) != out.joints.end()) {
          add_error(issues, joint_path, "names joint " + json_util::quote(*name) + " twice");
          joints_ok = false;
        }
        out.joints.push_back(std::move(*name));
      }
    }
  }
  const auto is_joint = [&](const std::string& name) {
    return std::find(out.joints.begin(), out.joints.end(), name) != out.joints.end();
  };
  const int planar_joints =
      scene_arm >= 0 ? scene.arms[static_cast<std::size_t>(scene_arm)].joints() : kMaxLinks;

  // one entry per planar joint: real = sign * planar + offset
  std::set<std::string> driven;
  if (const Json* map = json_util::required_member(value, "map", path, issues)) {
    const std::string map_path = path + ".map";
    const Json::array_t* list = json_util::read_array(
        *map, map_path, issues, 1, static_cast<std::size_t>(kMaxLinks), "entries");
    if (list != nullptr) {
      std::vector<bool> seen(static_cast<std::size_t>(kMaxLinks), false);
      for (std::size_t k = 0; k < list->size(); ++k) {
        const Json& entry = (*list)[k];
        const std::string entry_path = json_util::index_path(map_path, k);
        if (!json_util::expect_object(entry, entry_path, issues)) continue;
        json_util::refuse_unknown_keys(entry, entry_path, {"planar", "joint", "sign", "offset"},
                                       "keys", issues);
        JointMapping m;
        if (const Json* planar = json_util::required_member(entry, "planar", entry_path, issues)) {
          const auto p = json_util::read_integer(*planar, entry_path + ".planar", issues, 0,
                                                 planar_joints - 1);
          if (p) {
            m.planar = static_cast<int>(*p);
            if (seen[static_cast<std::size_t>(*p)]) {
              add_error(issues, entry_path + ".planar",
                        "planar joint " + std::to_string(*p) + " is mapped twice");
            }
            seen[static_cast<std::size_t>(*p)] = true;
          }
        }
        if (const Json* joint = json_util::required_member(entry, "joint", entry_path, issues)) {
          const std::string joint_path = entry_path + ".joint";
          if (auto name = json_util::read_string(*joint, joint_path, issues, 1, kMaxNameChars)) {
            if (joints_ok && !is_joint(*name)) {
              add_error(issues, joint_path,
                        "names no joint of " + json_util::quote(out.name) + " (got " +
                            json_util::quote(*name) + ")");
            } else if (!driven.insert(*name).second) {
              add_error(issues, joint_path,
                        "joint " + json_util::quote(*name) + " is driven twice");
            }
            m.joint = std::move(*name);
          }
        }
        if (const Json* sign = json_util::required_member(entry, "sign", entry_path, issues)) {
          const std::string sign_path = entry_path + ".sign";
          if (const auto s = json_util::read_number(*sign, sign_path, issues)) {
            if (*s == 1.0 || *s == -1.0) {
              m.sign = *s;
            } else {
              add_error(issues, sign_path,
                        "must be 1 or -1 (got " + json_util::format_value(*sign) + ")");
            }
          }
        }
        if (const Json* offset = json_util::optional_member(entry, "offset")) {
          if (const auto x = json_util::read_number(*offset, entry_path + ".offset", issues)) {
            m.offset = *x;
          }
        }
        out.mapped.push_back(std::move(m));
      }
      if (scene_arm >= 0) {
        for (int p = 0; p < planar_joints; ++p) {
          if (!seen[static_cast<std::size_t>(p)]) {
            add_error(issues, map_path,
                      "planar joint " + std::to_string(p) + " of arm " +
                          json_util::quote(scene.arms[static_cast<std::size_t>(scene_arm)].name) +
                          " is not mapped (every one of its " + std::to_string(planar_joints) +
                          " joints must be)");
          }
        }
      }
    }
  }

  // the other joints, at fixed values
  std::vector<std::pair<std::string, double>> held;
  if (const Json* hold = json_util::optional_member(value, "hold")) {
    const std::string hold_path = path + ".hold";
    if (json_util::expect_object(*hold, hold_path, issues)) {
      for (auto it = hold->begin(); it != hold->end(); ++it) {
        const std::string joint_path = json_util::key_path(hold_path, it.key());
        const auto x = json_util::read_number(it.value(), joint_path, issues);
        if (joints_ok && !is_joint(it.key())) {
          add_error(issues, joint_path,
                    "names no joint of " + json_util::quote(out.name) +
                        " (its joints are listed "
                        "in joints)");
        } else if (driven.count(it.key()) > 0) {
          add_error(issues, joint_path,
                    "joint " + json_util::quote(it.key()) + " is both driven by map and held");
        }
        if (x) held.emplace_back(it.key(), *x);
      }
    }
  }
  // every real joint driven or held, held ones kept in the controller's order
  if (joints_ok) {
    for (const std::string& joint : out.joints) {
      const auto h = std::find_if(held.begin(), held.end(),
                                  [&](const auto& entry) { return entry.first == joint; });
      if (h != held.end()) {
        out.held.push_back(*h);
      } else if (driven.count(joint) == 0) {
        add_error(issues, path + ".joints",
                  "joint " + json_util::quote(joint) + " is neither driven by map nor held");
      }
    }
  }
  return issues.errors.size() == errors_before;
}

// The name of each arm as the export calls it: the real arm's, or the scene's without a mapping.
// A scene arm's name in the export's columns: its name, with its number (1 or 2) after it when
// both arms have the same name.
std::string scene_arm_label(const Scene& scene, std::size_t arm) {
  const bool same = scene.arms[0].name == scene.arms[1].name;
  return same ? scene.arms[arm].name + std::to_string(arm + 1) : scene.arms[arm].name;
}

std::string output_arm_name(const Scene& scene, const std::optional<TrajectoryMapping>& mapping,
                            std::size_t arm) {
  return mapping ? mapping->arms[arm].name : scene_arm_label(scene, arm);
}

// Two real arms with a joint name in common: every name is then prefixed with its arm's.
bool prefixed(const TrajectoryMapping& mapping) {
  for (const std::string& a : mapping.arms[0].joints) {
    for (const std::string& b : mapping.arms[1].joints) {
      if (a == b) return true;
    }
  }
  return false;
}

std::vector<std::string> arm_joint_names(const Scene& scene,
                                         const std::optional<TrajectoryMapping>& mapping,
                                         std::size_t arm) {
  std::vector<std::string> names;
  if (!mapping) {
    for (int k = 1; k <= scene.arms[arm].joints(); ++k) {
      names.push_back(scene_arm_label(scene, arm) + "_joint" + std::to_string(k));
    }
    return names;
  }
  const bool prefix = prefixed(*mapping);
  for (const std::string& joint : mapping->arms[arm].joints) {
    names.push_back(prefix ? mapping->arms[arm].name + "_" + joint : joint);
  }
  return names;
}

std::string grip_column(const Scene& scene, const std::optional<TrajectoryMapping>& mapping,
                        std::size_t arm) {
  return output_arm_name(scene, mapping, arm) + "_grip";
}

// ---- the vectors of one sample ----

struct JointVectors {
  std::vector<double> positions;
  std::vector<double> velocities;
  std::vector<double> accelerations;
};

double entry_or_zero(const std::vector<double>& values, std::size_t k) {
  return k < values.size() ? values[k] : 0.0;
}

// Both arms' joints in the export's order: the planar ones, or each real arm's full vector.
JointVectors sample_vectors(const TrajectorySample& sample,
                            const std::optional<TrajectoryMapping>& mapping) {
  JointVectors out;
  for (std::size_t arm = 0; arm < 2; ++arm) {
    const std::vector<double>& q = sample.config.arms[arm];
    const std::vector<double>& v = sample.velocity[arm];
    const std::vector<double>& a = sample.acceleration[arm];
    if (!mapping) {
      for (std::size_t k = 0; k < q.size(); ++k) {
        out.positions.push_back(q[k]);
        out.velocities.push_back(entry_or_zero(v, k));
        out.accelerations.push_back(entry_or_zero(a, k));
      }
      continue;
    }
    const ArmMapping& m = mapping->arms[arm];
    for (const std::string& joint : m.joints) {
      const auto driven = std::find_if(m.mapped.begin(), m.mapped.end(),
                                       [&](const JointMapping& j) { return j.joint == joint; });
      if (driven != m.mapped.end()) {
        const auto p = static_cast<std::size_t>(driven->planar);
        out.positions.push_back(driven->sign * entry_or_zero(q, p) + driven->offset);
        out.velocities.push_back(driven->sign * entry_or_zero(v, p));
        out.accelerations.push_back(driven->sign * entry_or_zero(a, p));
        continue;
      }
      const auto held = std::find_if(m.held.begin(), m.held.end(),
                                     [&](const auto& h) { return h.first == joint; });
      out.positions.push_back(held != m.held.end() ? held->second : 0.0);
      out.velocities.push_back(0.0);
      out.accelerations.push_back(0.0);
    }
  }
  return out;
}

// Whole nanoseconds of sample k at `rate_hz`: one rounding of k * 1e9 / rate, exact in doubles up
// to 2^53 ns (104 days), so that sec and nanosec come from the index and the rate alone.
std::int64_t sample_nanos(std::int64_t k, double rate_hz) {
  return std::llround(static_cast<double>(k) * kNanosPerSecond / rate_hz);
}

OrderedJson time_json(std::int64_t nanos) {
  const std::int64_t per_second = 1'000'000'000;
  return {{"sec", nanos / per_second}, {"nanosec", nanos % per_second}};
}

const char* kind_text(GripKind kind) {
  return kind == GripKind::Grasp ? "grasp" : "release";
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
    const std::size_t count = arm_joint_names(scene, mapping, arm).size();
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
    JointVectors v = sample_vectors(sample, mapping);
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

// ---- SVG ----

constexpr double kSvgWidth = 1000.0;  // px
constexpr double kMarginPx = 16.0;
constexpr double kTitlePx = 26.0;
constexpr double kSubtitlePx = 18.0;
constexpr double kEventBandPx = 130.0;  // rotated event labels above the first row
constexpr double kRowLabelPx = 18.0;
constexpr double kPlotHeightPx = 90.0;
constexpr double kTickLabelPx = 16.0;
constexpr double kRowGapPx = 10.0;
constexpr double kAxisPx = 58.0;  // y tick labels left of each plot
constexpr double kPlotWidthPx = 396.0;
constexpr double kColumnGapPx = 28.0;
constexpr double kFooterPx = 24.0;
constexpr std::int64_t kMaxPolylinePoints = 2 * 396;  // beyond, min and max per pixel column

constexpr const char* kArmColors[2] = {"#1f5fa8", "#c2412d"};

std::string num(double v) {
  return svg_number(v);
}

// Values for labels: three significant digits, fixed format.
std::string label_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", std::isfinite(v) ? v : 0.0);
  std::string s(buf);
  if (s == "-0") s = "0";
  return s;
}

// The smallest of 1, 2, 5 times a power of ten that cuts `span` into at most `most` steps.
double tick_step(double span, int most) {
  double decade = 1e-4;
  while (decade < 1e9) {
    for (const double m : {1.0, 2.0, 5.0}) {
      if (span / (m * decade) <= most) return m * decade;
    }
    decade *= 10.0;
  }
  return decade;
}

struct Range {
  double lo = 0.0;
  double hi = 1.0;
};

// `r` widened by `fraction` of its span on both sides, or to +-`floor` when it is empty.
Range padded(Range r, double fraction, double floor) {
  if (!(r.hi - r.lo > 1e-12)) {
    const double mid = 0.5 * (r.lo + r.hi);
    return {mid - floor, mid + floor};
  }
  const double pad = (r.hi - r.lo) * fraction;
  return {r.lo - pad, r.hi + pad};
}

// One plot: time across, a value up, in a box at (x0, y0).
struct Plot {
  double x0 = 0.0;
  double y0 = 0.0;
  double duration = 1.0;  // s
  Range range;

  double x(double t) const { return x0 + t / duration * kPlotWidthPx; }
  double y(double v) const {
    const double f = (v - range.lo) / (range.hi - range.lo);
    return y0 + kPlotHeightPx * (1.0 - std::clamp(f, -0.02, 1.02));
  }
};

// Time and value of every sample, as a polyline of at most kMaxPolylinePoints points: with more
// samples, each pixel column keeps its lowest and highest value, in time order.
std::string polyline_points(const Plot& plot, const std::vector<double>& times,
                            const std::vector<double>& values) {
  std::string out;
  const auto n = static_cast<std::int64_t>(values.size());
  const auto add = [&](std::int64_t k) {
    if (!out.empty()) out += ' ';
    const auto i = static_cast<std::size_t>(k);
    out += num(plot.x(times[i])) + "," + num(plot.y(values[i]));
  };
  if (n <= kMaxPolylinePoints) {
    for (std::int64_t k = 0; k < n; ++k) add(k);
    return out;
  }
  const std::int64_t columns = kMaxPolylinePoints / 2;
  for (std::int64_t c = 0; c < columns; ++c) {
    const std::int64_t begin = c * n / columns;
    const std::int64_t end = std::max(begin + 1, (c + 1) * n / columns);
    std::int64_t lo = begin;
    std::int64_t hi = begin;
    for (std::int64_t k = begin; k < end; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (values[i] < values[static_cast<std::size_t>(lo)]) lo = k;
      if (values[i] > values[static_cast<std::size_t>(hi)]) hi = k;
    }
    add(std::min(lo, hi));
    if (hi != lo) add(std::max(lo, hi));
  }
  return out;
}

// The events at one time, as one label: "left grasps point 0, right grasps point 1".
struct EventMark {
  double time = 0.0;
  std::string label;
};

// "grasp: left 0, right 1": the events at one time, by kind, each arm with its grasp point.
std::vector<EventMark> event_marks(const Scene& scene, const Trajectory& trajectory) {
  std::vector<EventMark> marks;
  std::size_t i = 0;
  while (i < trajectory.events.size()) {
    const double time = trajectory.events[i].time;
    std::size_t end = i;
    while (end < trajectory.events.size() && trajectory.events[end].time == time) ++end;
    std::string label;
    for (const GripKind kind : {GripKind::Release, GripKind::Grasp}) {
      std::string arms;
      for (std::size_t k = i; k < end; ++k) {
        const TrajectoryEvent& e = trajectory.events[k];
        if (e.kind != kind) continue;
        if (!arms.empty()) arms += ", ";
        arms += scene_arm_label(scene, static_cast<std::size_t>(e.arm & 1)) + " " +
                std::to_string(e.grasp_point);
      }
      if (arms.empty()) continue;
      if (!label.empty()) label += "; ";
      label += kind_text(kind) + std::string(": ") + arms;
    }
    marks.push_back({time, std::move(label)});
    i = end;
  }
  return marks;
}

// The plot's frame with its title and the values `marked` on its axis (its limits), and zero
// where it is inside and clear of them.
void plot_frame(std::string& svg, const Plot& plot, const char* title,
                const std::vector<double>& marked) {
  svg += "<rect class=\"frame\" x=\"" + num(plot.x0) + "\" y=\"" + num(plot.y0) + "\" width=\"" +
         num(kPlotWidthPx) + "\" height=\"" + num(kPlotHeightPx) +
         "\" fill=\"#ffffff\" stroke=\"#999999\" stroke-width=\"1\"/>\n";
  svg += "<text class=\"plot-title\" x=\"" + num(plot.x0 + kPlotWidthPx) + "\" y=\"" +
         num(plot.y0 - 4.0) + "\" text-anchor=\"end\" font-size=\"11\" fill=\"#555555\">" + title +
         "</text>\n";
  std::vector<double> ticks = marked;
  const bool zero_inside = plot.range.lo < 0.0 && plot.range.hi > 0.0;
  const bool zero_clear = std::all_of(ticks.begin(), ticks.end(), [&](double v) {
    return std::abs(plot.y(v) - plot.y(0.0)) >= 12.0;
  });
  if (zero_inside && zero_clear) ticks.push_back(0.0);
  for (const double v : ticks) {
    svg += "<text x=\"" + num(plot.x0 - 4.0) + "\" y=\"" + num(plot.y(v) + 3.5) +
           "\" text-anchor=\"end\" font-size=\"10\">" + label_number(v) + "</text>\n";
  }
  if (zero_inside) {
    svg += "<line x1=\"" + num(plot.x0) + "\" y1=\"" + num(plot.y(0.0)) + "\" x2=\"" +
           num(plot.x0 + kPlotWidthPx) + "\" y2=\"" + num(plot.y(0.0)) +
           "\" stroke=\"#dddddd\" stroke-width=\"1\"/>\n";
  }
  // the time axis, in seconds
  const double step = tick_step(plot.duration, 8);
  for (int k = 0; k * step <= plot.duration * (1.0 + 1e-9); ++k) {
    const double t = k * step;
    svg += "<line x1=\"" + num(plot.x(t)) + "\" y1=\"" + num(plot.y0 + kPlotHeightPx) + "\" x2=\"" +
           num(plot.x(t)) + "\" y2=\"" + num(plot.y0 + kPlotHeightPx + 3.0) +
           "\" stroke=\"#999999\" stroke-width=\"1\"/>\n";
    svg += "<text x=\"" + num(plot.x(t)) + "\" y=\"" + num(plot.y0 + kPlotHeightPx + 13.0) +
           "\" text-anchor=\"middle\" font-size=\"10\">" + label_number(t) + "</text>\n";
  }
}

void dashed_level(std::string& svg, const Plot& plot, double v, const char* what) {
  svg += "<line class=\"limit\" data-limit=\"" + std::string(what) + "\" x1=\"" + num(plot.x0) +
         "\" y1=\"" + num(plot.y(v)) + "\" x2=\"" + num(plot.x0 + kPlotWidthPx) + "\" y2=\"" +
         num(plot.y(v)) + "\" stroke=\"#777777\" stroke-width=\"1\" stroke-dasharray=\"5 4\"/>\n";
}

void event_lines(std::string& svg, const Plot& plot, const std::vector<EventMark>& marks) {
  for (const EventMark& m : marks) {
    svg += "<line class=\"event\" x1=\"" + num(plot.x(m.time)) + "\" y1=\"" + num(plot.y0) +
           "\" x2=\"" + num(plot.x(m.time)) + "\" y2=\"" + num(plot.y0 + kPlotHeightPx) +
           "\" stroke=\"#2a9d4b\" stroke-width=\"1\"/>\n";
  }
}

}  // namespace

TrajectoryMapping parse_mapping(std::string_view text, const Scene& scene) {
  Issues issues;
  TrajectoryMapping mapping;
  const std::optional<Json> doc = json_util::parse_document(text, issues);
  if (doc && json_util::expect_object(*doc, "", issues)) {
    json_util::refuse_unknown_keys(*doc, "", {"format", "description", "arms"}, "keys", issues);
    if (const Json* format = json_util::required_member(*doc, "format", "", issues)) {
      if (!format->is_string() || format->get_ref<const std::string&>() != kMappingFormat) {
        add_error(issues, "format",
                  "must be \"dualarm-mapping/1\" (got " + json_util::format_value(*format) + ")");
      }
    }
    if (const Json* description = json_util::optional_member(*doc, "description")) {
      json_util::read_string(*description, "description", issues, 0, 2000);
    }
    const Json* arms = json_util::required_member(*doc, "arms", "", issues);
    const Json::array_t* list =
        arms ? json_util::read_array(*arms, "arms", issues, 2, 2, "entries, one per scene arm")
             : nullptr;
    if (list != nullptr) {
      std::array<bool, 2> have{false, false};
      bool all_read = true;
      for (std::size_t k = 0; k < 2; ++k) {
        const std::string path = json_util::index_path("arms", k);
        int scene_arm = -1;
        ArmMapping arm;
        all_read = read_arm_mapping((*list)[k], path, scene, issues, scene_arm, arm) && all_read;
        if (scene_arm < 0) continue;
        auto index = static_cast<std::size_t>(scene_arm);
        // two scene arms of one name: the document's first entry of that name is arm 0
        if (have[index] && scene.arms[0].name == scene.arms[1].name) index = 1;
        if (have[index]) {
          add_error(issues, path + ".arm",
                    "arm " + json_util::quote(scene.arms[index].name) + " is mapped twice");
          all_read = false;
          continue;
        }
        have[index] = true;
        mapping.arms[index] = std::move(arm);
      }
      if (all_read && mapping.arms[0].name == mapping.arms[1].name) {
        add_error(issues, "arms[1].name",
                  "must differ from the other real arm's name (both are " +
                      json_util::quote(mapping.arms[0].name) + ")");
      } else if (all_read) {
        // the export's column names: unique, and none of them "time" or a grip column
        std::set<std::string> names = {"time"};
        const std::optional<TrajectoryMapping> m = mapping;
        for (std::size_t arm = 0; arm < 2; ++arm) names.insert(grip_column(scene, m, arm));
        for (std::size_t arm = 0; arm < 2; ++arm) {
          for (const std::string& name : arm_joint_names(scene, m, arm)) {
            if (!names.insert(name).second) {
              add_error(issues, json_util::index_path("arms", arm) + ".joints",
                        "the joint name " + json_util::quote(name) +
                            " would be used twice in the export (with 'time' and the "
                            "'<arm>_grip' columns)");
            }
          }
        }
      }
    }
  }
  json_util::close_issues(issues);
  if (json_util::has_errors(issues)) throw in_mapping(std::move(issues.errors));
  return mapping;
}

std::vector<std::string> trajectory_joint_names(const Scene& scene,
                                                const std::optional<TrajectoryMapping>& mapping) {
  std::vector<std::string> names = arm_joint_names(scene, mapping, 0);
  const std::vector<std::string> second = arm_joint_names(scene, mapping, 1);
  names.insert(names.end(), second.begin(), second.end());
  return names;
}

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
    out += csv_field(grip_column(scene, mapping, arm));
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

std::string render_trajectory_svg(const Scene& scene, const Trajectory& trajectory) {
  const double duration = trajectory.duration > 0.0 ? trajectory.duration : 1.0;
  const std::vector<EventMark> marks = event_marks(scene, trajectory);
  const int joints = scene.arms[0].joints() + scene.arms[1].joints();
  const double row_px = kRowLabelPx + kPlotHeightPx + kTickLabelPx + kRowGapPx;
  const double top = kMarginPx + kTitlePx + kSubtitlePx + kEventBandPx;
  const double height = top + joints * row_px + kFooterPx + kMarginPx;
  const double column_x[2] = {kMarginPx + kAxisPx,
                              kMarginPx + kAxisPx + kPlotWidthPx + kColumnGapPx + kAxisPx};

  std::vector<double> times;
  times.reserve(trajectory.samples.size());
  for (const TrajectorySample& s : trajectory.samples) times.push_back(s.time);

  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kSvgWidth) + "\" height=\"" +
         num(height) + "\" viewBox=\"0 0 " + num(kSvgWidth) + " " + num(height) +
         "\" font-family=\"sans-serif\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"#fafafa\"/>\n";
  svg += "<text class=\"title\" x=\"" + num(kMarginPx) + "\" y=\"" + num(kMarginPx + 18.0) +
         "\" font-size=\"18\">trajectory of " + xml_text(trajectory.scene) + "</text>\n";
  char line[200];
  std::snprintf(line, sizeof line,
                "%.3f s, %ld samples at %.6g Hz; dashed: joint limits (rad) and &#177;max "
                "velocity (rad/s); green: grip events, each arm with its grasp point",
                trajectory.duration, static_cast<long>(trajectory.samples.size()),
                trajectory.rate_hz);
  svg += "<text class=\"subtitle\" x=\"" + num(kMarginPx) + "\" y=\"" +
         num(kMarginPx + kTitlePx + 12.0) + "\" font-size=\"12\" fill=\"#555555\">" + line +
         "</text>\n";

  // the events' labels, once, above both columns
  for (const EventMark& m : marks) {
    svg += "<g class=\"event-label\">";
    for (const double x0 : column_x) {
      const Plot plot{x0, top, duration, {}};
      const double x = plot.x(m.time);
      const double y = top - 4.0;
      svg += "<text x=\"" + num(x + 3.0) + "\" y=\"" + num(y) + "\" transform=\"rotate(-90 " +
             num(x + 3.0) + " " + num(y) + ")\" font-size=\"10\" fill=\"#2a9d4b\">" +
             xml_text(m.label) + "</text>";
    }
    svg += "</g>\n";
  }

  int row = 0;
  for (std::size_t arm = 0; arm < 2; ++arm) {
    const Arm& a = scene.arms[arm];
    for (int j = 0; j < a.joints(); ++j, ++row) {
      const auto joint = static_cast<std::size_t>(j);
      std::vector<double> q;
      std::vector<double> v;
      q.reserve(times.size());
      v.reserve(times.size());
      Range qr{0.0, 0.0};
      Range vr{0.0, 0.0};
      for (std::size_t k = 0; k < trajectory.samples.size(); ++k) {
        const TrajectorySample& s = trajectory.samples[k];
        q.push_back(entry_or_zero(s.config.arms[arm], joint));
        v.push_back(entry_or_zero(s.velocity[arm], joint));
        qr = k == 0 ? Range{q.back(), q.back()}
                    : Range{std::min(qr.lo, q.back()), std::max(qr.hi, q.back())};
        vr = {std::min(vr.lo, v.back()), std::max(vr.hi, v.back())};
      }
      const JointLimit limit = joint < a.limits.size() ? a.limits[joint] : JointLimit{};
      if (limit.limited) qr = {std::min(qr.lo, limit.lo), std::max(qr.hi, limit.hi)};
      const double vmax = joint < a.max_velocity.size() ? a.max_velocity[joint] : 0.0;
      vr = {std::min(vr.lo, -vmax), std::max(vr.hi, vmax)};

      const double y0 = top + row * row_px + kRowLabelPx;
      const Plot position{column_x[0], y0, duration, padded(qr, 0.05, 0.1)};
      const Plot velocity{column_x[1], y0, duration, padded(vr, 0.08, 0.1)};
      svg += "<g class=\"joint\" data-arm=\"" + std::to_string(arm) + "\" data-joint=\"" +
             std::to_string(j) + "\">\n";
      svg += "<text class=\"joint-name\" x=\"" + num(kMarginPx) + "\" y=\"" + num(y0 - 7.0) +
             "\" font-size=\"12\" font-weight=\"bold\" fill=\"" + kArmColors[arm] + "\">" +
             xml_text(scene_arm_label(scene, arm)) + " joint " + std::to_string(j + 1) +
             (limit.limited ? "" : " (no stop)") + "</text>\n";
      // the stops, or without them the range the joint covers; +-max_velocity
      plot_frame(svg, position, "position (rad)",
                 limit.limited ? std::vector<double>{limit.lo, limit.hi}
                               : std::vector<double>{qr.lo, qr.hi});
      plot_frame(svg, velocity, "velocity (rad/s)", {-vmax, vmax});
      if (limit.limited) {
        dashed_level(svg, position, limit.lo, "lo");
        dashed_level(svg, position, limit.hi, "hi");
      }
      dashed_level(svg, velocity, -vmax, "-max_velocity");
      dashed_level(svg, velocity, vmax, "max_velocity");
      event_lines(svg, position, marks);
      event_lines(svg, velocity, marks);
      svg += "<polyline class=\"position\" fill=\"none\" stroke=\"" + std::string(kArmColors[arm]) +
             "\" stroke-width=\"1.5\" points=\"" + polyline_points(position, times, q) + "\"/>\n";
      svg += "<polyline class=\"velocity\" fill=\"none\" stroke=\"" + std::string(kArmColors[arm]) +
             "\" stroke-width=\"1.5\" points=\"" + polyline_points(velocity, times, v) + "\"/>\n";
      svg += "</g>\n";
    }
  }
  for (const double x0 : column_x) {
    svg += "<text x=\"" + num(x0 + kPlotWidthPx / 2.0) + "\" y=\"" +
           num(top + joints * row_px + 12.0) +
           "\" text-anchor=\"middle\" font-size=\"11\">time (s)</text>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace dualarm

#include "dualarm/trajectory_plot.h"

#include "svg_text.h"
#include "trajectory_columns.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace dualarm {
namespace {

using columns::entry_or_zero;
using columns::kind_text;
using columns::scene_arm_label;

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

// Where the plot's parts go: the rows of joints under the title and the event labels, two
// columns (position, velocity).
struct Layout {
  double duration = 1.0;  // s, of the time axis
  double top = 0.0;       // px, the first row's top
  double row_px = 0.0;
  double column_x[2] = {0.0, 0.0};
  double height = 0.0;  // px, of the whole plot
};

Layout layout_of(const Scene& scene, const Trajectory& trajectory) {
  Layout l;
  l.duration = trajectory.duration > 0.0 ? trajectory.duration : 1.0;
  const int joints = scene.arms[0].joints() + scene.arms[1].joints();
  l.row_px = kRowLabelPx + kPlotHeightPx + kTickLabelPx + kRowGapPx;
  l.top = kMarginPx + kTitlePx + kSubtitlePx + kEventBandPx;
  l.height = l.top + joints * l.row_px + kFooterPx + kMarginPx;
  l.column_x[0] = kMarginPx + kAxisPx;
  l.column_x[1] = kMarginPx + kAxisPx + kPlotWidthPx + kColumnGapPx + kAxisPx;
  return l;
}

// The document's head, its background, the title and the line under it.
void plot_head(std::string& svg, const Trajectory& trajectory, double height) {
  svg += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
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
}

// The events' labels, once, above both columns.
void event_labels(std::string& svg, const Layout& layout, const std::vector<EventMark>& marks) {
  for (const EventMark& m : marks) {
    svg += "<g class=\"event-label\">";
    for (const double x0 : layout.column_x) {
      const Plot plot{x0, layout.top, layout.duration, {}};
      const double x = plot.x(m.time);
      const double y = layout.top - 4.0;
      svg += "<text x=\"" + num(x + 3.0) + "\" y=\"" + num(y) + "\" transform=\"rotate(-90 " +
             num(x + 3.0) + " " + num(y) + ")\" font-size=\"10\" fill=\"#2a9d4b\">" +
             xml_text(m.label) + "</text>";
    }
    svg += "</g>\n";
  }
}

// One joint's row: its position and its velocity over time, its limits dashed, the events marked.
void joint_row(std::string& svg, const Scene& scene, const Trajectory& trajectory,
               const std::vector<double>& times, const std::vector<EventMark>& marks,
               const Layout& layout, std::size_t arm, int j, int row) {
  const Arm& a = scene.arms[arm];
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

  const double y0 = layout.top + row * layout.row_px + kRowLabelPx;
  const Plot position{layout.column_x[0], y0, layout.duration, padded(qr, 0.05, 0.1)};
  const Plot velocity{layout.column_x[1], y0, layout.duration, padded(vr, 0.08, 0.1)};
  svg += "<g class=\"joint\" data-arm=\"" + std::to_string(arm) + "\" data-joint=\"" +
         std::to_string(j) + "\">\n";
  svg += "<text class=\"joint-name\" x=\"" + num(kMarginPx) + "\" y=\"" + num(y0 - 7.0) +
         "\" font-size=\"12\" font-weight=\"bold\" fill=\"" + kArmColors[arm] + "\">" +
         xml_text(scene_arm_label(scene, arm)) + " joint " + std::to_string(j + 1) +
         (limit.limited ? "" : " (no stop)") + "</text>\n";
  // the stops, or without them the range the joint covers; +-max_velocity
  plot_frame(
      svg, position, "position (rad)",
      limit.limited ? std::vector<double>{limit.lo, limit.hi} : std::vector<double>{qr.lo, qr.hi});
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

}  // namespace

std::string render_trajectory_svg(const Scene& scene, const Trajectory& trajectory) {
  const Layout layout = layout_of(scene, trajectory);
  const std::vector<EventMark> marks = event_marks(scene, trajectory);
  std::vector<double> times;
  times.reserve(trajectory.samples.size());
  for (const TrajectorySample& s : trajectory.samples) times.push_back(s.time);

  std::string svg;
  plot_head(svg, trajectory, layout.height);
  event_labels(svg, layout, marks);
  int row = 0;
  for (std::size_t arm = 0; arm < 2; ++arm) {
    for (int j = 0; j < scene.arms[arm].joints(); ++j, ++row) {
      joint_row(svg, scene, trajectory, times, marks, layout, arm, j, row);
    }
  }
  const int joints = scene.arms[0].joints() + scene.arms[1].joints();
  for (const double x0 : layout.column_x) {
    svg += "<text x=\"" + num(x0 + kPlotWidthPx / 2.0) + "\" y=\"" +
           num(layout.top + joints * layout.row_px + 12.0) +
           "\" text-anchor=\"middle\" font-size=\"11\">time (s)</text>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace dualarm

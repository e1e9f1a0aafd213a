#include "dualarm/render_svg.h"

#include "dualarm/kinematics.h"

#include "json_util.h"
#include "svg_text.h"
#include "text.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>

namespace dualarm {
namespace {

constexpr double kMarginPx = 16.0;
constexpr double kTitlePx = 26.0;     // title line above the figure
constexpr double kSubtitlePx = 16.0;  // plan line under the title
constexpr double kLabelPx = 18.0;     // panel label above each panel
constexpr double kGapPx = 14.0;       // between panels
constexpr double kHintPx = 34.0;      // scale bar and legend under the figure
constexpr double kMaxAspect = 3.0;    // a panel is at most this many widths tall
constexpr int kMaxPanels = 400;       // a filmstrip of a huge plan stays a readable file
constexpr int kTraceOutlines = 30;    // faint bar outlines over the whole plan
constexpr std::size_t kMaxNoteBytes = 160;

constexpr const char* kArmColors[2] = {"#1f5fa8", "#c2412d"};
constexpr const char* kStaticId = "dualarm-static";

std::string num(double v) {
  return svg_number(v);
}

// Lengths in metres for labels: short and exact enough.
std::string metres(double v) {
  return detail::number_text(std::isfinite(v) ? v : 0.0);
}

// Workspace metres to panel pixels, y up.
struct View {
  Vec2 min{0.0, 0.0};  // m
  Vec2 max{1.0, 1.0};  // m
  double scale = 1.0;  // px per m

  double x(double wx) const { return (wx - min.x()) * scale; }
  double y(double wy) const { return (max.y() - wy) * scale; }
  double width() const { return (max.x() - min.x()) * scale; }
  double height() const { return (max.y() - min.y()) * scale; }
  std::string point(const Vec2& p) const { return num(x(p.x())) + "," + num(y(p.y())); }
};

View make_view(const Scene& scene, const RenderSettings& settings) {
  double width_px = settings.panel_width_px;
  if (!std::isfinite(width_px)) width_px = RenderSettings{}.panel_width_px;
  width_px = std::clamp(width_px, 40.0, 4000.0);
  View view;
  view.min = scene.workspace.lo;
  view.max = scene.workspace.hi;
  const double w = std::max(view.max.x() - view.min.x(), 1e-9);
  const double h = std::max(view.max.y() - view.min.y(), 1e-9);
  view.scale = std::min(width_px / w, kMaxAspect * width_px / h);
  return view;
}

void open_document(std::string& out, double width, double height) {
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\"";
  out += " width=\"" + num(width) + "\" height=\"" + num(height) + "\" viewBox=\"0 0 " +
         num(width) + " " + num(height) + "\" font-family=\"sans-serif\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
}

void text(std::string& out, double x, double y, double size, std::string_view content,
          std::string_view extra = "") {
  out += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + num(size) + "\"";
  if (!extra.empty()) {
    out += ' ';
    out.append(extra);
  }
  out += ">";
  out += content;
  out += "</text>\n";
}

// Workspace and obstacles, defined once and reused by every panel.
void static_scene_defs(std::string& out, const Scene& scene, const View& view) {
  out += "<defs>\n<g id=\"" + std::string(kStaticId) + "\">\n";
  out += "<rect class=\"workspace\" x=\"0\" y=\"0\" width=\"" + num(view.width()) + "\" height=\"" +
         num(view.height()) + "\" fill=\"#ffffff\" stroke=\"#222222\" stroke-width=\"1.5\"/>\n";
  for (const Obstacle& obstacle : scene.obstacles) {
    out += "<polygon class=\"obstacle\" points=\"";
    for (size_t i = 0; i < obstacle.polygon.size(); ++i) {
      if (i > 0) out += ' ';
      out += view.point(obstacle.polygon[i]);
    }
    out += "\" fill=\"#9a9a9a\" stroke=\"#555555\" stroke-width=\"1\">";
    if (!obstacle.name.empty()) out += "<title>" + xml_text(obstacle.name) + "</title>";
    out += "</polygon>\n";
  }
  out += "</g>\n</defs>\n";
}

void use_static(std::string& out) {
  out += "<use xlink:href=\"#" + std::string(kStaticId) + "\"/>\n";
}

void draw_arm(std::string& out, const Arm& arm, const std::vector<double>& q, const View& view,
              const char* color, bool ghost) {
  if (q.size() != arm.links.size() || arm.links.empty() || arm.joints() > kMaxLinks) return;
  const ArmPoints points = forward_kinematics(arm, q);
  const double width = std::max(2.0, 2.0 * arm.radius * view.scale);
  out += ghost ? "<g class=\"arm goal\" opacity=\"0.45\">" : "<g class=\"arm\">";
  out += "<polyline points=\"";
  for (int k = 0; k <= points.n; ++k) {
    if (k > 0) out += ' ';
    out += view.point(points.p[static_cast<size_t>(k)]);
  }
  out += "\" fill=\"none\" stroke=\"" + std::string(color) + "\" stroke-width=\"" + num(width) +
         "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
  if (ghost) out += " stroke-dasharray=\"6 4\"";
  out += "/>";
  for (int k = 1; k < points.n; ++k) {
    const Vec2& p = points.p[static_cast<size_t>(k)];
    out += "<circle cx=\"" + num(view.x(p.x())) + "\" cy=\"" + num(view.y(p.y())) +
           "\" r=\"2.5\" fill=\"#ffffff\" stroke=\"" + color + "\" stroke-width=\"1\"/>";
  }
  const Vec2& e = points.effector();
  out += "<circle cx=\"" + num(view.x(e.x())) + "\" cy=\"" + num(view.y(e.y())) +
         "\" r=\"2\" fill=\"" + color + "\"/>";
  const Vec2& b = points.p[0];
  out += "<rect x=\"" + num(view.x(b.x()) - 4.0) + "\" y=\"" + num(view.y(b.y()) - 4.0) +
         "\" width=\"8\" height=\"8\" fill=\"" + color + "\"/>";
  out += "</g>\n";
}

void draw_bar(std::string& out, const Bar& bar, const Pose& pose, const View& view, bool ghost) {
  const Segment s = bar_segment(bar, pose);
  const double ax = view.x(s.a.x()), ay = view.y(s.a.y());
  const double bx = view.x(s.b.x()), by = view.y(s.b.y());
  const double width = std::max(4.0, 2.0 * bar.radius * view.scale);
  out += ghost ? "<g class=\"bar goal\" opacity=\"0.45\">" : "<g class=\"bar\">";
  out += "<line x1=\"" + num(ax) + "\" y1=\"" + num(ay) + "\" x2=\"" + num(bx) + "\" y2=\"" +
         num(by) + "\" stroke=\"#111111\" stroke-width=\"" + num(width) +
         "\" stroke-linecap=\"round\"";
  if (ghost) out += " stroke-dasharray=\"6 4\"";
  out += "/>";
  // A and B just past the ends, along the bar.
  double dx = bx - ax, dy = by - ay;
  const double len = std::hypot(dx, dy);
  if (len > 1e-9) {
    dx /= len;
    dy /= len;
  } else {
    dx = 1.0;
    dy = 0.0;
  }
  const double off = 0.5 * width + 7.0;
  out += "<text x=\"" + num(ax - dx * off) + "\" y=\"" + num(ay - dy * off) +
         "\" font-size=\"10\" font-weight=\"bold\" text-anchor=\"middle\" "
         "dominant-baseline=\"central\">A</text>";
  out += "<text x=\"" + num(bx + dx * off) + "\" y=\"" + num(by + dy * off) +
         "\" font-size=\"10\" font-weight=\"bold\" text-anchor=\"middle\" "
         "dominant-baseline=\"central\">B</text>";
  out += "</g>\n";
}

void draw_configuration(std::string& out, const Scene& scene, const Config& c, const View& view,
                        bool ghost) {
  draw_bar(out, scene.object, c.object, view, ghost);
  for (size_t i = 0; i < 2; ++i)
    draw_arm(out, scene.arms[i], c.arms[i], view, kArmColors[i], ghost);
}

// A round length (1, 2 or 5 times a power of ten) near a fifth of the workspace width.
double nice_length(double width_m) {
  const double target = std::max(width_m / 5.0, 1e-12);
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (const double f : {1.0, 2.0, 5.0}) {
    if (f * p * 1.5 >= target) return f * p;
  }
  return 10.0 * p;
}

// Scale bar and corner coordinates under a panel whose top-left is (x0, y0).
void scale_hint(std::string& out, const View& view, double x0, double y0, bool corners,
                std::string_view legend) {
  const double length = nice_length(view.max.x() - view.min.x());
  const double px = length * view.scale;
  const double y = y0 + view.height() + 14.0;
  out += "<g class=\"hint\" fill=\"#444444\" stroke=\"#444444\">";
  out += "<line x1=\"" + num(x0) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x0 + px) + "\" y2=\"" +
         num(y) + "\" stroke-width=\"1.5\"/>";
  for (const double x : {x0, x0 + px}) {
    out += "<line x1=\"" + num(x) + "\" y1=\"" + num(y - 4.0) + "\" x2=\"" + num(x) + "\" y2=\"" +
           num(y + 4.0) + "\" stroke-width=\"1\"/>";
  }
  out += "</g>\n";
  text(out, x0 + px + 6.0, y + 4.0, 10.0, metres(length) + " m", "fill=\"#444444\"");
  if (corners) {
    text(out, x0, y0 + view.height() + 28.0, 9.0,
         "(" + metres(view.min.x()) + ", " + metres(view.min.y()) + ")", "fill=\"#666666\"");
    text(out, x0 + view.width(), y0 - 3.0, 9.0,
         "(" + metres(view.max.x()) + ", " + metres(view.max.y()) + ")",
         "fill=\"#666666\" text-anchor=\"end\"");
  }
  if (!legend.empty()) {
    text(out, x0 + view.width(), y + 4.0, 10.0, legend, "fill=\"#444444\" text-anchor=\"end\"");
  }
}

// ---- the plan's timeline ----

// A point of the path: `f` of the way from waypoint `step` to the next, in segment `segment`.
struct Moment {
  int segment = 0;
  int step = 0;
  double f = 0.0;
};

struct Panel {
  Moment moment{};
  double u = 0.0;  // position along the whole path
  std::string label;
};

struct TraceMark {
  double u = 0.0;  // where along the path the bar was there
  Segment bar{};
};

// Cumulative path length at every waypoint of every segment, over the whole plan.
struct Timeline {
  std::vector<std::vector<double>> at;  // at[s][i]
};

const Config& waypoint(const Plan& plan, const Moment& m, int offset) {
  const auto& wps = plan.segments[static_cast<size_t>(m.segment)].waypoints;
  const auto i = std::min(static_cast<size_t>(m.step + offset), wps.size() - 1);
  return wps[i];
}

Config lerp(const Config& a, const Config& b, double f) {
  Config c = a;
  for (size_t i = 0; i < 2; ++i) {
    if (a.arms[i].size() != b.arms[i].size()) continue;
    for (size_t k = 0; k < a.arms[i].size(); ++k) c.arms[i][k] += f * (b.arms[i][k] - a.arms[i][k]);
  }
  c.object.x += f * (b.object.x - a.object.x);
  c.object.y += f * (b.object.y - a.object.y);
  c.object.theta += f * (b.object.theta - a.object.theta);
  return c;
}

Config config_at(const Plan& plan, const Moment& m) {
  if (m.f <= 0.0) return waypoint(plan, m, 0);
  return lerp(waypoint(plan, m, 0), waypoint(plan, m, 1), m.f);
}

double bar_travel(const Bar& bar, const Pose& a, const Pose& b) {
  const Segment sa = bar_segment(bar, a), sb = bar_segment(bar, b);
  return std::max((sb.a - sa.a).norm(), (sb.b - sa.b).norm());
}

// Arc-length-ish: the farthest any bar end moves, or any arm tip could move given its joints'
// turns (each turn swings the rest of the chain).
double step_length(const Scene& scene, const Config& a, const Config& b) {
  double length = bar_travel(scene.object, a.object, b.object);
  for (size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    if (a.arms[i].size() != arm.links.size() || b.arms[i].size() != arm.links.size()) continue;
    double swing = 0.0, tail = arm.reach();
    for (size_t k = 0; k < arm.links.size(); ++k) {
      swing += std::abs(b.arms[i][k] - a.arms[i][k]) * tail;
      tail -= arm.links[k];
    }
    length = std::max(length, swing);
  }
  return std::isfinite(length) ? length : 0.0;
}

Timeline make_timeline(const Scene& scene, const Plan& plan) {
  Timeline timeline;
  double u = 0.0;
  for (const PlanSegment& segment : plan.segments) {
    std::vector<double> at;
    for (size_t i = 0; i < segment.waypoints.size(); ++i) {
      if (i > 0) u += step_length(scene, segment.waypoints[i - 1], segment.waypoints[i]);
      at.push_back(u);
    }
    timeline.at.push_back(std::move(at));
  }
  return timeline;
}

std::string arm_name(const Scene& scene, int arm) {
  if (arm < 0 || arm > 1) return "arm ?";
  const std::string& name = scene.arms[static_cast<size_t>(arm)].name;
  return name.empty() ? "arm " + std::to_string(arm + 1) : "arm '" + name + "'";
}

std::string segment_caption(const Scene& scene, const PlanSegment& segment) {
  switch (segment.kind) {
    case SegmentKind::Transfer:
      return "transfer";
    case SegmentKind::TwoArmTransit:
      return "two-arm transit";
    case SegmentKind::OneArmTransit:
      return "one-arm transit of " + arm_name(scene, segment.arm);
  }
  return "";
}

// Start, grasp, every ungrasp and regrasp (or swap), goal: one panel each, merged when they fall
// at the same place of the path.
std::vector<Panel> event_panels(const Scene& scene, const Plan& plan, const Timeline& timeline) {
  std::vector<Panel> events;
  const auto add = [&](int s, bool at_end, std::string label) {
    const auto& at = timeline.at[static_cast<size_t>(s)];
    const Moment m{s, at_end ? static_cast<int>(at.size()) - 1 : 0, 0.0};
    const double u = at_end ? at.back() : at.front();
    if (!events.empty() && events.back().u == u) {
      events.back().label += ", " + label;
      return;
    }
    events.push_back({m, u, std::move(label)});
  };

  const auto count = static_cast<int>(plan.segments.size());
  int first = -1, last = -1;
  for (int s = 0; s < count; ++s) {
    if (plan.segments[static_cast<size_t>(s)].waypoints.empty()) continue;
    if (first < 0) first = s;
    last = s;
  }
  if (first < 0) return events;

  add(first, false, "start");
  std::optional<std::array<int, 2>> held;  // pairing of the last transfer
  std::optional<SegmentKind> previous;
  for (int s = first; s <= last; ++s) {
    const PlanSegment& segment = plan.segments[static_cast<size_t>(s)];
    if (segment.waypoints.empty()) continue;
    switch (segment.kind) {
      case SegmentKind::Transfer:
        if (!held) {
          add(s, false, "grasp");
        } else if (previous == SegmentKind::TwoArmTransit) {
          add(s, false, segment.pairing != *held ? "swap" : "regrasp");
        }
        held = segment.pairing;
        break;
      case SegmentKind::TwoArmTransit:
        if (previous == SegmentKind::Transfer) add(s, false, "ungrasp");
        break;
      case SegmentKind::OneArmTransit:
        add(s, false, arm_name(scene, segment.arm) + " ungrasps");
        add(s, true, arm_name(scene, segment.arm) + " regrasps");
        break;
    }
    previous = segment.kind;
  }
  add(last, true, "goal");
  return events;
}

// The place `u` of the path, searched from moment `from` on; steps of zero length hold no place.
Moment moment_at(const Timeline& timeline, const Moment& from, double u) {
  for (size_t s = static_cast<size_t>(from.segment); s < timeline.at.size(); ++s) {
    const auto& at = timeline.at[s];
    for (size_t i = 0; i + 1 < at.size(); ++i) {
      if (at[i + 1] <= at[i] || u > at[i + 1]) continue;
      const double f = std::clamp((u - at[i]) / (at[i + 1] - at[i]), 0.0, 1.0);
      return {static_cast<int>(s), static_cast<int>(i), f};
    }
  }
  return from;
}

std::vector<Panel> filmstrip_panels(const Scene& scene, const Plan& plan, const Timeline& timeline,
                                    int between) {
  std::vector<Panel> events = event_panels(scene, plan, timeline);
  if (static_cast<int>(events.size()) > kMaxPanels) {
    // keep the first events and the goal
    Panel goal = events.back();
    events.resize(static_cast<size_t>(kMaxPanels - 1));
    events.push_back(std::move(goal));
  }
  const auto n = static_cast<int>(events.size());
  between = std::clamp(between, 0, 100);
  if (n > 1 && n + (n - 1) * between > kMaxPanels) between = (kMaxPanels - n) / (n - 1);

  std::vector<Panel> panels;
  for (int e = 0; e < n; ++e) {
    const Panel& event = events[static_cast<size_t>(e)];
    panels.push_back(event);
    if (e + 1 == n) break;
    const double u0 = event.u, u1 = events[static_cast<size_t>(e) + 1].u;
    if (!(u1 > u0)) continue;
    for (int k = 1; k <= between; ++k) {
      const double u = u0 + (u1 - u0) * k / (between + 1);
      const Moment m = moment_at(timeline, event.moment, u);
      panels.push_back(
          {m, u, segment_caption(scene, plan.segments[static_cast<size_t>(m.segment)])});
    }
  }
  return panels;
}

// Bar outlines at regular intervals of the bar's own travel.
std::vector<TraceMark> bar_trace(const Scene& scene, const Plan& plan, const Timeline& timeline) {
  double total = 0.0;
  for (const PlanSegment& segment : plan.segments) {
    for (size_t i = 0; i + 1 < segment.waypoints.size(); ++i) {
      total +=
          bar_travel(scene.object, segment.waypoints[i].object, segment.waypoints[i + 1].object);
    }
  }
  std::vector<TraceMark> marks;
  if (!(total > 0.0) || !std::isfinite(total)) return marks;
  const double interval = total / kTraceOutlines;
  const double slack = 1e-9 * total;
  double travelled = 0.0;
  int k = 0;
  for (size_t s = 0; s < plan.segments.size(); ++s) {
    const auto& wps = plan.segments[s].waypoints;
    for (size_t i = 0; i + 1 < wps.size(); ++i) {
      const double len = bar_travel(scene.object, wps[i].object, wps[i + 1].object);
      if (!(len > 0.0)) continue;
      while (k <= kTraceOutlines && k * interval <= travelled + len + slack) {
        const double f = std::clamp((k * interval - travelled) / len, 0.0, 1.0);
        const Config c = lerp(wps[i], wps[i + 1], f);
        const double u = timeline.at[s][i] + f * (timeline.at[s][i + 1] - timeline.at[s][i]);
        marks.push_back({u, bar_segment(scene.object, c.object)});
        ++k;
      }
      travelled += len;
    }
  }
  return marks;
}

void draw_trace(std::string& out, const std::vector<TraceMark>& marks, double u, const View& view) {
  out += "<g class=\"trace\" stroke=\"#8a8a8a\" stroke-width=\"1\" opacity=\"0.6\">";
  for (const TraceMark& mark : marks) {
    if (mark.u > u) break;
    out += "<line x1=\"" + num(view.x(mark.bar.a.x())) + "\" y1=\"" + num(view.y(mark.bar.a.y())) +
           "\" x2=\"" + num(view.x(mark.bar.b.x())) + "\" y2=\"" + num(view.y(mark.bar.b.y())) +
           "\"/>";
  }
  out += "</g>\n";
}

// (a) ... (z), (aa), (ab), ...
std::string panel_letter(int index) {
  std::string letters;
  for (int i = index + 1; i > 0; i = (i - 1) / 26) {
    letters.insert(letters.begin(), static_cast<char>('a' + (i - 1) % 26));
  }
  return "(" + letters + ")";
}

// Start and goal of the scene in one panel at (x0, y0).
void scene_panel(std::string& out, const Scene& scene, const View& view, double x0, double y0) {
  out += "<g transform=\"translate(" + num(x0) + "," + num(y0) + ")\">\n";
  use_static(out);
  draw_configuration(out, scene, scene.goal, view, true);
  draw_configuration(out, scene, scene.start, view, false);
  out += "</g>\n";
}

std::string truncated_note(const Plan& plan) {
  std::string note = "plan ";
  note += to_string(plan.status);
  if (plan.status == PlanStatus::Solved) note += " but has no waypoints";
  if (!plan.message.empty()) note += ": " + plan.message;
  return xml_text(note, kMaxNoteBytes);
}

}  // namespace

std::string render_scene_svg(const Scene& scene, const RenderSettings& settings) {
  const View view = make_view(scene, settings);
  const double x0 = kMarginPx, y0 = kMarginPx + kTitlePx;
  const double width = view.width() + 2.0 * kMarginPx;
  const double height = y0 + view.height() + kHintPx + kMarginPx;
  std::string out;
  open_document(out, width, height);
  out += "<title>" + xml_text(scene.name) + "</title>\n";
  static_scene_defs(out, scene, view);
  text(out, x0, kMarginPx + 14.0, 15.0, xml_text(scene.name), "font-weight=\"bold\"");
  scene_panel(out, scene, view, x0, y0);
  scale_hint(out, view, x0, y0, true, "solid: start, dashed: goal");
  out += "</svg>\n";
  return out;
}

std::string render_plan_svg(const Scene& scene, const Plan& plan, const RenderSettings& settings) {
  const View view = make_view(scene, settings);
  const Timeline timeline = make_timeline(scene, plan);
  // only a solved plan is played; any other gets the scene and what the planner said
  const std::vector<Panel> panels =
      plan.status == PlanStatus::Solved
          ? filmstrip_panels(scene, plan, timeline, settings.between_events)
          : std::vector<Panel>{};
  const std::vector<TraceMark> trace = bar_trace(scene, plan, timeline);

  const int count = std::max(1, static_cast<int>(panels.size()));
  const int columns = std::clamp(settings.columns, 1, std::min(count, 100));
  const int rows = (count + columns - 1) / columns;
  const double cell_w = view.width() + kGapPx, cell_h = kLabelPx + view.height() + kGapPx;
  const double top = kMarginPx + kTitlePx + kSubtitlePx;
  const double width = 2.0 * kMarginPx + columns * cell_w - kGapPx;
  const double height = top + rows * cell_h - kGapPx + kHintPx + kMarginPx;

  std::string out;
  open_document(out, width, height);
  out += "<title>" + xml_text(scene.name) + "</title>\n";
  static_scene_defs(out, scene, view);
  text(out, kMarginPx, kMarginPx + 14.0, 15.0, xml_text(scene.name), "font-weight=\"bold\"");
  std::string subtitle = "plan";
  if (!plan.planner.empty()) subtitle += " by " + plan.planner;
  subtitle += std::string(": ") + to_string(plan.status) + ", " +
              std::to_string(plan.segments.size()) + " segments, " + std::to_string(panels.size()) +
              " panels";
  text(out, kMarginPx, kMarginPx + kTitlePx + 6.0, 10.0, xml_text(subtitle, kMaxNoteBytes),
       "fill=\"#444444\"");

  if (panels.empty()) {
    const double y0 = top + kLabelPx;
    text(out, kMarginPx, y0 - 5.0, 11.0, truncated_note(plan), "class=\"note\"");
    scene_panel(out, scene, view, kMarginPx, y0);
    scale_hint(out, view, kMarginPx, y0, true, "solid: start, dashed: goal");
    out += "</svg>\n";
    return out;
  }

  for (int i = 0; i < static_cast<int>(panels.size()); ++i) {
    const Panel& panel = panels[static_cast<size_t>(i)];
    const double x0 = kMarginPx + (i % columns) * cell_w;
    const double y0 = top + (i / columns) * cell_h;
    out += "<g class=\"panel\" transform=\"translate(" + num(x0) + "," + num(y0) + ")\">\n";
    text(out, 0.0, kLabelPx - 5.0, 11.0,
         panel_letter(i) + " " + xml_text(panel.label, kMaxNoteBytes), "class=\"label\"");
    out += "<g transform=\"translate(0," + num(kLabelPx) + ")\">\n";
    use_static(out);
    draw_trace(out, trace, panel.u, view);
    draw_configuration(out, scene, config_at(plan, panel.moment), view, false);
    out += "</g>\n</g>\n";
  }
  scale_hint(out, view, kMarginPx, top + (rows - 1) * cell_h + kLabelPx, false, "");
  out += "</svg>\n";
  return out;
}

}  // namespace dualarm

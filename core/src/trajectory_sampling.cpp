#include "trajectory_sampling.h"

#include "dualarm/scene_io.h"

#include "text.h"
#include "trajectory_closure.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace dualarm {
namespace timing {

using detail::number_text;

[[noreturn]] void fail(const char* path, std::string message) {
  throw InputError({InputIssue{path, std::move(message)}});
}

std::string segment_name(const Plan& plan, std::size_t s) {
  return "segment " + std::to_string(s) + " (" + to_string(plan.segments[s].kind) + ")";
}

std::array<bool, 2> grip_of(const PlanSegment& seg) {
  switch (seg.kind) {
    case SegmentKind::Transfer:
      return {true, true};
    case SegmentKind::OneArmTransit:
      return {seg.arm != 0, seg.arm != 1};
    case SegmentKind::TwoArmTransit:
      break;
  }
  return {false, false};
}

namespace {

// The samples of each stretch between two stops of a time law slowed by sigma, and the slowing
// that its whole samples give.
struct Stretches {
  std::vector<long> counts;
  std::vector<double> scales;
  double wanted = 0.0;  // the samples asked for, before rounding up
  long total = 0;
};

Stretches stretch_samples(const Profile& pr, double sigma, double rate) {
  const std::size_t runs = pr.stops.size() - 1;
  Stretches st;
  st.counts.resize(runs);
  st.scales.resize(runs);
  for (std::size_t r = 0; r < runs; ++r) {
    const double length = pr.t[pr.stops[r + 1]] - pr.t[pr.stops[r]];
    const double w = length * sigma * rate;
    st.wanted += w;
    st.counts[r] = std::max(1L, static_cast<long>(std::ceil(std::min(w, 1e15))));
    st.scales[r] = static_cast<double>(st.counts[r]) / (rate * length);
    st.total += st.counts[r];
  }
  return st;
}

// Where the time law is at sample k of `count` in stretch r: s, ds/dt and d2s/dt2 under constant
// u on its interval, which `interval` (from the last sample) advances to.
struct LawPoint {
  double s = 0.0;
  double sdot = 0.0;
  double u = 0.0;
};

LawPoint law_at(const Profile& pr, std::size_t r, long k, long count, std::size_t& interval) {
  // the profile's time, its interval, then s, ds/dt and d2s/dt2; a stop corner is reached exactly
  const double t0 = pr.t[pr.stops[r]];
  const double length = pr.t[pr.stops[r + 1]] - t0;
  const bool stop = k == count;
  const double t = stop ? pr.t[pr.stops[r + 1]]
                        : t0 + length * (static_cast<double>(k) / static_cast<double>(count));
  while (interval + 2 < pr.t.size() && pr.t[interval + 1] <= t) ++interval;
  if (stop) interval = pr.stops[r + 1] - 1;
  const double ds = pr.s[interval + 1] - pr.s[interval];
  const double u = (pr.x[interval + 1] - pr.x[interval]) / (2.0 * ds);
  const double tau = t - pr.t[interval];
  const double v0 = std::sqrt(pr.x[interval]);
  const double sv = stop ? pr.s[interval + 1]
                         : std::clamp(pr.s[interval] + v0 * tau + 0.5 * u * tau * tau,
                                      pr.s[interval], pr.s[interval + 1]);
  const double sdot = stop ? 0.0 : std::max(0.0, v0 + u * tau);
  return {sv, sdot, u};
}

// Segment s's samples at rest, k_count intervals long: the grip, zero velocities, the boundaries.
void rest_samples(Run& run, std::size_t s, long k_count, double path_length) {
  SegmentTiming& tm = run.timing[s];
  const std::array<bool, 2> grip = grip_of(run.plan.segments[s]);
  tm.samples.assign(static_cast<std::size_t>(k_count) + 1, TrajectorySample{});
  for (TrajectorySample& out : tm.samples) {
    out.holding = grip;
    for (std::size_t i = 0; i < 2; ++i) {
      out.velocity[i].assign(run.scene.arms[i].links.size(), 0.0);
      out.acceleration[i].assign(run.scene.arms[i].links.size(), 0.0);
    }
  }
  tm.samples.front().config = run.boundary[s];  // at rest on the boundaries
  tm.samples.back().config = run.boundary[s + 1];
  tm.sample_s.assign(tm.samples.size(), 0.0);
  tm.sample_s.back() = path_length;
}

// The configuration at path vector q, s along a path of `length`: in a transit the boundaries'
// re-projection (start_shift to end_shift) spread linearly along it, and what stays still exactly
// as at `first`, the segment's start.
Config path_config(const PlanSegment& seg, const Config& first, Vec& q, double s, double length,
                   const Vec& start_shift, const Vec& end_shift) {
  if (seg.kind != SegmentKind::Transfer) {
    const double f = length > 0.0 ? s / length : 0.0;
    for (std::size_t j = 0; j + 3 < q.size(); ++j) {
      q[j] += std::lerp(start_shift[j], end_shift[j], f);
    }
  }
  Config c = first;  // for the vectors' sizes
  from_vec(q, c);
  if (seg.kind != SegmentKind::Transfer) c.object = first.object;
  if (seg.kind == SegmentKind::OneArmTransit) {
    const std::size_t holder = seg.arm == 0 ? 1 : 0;
    c.arms[holder] = first.arms[holder];
  }
  return c;
}

// The joints' velocities and accelerations of a moving sample: the path's q' ds/dt and q' u +
// q'' (ds/dt)^2, slowed by the stretch's scale (inv is its inverse), and in a transfer made
// tangent to the closure as the re-projection moves; `velocity` is scratch.
void set_motion(const Scene& scene, const PlanSegment& seg, const Frozen& frozen, const Vec& dq,
                const Vec& ddq, const LawPoint& at, double inv, Vec& velocity,
                TrajectorySample& out) {
  for (std::size_t j = 0; j < dq.size(); ++j) velocity[j] = dq[j] * at.sdot * inv;
  if (seg.kind == SegmentKind::Transfer) {
    project_velocity(scene, out.config, seg.pairing, frozen, velocity);
  }
  std::size_t j = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const bool still = seg.kind == SegmentKind::OneArmTransit && static_cast<int>(i) != seg.arm;
    for (std::size_t m = 0; m < scene.arms[i].links.size(); ++m, ++j) {
      if (still) continue;
      out.velocity[i][m] = velocity[j];
      out.acceleration[i][m] = (dq[j] * at.u + ddq[j] * at.sdot * at.sdot) * inv * inv;
    }
  }
}

}  // namespace

bool sample_segment(Run& run, std::size_t s, const Path& path, const Profile& pr,
                    long samples_before) {
  const PlanSegment& seg = run.plan.segments[s];
  SegmentTiming& tm = run.timing[s];
  const double rate = run.settings.rate_hz;
  const Stretches st = stretch_samples(pr, tm.sigma, rate);
  const std::size_t runs = st.counts.size();
  long k_count = st.total;
  const double budget = static_cast<double>(run.settings.max_samples - samples_before);
  if (!(st.wanted <= budget) || !(static_cast<double>(k_count) <= budget)) {
    fail("trajectory", segment_name(run.plan, s) + " needs " +
                           number_text(std::max(st.wanted, 1.0)) + " samples, more than the " +
                           std::to_string(run.settings.max_samples) +
                           " allowed (max_samples) in all");
  }
  if (runs == 0) k_count = 1;  // nothing moves: the segment still lasts one sample
  tm.scale = pr.duration > 0.0 ? static_cast<double>(k_count) / (rate * pr.duration) : 1.0;
  const Config& first = run.boundary[s];
  // in a transit, the boundaries' re-projection (if any) is spread linearly along the path
  const Vec start_shift = minus(to_vec(first), to_vec(seg.waypoints.front()));
  const Vec end_shift = minus(to_vec(run.boundary[s + 1]), to_vec(seg.waypoints.back()));
  rest_samples(run, s, k_count, path.length);

  Vec q;
  Vec dq;
  Vec ddq;
  Vec velocity(to_vec(first).size(), 0.0);
  std::size_t interval = 0;
  long at = 0;  // the stretch's first sample in the segment
  for (std::size_t r = 0; r < runs; ++r) {
    const long count = st.counts[r];
    const double inv = 1.0 / st.scales[r];
    for (long k = 1; k <= count && at + k < k_count; ++k) {
      TrajectorySample& out = tm.samples[static_cast<std::size_t>(at + k)];
      const LawPoint law = law_at(pr, r, k, count, interval);
      const Piece& pc = path.pieces[static_cast<std::size_t>(pr.piece[interval])];
      evaluate(pc, law.s - pc.s0, q, dq, ddq);
      tm.sample_s[static_cast<std::size_t>(at + k)] = law.s;
      out.config = path_config(seg, first, q, law.s, path.length, start_shift, end_shift);
      Frozen frozen{};
      if (seg.kind == SegmentKind::Transfer &&
          !project_config(run.scene, out.config, seg.pairing, frozen)) {
        tm.failed_s = law.s;
        return false;
      }
      if (k == count) continue;  // at rest on a stop
      set_motion(run.scene, seg, frozen, dq, ddq, law, inv, velocity, out);
    }
    at += count;
  }
  return true;
}

LimitUse measure_range(const Scene& scene, const std::vector<TrajectorySample>& v, double rate,
                       std::size_t first, std::size_t last) {
  LimitUse use;
  double best = 0.0;
  auto note = [&](double ratio, bool velocity, int arm, int joint, std::size_t k) {
    double& slot = velocity ? use.velocity : use.acceleration;
    slot = std::max(slot, ratio);
    if (ratio > best) {
      best = ratio;
      use.arm = arm;
      use.joint = joint;
      use.sample = static_cast<long>(k);
    }
  };
  for (int i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[static_cast<std::size_t>(i)];
    for (std::size_t j = 0; j < arm.links.size(); ++j) {
      const double vmax = arm.max_velocity[j];
      const double amax = arm.max_acceleration[j];
      for (std::size_t k = first; k < last; ++k) {
        const double q0 = v[k].config.arms[static_cast<std::size_t>(i)][j];
        const double q1 = v[k + 1].config.arms[static_cast<std::size_t>(i)][j];
        note(std::abs(q1 - q0) * rate / vmax, true, i, static_cast<int>(j), k);
        if (k > first) {
          const double qm = v[k - 1].config.arms[static_cast<std::size_t>(i)][j];
          note(std::abs(q1 - 2.0 * q0 + qm) * rate * rate / amax, false, i, static_cast<int>(j), k);
        }
      }
    }
  }
  return use;
}

double acceleration_ratio_at(const Scene& scene, const std::vector<TrajectorySample>& v,
                             double rate, std::size_t k) {
  double r = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < scene.arms[i].links.size(); ++j) {
      const double d =
          v[k + 1].config.arms[i][j] - 2.0 * v[k].config.arms[i][j] + v[k - 1].config.arms[i][j];
      r = std::max(r, std::abs(d) * rate * rate / scene.arms[i].max_acceleration[j]);
    }
  }
  return r;
}

}  // namespace timing

LimitUse measure_limits(const Scene& scene, const Trajectory& trajectory) {
  if (trajectory.samples.size() < 2) return {};
  return timing::measure_range(scene, trajectory.samples, trajectory.rate_hz, 0,
                               trajectory.samples.size() - 1);
}

}  // namespace dualarm

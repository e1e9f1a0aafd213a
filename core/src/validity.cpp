#include "dualarm/validity.h"

#include "dualarm/kinematics.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <span>

namespace dualarm {
namespace {

// Joint values and joint points of both arms and the bar pose at one sample, on the stack.
struct Sample {
  std::array<std::array<double, kMaxLinks>, 2> q{};
  std::array<ArmPoints, 2> points{};
  Pose object{};
};

// The configuration at t of the straight motion a -> b, computed exactly as the path checker
// interpolates (std::lerp per value), then its joint limits and collisions.
bool sample_free(const Validity& v, const Config& a, const Config& b, double t, Sample& s) {
  const Scene& scene = *v.scene;
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    const std::size_t n = arm.links.size();
    for (std::size_t j = 0; j < n; ++j) {
      const double q = std::lerp(a.arms[i][j], b.arms[i][j], t);
      // limits as within_joint_limits reads them: NaN fails too
      if (j < arm.limits.size() && arm.limits[j].limited &&
          !(arm.limits[j].lo <= q && q <= arm.limits[j].hi)) {
        return false;
      }
      s.q[i][j] = q;
    }
    forward_kinematics(arm, std::span<const double>(s.q[i].data(), n), s.points[i]);
  }
  s.object.x = std::lerp(a.object.x, b.object.x, t);
  s.object.y = std::lerp(a.object.y, b.object.y, t);
  s.object.theta = std::lerp(a.object.theta, b.object.theta, t);
  return check_collision(v.model, s.points, s.object).free;
}

// Samples k = 1 .. n-1 of n, coarse to fine: every k is h * odd for one power of two h, so the
// levels h = 2^m, ..., 2, 1 visit each once, the middle first.
bool interior_free(const Validity& v, const Config& a, const Config& b, long n) {
  Sample s;
  long top = 1;
  while (top < n) top *= 2;
  for (long h = top; h >= 1; h /= 2) {
    for (long k = h; k < n; k += 2 * h) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      if (!sample_free(v, a, b, t, s)) return false;
    }
  }
  return true;
}

}  // namespace

double motion_steps_unbounded(const Scene& scene, const Config& a, const Config& b,
                              const SamplingSettings& sampling) {
  double joint = 0.0;   // rad, largest joint change
  double travel = 0.0;  // m, bound on the travel of any point
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    double turn = 0.0;  // rad, bound on the turn of the current link's absolute angle
    double arm_travel = 0.0;
    for (std::size_t m = 0; m < arm.links.size(); ++m) {
      const double dq = std::abs(b.arms[i][m] - a.arms[i][m]);
      joint = std::max(joint, dq);
      turn += dq;
      arm_travel += arm.links[m] * turn;
    }
    travel = std::max(travel, arm_travel);
  }
  const Bar& bar = scene.object;
  const double bar_reach =
      std::max({0.5 * bar.length, bar.grasp_points[0].norm(), bar.grasp_points[1].norm()});
  // sqrt rather than std::hypot, whose rounding differs between libms (native and wasm)
  const double dx = b.object.x - a.object.x;
  const double dy = b.object.y - a.object.y;
  const double bar_travel =
      std::sqrt(dx * dx + dy * dy) + std::abs(b.object.theta - a.object.theta) * bar_reach;
  travel = std::max(travel, bar_travel);
  // point travel <= sum_m l_m |dphi_m|, |dphi_m| <= sum_{j<=m} |dq_j|; bar: |dxy| + |dth| * reach
  const double travel_step = sampling.travel_step_fraction * scene.diagonal();
  return std::max(1.0, std::ceil(std::max(joint / sampling.joint_step_rad, travel / travel_step)));
}

long motion_steps(const Scene& scene, const Config& a, const Config& b,
                  const SamplingSettings& sampling) {
  const double n = motion_steps_unbounded(scene, a, b, sampling);
  // written so that NaN saturates too
  if (!(n <= static_cast<double>(kMaxMotionSteps))) return kMaxMotionSteps;
  return static_cast<long>(n);
}

Validity::Validity(const Scene& s, SamplingSettings sampling_settings)
    : scene(&s), model(make_collision_model(s)), sampling(sampling_settings) {
  assert(sampling.joint_step_rad > 0.0 && sampling.travel_step_fraction > 0.0);
}

bool Validity::is_free(const Config& c) const {
  return within_joint_limits(*scene, c) && check_collision(model, c).free;
}

bool Validity::is_motion_free(const Config& a, const Config& b) const {
  return is_free(a) && is_free(b) && is_interior_free(a, b);
}

bool Validity::is_interior_free(const Config& a, const Config& b) const {
  return interior_free(*this, a, b, motion_steps(*scene, a, b, sampling));
}

}  // namespace dualarm

#pragma once
/// The one validity seam of the planners: is this configuration free, is this straight motion
/// free. The path checker samples motions the same way.

#include "dualarm/collision.h"
#include "dualarm/scene.h"

namespace dualarm {

struct SamplingSettings {
  double joint_step_rad = 0.5 * kPi / 180.0;  // spec: at least every 0.5 degrees of any joint
  double travel_step_fraction = 0.001;        // and every 0.1 % of the workspace diagonal
};

/// Number of equal steps that sample the straight motion a -> b at the spec's density: a sound
/// upper bound on the travel of any point of any body, divided by the allowed step.
/// At least 1; saturates at kMaxMotionSteps.
long motion_steps(const Scene& scene, const Config& a, const Config& b,
                  const SamplingSettings& sampling = {});
/// The same count before it is made a long: not bounded, for callers that refuse a motion too
/// long to sample (the path checker).
double motion_steps_unbounded(const Scene& scene, const Config& a, const Config& b,
                              const SamplingSettings& sampling = {});

constexpr long kMaxMotionSteps = 1L << 40;

/// Configuration validity: collision model of the scene plus joint limits.
struct Validity {
  explicit Validity(const Scene& scene, SamplingSettings sampling = {});

  bool is_free(const Config& c) const;
  /// Samples a -> b at motion_steps density (both ends included), at t = k / n by std::lerp as
  /// the path checker does, so a motion accepted here is accepted there. The samples are tested
  /// coarse to fine (n/2 first), which finds a collision early; nothing is allocated.
  bool is_motion_free(const Config& a, const Config& b) const;
  /// The same without the two ends, for callers that have just tested them.
  bool is_interior_free(const Config& a, const Config& b) const;

  const Scene* scene;
  CollisionModel model;
  SamplingSettings sampling;
};

}  // namespace dualarm

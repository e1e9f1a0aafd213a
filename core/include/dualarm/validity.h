#pragma once
/// The one validity seam of the planners: is this configuration free, is this straight motion
/// free. The path checker samples motions the same way.

#include "dualarm/collision.h"
#include "dualarm/scene.h"

#include <limits>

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

/// A quarter of the largest long (about 2^61, or 2^29 where long has 32 bits, as in wasm), so
/// that sampling loops over the steps cannot overflow.
constexpr long kMaxMotionSteps = std::numeric_limits<long>::max() / 4;

/// What a search with the bar fixed (a transit) learns of a configuration of the arms.
struct ArmsProbe {
  bool free = false;       // is_free's verdict, given that the bar's pose is free
  double clearance = 0.0;  // m, arms above: their links' distance less their radii; else 0
};

/// Configuration validity: collision model of the scene plus joint limits.
struct Validity {
  explicit Validity(const Scene& scene, SamplingSettings sampling = {});

  bool is_free(const Config& c) const;
  /// Whether every sample of a -> b at motion_steps density (both ends included), taken at
  /// t = k / n by std::lerp as the path checker takes them, is free: a motion accepted here is
  /// accepted there. By bisection: a stretch between two samples is free when their clearances
  /// (each arm's to the scene and the bar, the arms' to each other, the bar's to the scene)
  /// exceed the travel of the bodies over it, else its middle sample is tested. When the bar
  /// moves, the last links' pairs with it (the grips, always in contact) are tested at every
  /// sample instead, coarse to fine (n/2 first); so is every pair when an end is past a stop.
  /// The same verdict as testing every sample. Nothing is allocated.
  bool is_motion_free(const Config& a, const Config& b) const;
  /// The same without the two ends, for callers that have just tested them.
  bool is_interior_free(const Config& a, const Config& b) const;

  /// is_free for a configuration whose bar pose is known free (the bar's own pairs are skipped):
  /// with the arms above, only the arms can meet, so their clearance decides; it is returned for
  /// proves_motion_free. Never free where is_free is not.
  ArmsProbe probe_arms(const Config& c) const;
  /// True when the straight motion a -> b between free ends, arms above and the bar fixed, is free
  /// because the clearances of its ends add up to more than the arms' travel (their distance falls
  /// at most by that travel); false means not proven. A motion proven free passes the sampling too.
  bool proves_motion_free(const Config& a, double clearance_a, const Config& b,
                          double clearance_b) const;

  const Scene* scene;
  CollisionModel model;
  SamplingSettings sampling;
};

}  // namespace dualarm

#pragma once
/// The one validity seam of the planners and the path checker: is this configuration free, is
/// this straight motion free over its whole length.

#include "dualarm/collision.h"
#include "dualarm/scene.h"

#include <array>
#include <functional>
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

/// How the proof of a straight motion ended.
enum class MotionVerdict {
  Free,       // proven free over the whole motion, not only at samples
  Collides,   // a configuration of the motion collides (MotionProof::t, pair)
  NotProven,  // neither: a stretch stayed unproven within the proof's bounds
  Stopped,    // the caller's keep_going said stop
};

/// The bounds of a motion's proof. What is not proven within them is refused, never accepted.
struct ProofSettings {
  // m: a stretch still unproven when its bodies travel less than this over it is refused (ten
  // times below the contact epsilon: only a graze of it ends there)
  double min_travel_m = 1e-10;
  // configurations whose clearances one motion's proof may compute; a motion that needs more
  // is refused (a planner takes it as blocked)
  long max_evaluations = 1L << 20;
  // m, clearance beyond the contact epsilon that a proven motion keeps all along: 0 for the path
  // checker; the planners keep a little (kPlannerProof), so that a plan stays valid when it is
  // resampled or re-interpolated with other rounding. A configuration of the motion with less,
  // but free, makes the verdict NotProven.
  double margin_m = 0.0;
};

/// The planners' proof: 1e-7 m of clearance, a hundred contact epsilons.
inline constexpr ProofSettings kPlannerProof{1e-10, 1L << 20, 1e-7};

/// The outcome of Validity::prove_motion.
struct MotionProof {
  MotionVerdict verdict = MotionVerdict::Free;
  double t = 0.0;            // Collides: where; NotProven: the unproven stretch's start
  double t_end = 0.0;        // NotProven: the stretch's end
  CollisionResult pair{};    // Collides: the colliding pair
  int group = -1;            // NotProven: the clearance left unproven (kClearanceNames)
  double clearance_m = 0.0;  // NotProven: its least value at the stretch's two ends
  long evaluations = 0;      // configurations whose clearances were computed
};

/// The clearances a proof bounds, as MotionProof::group numbers them.
inline constexpr std::array<const char*, 4> kClearanceNames{
    "the first arm against the wall, the obstacles and the bar",
    "the second arm against the wall, the obstacles and the bar", "the two arms",
    "the bar against the wall and the obstacles"};

/// What a search with the bar fixed (a transit) learns of a configuration of the arms.
struct ArmsProbe {
  bool free = false;       // is_free's verdict, given that the bar's pose is free
  double clearance = 0.0;  // m, arms above: their links' distance less their radii and epsilon
};

/// Configuration validity: collision model of the scene plus joint limits.
struct Validity {
  explicit Validity(const Scene& scene, SamplingSettings sampling = {}, ProofSettings proof = {});

  bool is_free(const Config& c) const;
  /// Whether the straight motion a -> b is free over its whole length, ends included: within the
  /// joint limits (the ends are, so every point between is) and proven free of collision by
  /// prove_motion. Nothing is allocated.
  bool is_motion_free(const Config& a, const Config& b) const;
  /// The same for callers that have just tested the two ends (their clearances are computed again,
  /// but not their joint limits' verdict on the whole).
  bool is_interior_free(const Config& a, const Config& b) const;

  /// The collision proof of the straight motion a -> b, ends included, by conservative
  /// advancement: each clearance of a configuration (each arm's to the wall, the obstacles and the
  /// bar, the arms' to each other, a moving bar's to the wall and the obstacles; all less the
  /// contact epsilon) falls at most by the travel of the bodies it involves, so a stretch whose
  /// end clearances add up to more than that travel is free; any other stretch is split at its
  /// middle, whose configuration is tested exactly when a clearance there is not positive. A
  /// stretch left unproven below ProofSettings::min_travel_m, or past max_evaluations, makes the
  /// verdict NotProven. Deterministic (dyadic t, a fixed order). `keep_going`, when given, is
  /// asked every 256 evaluations. Joint limits are not tested here.
  MotionProof prove_motion(const Config& a, const Config& b,
                           const std::function<bool()>* keep_going = nullptr) const;

  /// is_free for a configuration whose bar pose is known free (the bar's own pairs are skipped):
  /// with the arms above, only the arms can meet, so their clearance decides; it is returned for
  /// proves_motion_free. Never free where is_free is not.
  ArmsProbe probe_arms(const Config& c) const;
  /// True when the straight motion a -> b between free ends, arms above and the bar fixed, is free
  /// because the clearances of its ends add up to more than the arms' travel (their distance falls
  /// at most by that travel); false means not proven. A motion proven here passes prove_motion.
  bool proves_motion_free(const Config& a, double clearance_a, const Config& b,
                          double clearance_b) const;

  const Scene* scene;
  CollisionModel model;
  SamplingSettings sampling;
  ProofSettings proof;
};

}  // namespace dualarm

#pragma once
// Certifying a timed segment: the path checker reads its samples as a plan, and where it objects
// the nearest corners' blends are narrowed, or the segment slowed for shorter chords. Internal to
// the core.

#include "dualarm/check.h"

#include "trajectory_sampling.h"

#include <cstddef>
#include <string>
#include <vector>

namespace dualarm::timing {

inline constexpr int kMaxLocalRelaxations = 24;  // rounds of narrowing near a violation per segment

// Halves the blends near each place of `at` along segment s's path (the nearest corners), or,
// once that has been done kMaxLocalRelaxations times, every blend of the segment. Where no blend
// is left near a place, the objection is to the straight chords the checker draws between two
// samples: with `may_slow` the segment is then slowed, which shortens them, a few times at most.
// Without that, a place with nothing to narrow halves every blend. False when nothing changed.
bool relax_blends(Run& run, std::size_t s, const std::vector<double>& at, bool may_slow);

// Where along segment s's path the violation is.
double violation_s(const SegmentTiming& tm, const Violation& v);

// A violation of the samples read as a plan: its waypoints are the segment's samples.
std::string violation_text(const Violation& v);

// The checker's violations of segment s's samples alone, read as a plan of that one segment (so
// that the rules of the start and the goal do not apply): every stretch, to relax them at once.
std::vector<Violation> segment_violations(const Run& run, std::size_t s);

}  // namespace dualarm::timing

#include "dualarm/transit.h"

#include "dualarm/geometry.h"
#include "dualarm/kinematics.h"
#include "dualarm/random.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace dualarm {
namespace {

// One tree: the moving joints of each node, flat, as the path takes them and within (-pi, pi] on
// the joints without stop (for the nearest-node scan), and each node's parent (-1 at the root).
struct Tree {
  std::size_t dims = 0;
  std::vector<double> q;
  std::vector<double> wrapped;
  std::vector<std::int32_t> parent;

  std::size_t size() const { return parent.size(); }
  const double* at(std::size_t k) const { return q.data() + k * dims; }
  const double* wrapped_at(std::size_t k) const { return wrapped.data() + k * dims; }
  void add(const double* v, std::int32_t p, const std::vector<TransitJoint>& joints) {
    q.insert(q.end(), v, v + dims);
    for (std::size_t j = 0; j < dims; ++j) {
      wrapped.push_back(joints[j].limited ? v[j] : wrap_angle(v[j]));
    }
    parent.push_back(p);
  }
  // The nodes from the root to node k, each a copy of its joints.
  std::vector<std::vector<double>> branch(std::size_t k) const {
    std::vector<std::vector<double>> out;
    for (auto n = static_cast<std::int32_t>(k); n >= 0; n = parent[static_cast<std::size_t>(n)]) {
      out.emplace_back(at(static_cast<std::size_t>(n)), at(static_cast<std::size_t>(n)) + dims);
    }
    std::reverse(out.begin(), out.end());
    return out;
  }
};

enum class Grow { Trapped, Advanced, Reached };

// A difference of two angles within (-pi, pi], within (-pi, pi] again.
inline double folded(double e) {
  if (e > kPi) return e - kTwoPi;
  if (e < -kPi) return e + kTwoPi;
  return e;
}

// One answer of the strategy: the problem's moving joints, the two trees and the draws.
class Rrt {
 public:
  Rrt(const TransitProblem& problem, const RrtSettings& settings, std::uint64_t seed);
  bool solve(PlanContext& context, TransitResult& result);

 private:
  // b - a on joint j: on a joint without stop, the short way round.
  double difference(std::size_t j, double a, double b) const {
    const double d = b - a;
    return joints_[j].limited ? d : wrap_angle(d);
  }
  double distance2(const double* a, const double* b) const;
  std::size_t nearest(const Tree& t, const double* v) const;
  void sample(std::vector<double>& out);
  // From `a` towards `target`, at most the range; true when `target` is reached.
  bool steer(const double* a, const double* target, std::vector<double>& out) const;
  bool motion_free(const double* a, const double* b);
  Grow extend(Tree& t, const double* target);
  Grow connect(Tree& t, const double* target);
  std::vector<Config> joined(const Tree& from_tree, const Tree& to_tree, std::size_t a,
                             std::size_t b) const;
  bool shortcut(std::vector<Config>& path) const;
  void shorten(std::vector<Config>& path, PlanContext& context);
  Config config_of(const std::vector<double>& v) const;

  const TransitProblem& problem_;
  const std::vector<TransitJoint>& joints_;
  RrtSettings settings_;
  Random rng_;
  double range_ = 0.0;
  Tree start_;
  Tree goal_;
  std::vector<double> scratch_;
  std::vector<double> target_wrapped_;
  Config a_;
  Config b_;
};

Rrt::Rrt(const TransitProblem& problem, const RrtSettings& settings, std::uint64_t seed)
    : problem_(problem),
      joints_(problem.joints),
      settings_(settings),
      rng_(seed),
      a_(problem.from),
      b_(problem.from) {
  const std::size_t m = joints_.size();
  double extent2 = 0.0;
  std::vector<double> from(m);
  std::vector<double> to(m);
  for (std::size_t j = 0; j < m; ++j) {
    const TransitJoint& g = joints_[j];
    const double span = g.limited ? g.hi - g.lo : kPi;
    extent2 += span * span;
    from[j] = g.from;
    to[j] = g.to;
  }
  range_ = settings.range_fraction * std::sqrt(extent2);
  start_.dims = m;
  goal_.dims = m;
  start_.add(from.data(), -1, joints_);
  goal_.add(to.data(), -1, joints_);
}

double Rrt::distance2(const double* a, const double* b) const {
  double sum = 0.0;
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const double d = difference(j, a[j], b[j]);
    sum += d * d;
  }
  return sum;
}

// Over the wrapped values: v within (-pi, pi] on the joints without stop, so that a difference
// there is within two turns and folds by one comparison (a limited joint's does not fold).
std::size_t Rrt::nearest(const Tree& t, const double* v) const {
  const std::size_t m = joints_.size();
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double* w = t.wrapped_at(k);
    double d = 0.0;
    for (std::size_t j = 0; j < m; ++j) {
      const double e = joints_[j].limited ? v[j] - w[j] : folded(v[j] - w[j]);
      d += e * e;
    }
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

void Rrt::sample(std::vector<double>& out) {
  out.resize(joints_.size());
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const TransitJoint& g = joints_[j];
    const double u = rng_.unit();
    out[j] = g.limited ? g.lo + u * (g.hi - g.lo) : -kPi + u * kTwoPi;
  }
}

bool Rrt::steer(const double* a, const double* target, std::vector<double>& out) const {
  const double d = std::sqrt(distance2(a, target));
  const bool reached = d <= range_;
  const double f = reached ? 1.0 : range_ / d;
  out.resize(joints_.size());
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    out[j] = a[j] + f * difference(j, a[j], target[j]);
  }
  return reached;
}

Config Rrt::config_of(const std::vector<double>& v) const {
  Config c = problem_.from;
  for (std::size_t j = 0; j < joints_.size(); ++j) c.arms[joints_[j].arm][joints_[j].index] = v[j];
  return c;
}

bool Rrt::motion_free(const double* a, const double* b) {
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    a_.arms[joints_[j].arm][joints_[j].index] = a[j];
    b_.arms[joints_[j].arm][joints_[j].index] = b[j];
  }
  // `a` is a node of a tree, free already: its end is not tested again
  return problem_.validity.is_free(b_) && problem_.validity.is_interior_free(a_, b_);
}

Grow Rrt::extend(Tree& t, const double* target) {
  std::vector<double>& w = target_wrapped_;
  w.assign(target, target + joints_.size());
  for (std::size_t j = 0; j < w.size(); ++j) {
    if (!joints_[j].limited) w[j] = wrap_angle(w[j]);
  }
  const std::size_t near = nearest(t, w.data());
  const bool reached = steer(t.at(near), target, scratch_);
  if (!motion_free(t.at(near), scratch_.data())) return Grow::Trapped;
  t.add(scratch_.data(), static_cast<std::int32_t>(near), joints_);
  return reached ? Grow::Reached : Grow::Advanced;
}

Grow Rrt::connect(Tree& t, const double* target) {
  Grow g = Grow::Advanced;
  while (g == Grow::Advanced) g = extend(t, target);
  return g;
}

// The path from the start's root through node a of the start tree and node b of the goal tree
// (the same joints, but for whole turns) to the goal's root, each of the goal tree's nodes moved
// by those whole turns.
std::vector<Config> Rrt::joined(const Tree& from_tree, const Tree& to_tree, std::size_t a,
                                std::size_t b) const {
  std::vector<std::vector<double>> nodes = from_tree.branch(a);
  std::vector<std::vector<double>> back = to_tree.branch(b);
  std::reverse(back.begin(), back.end());
  std::vector<double> turns(joints_.size(), 0.0);
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    if (!joints_[j].limited) {
      turns[j] = kTwoPi * std::round((nodes.back()[j] - back.front()[j]) / kTwoPi);
    }
  }
  for (std::vector<double>& v : back) {
    for (std::size_t j = 0; j < joints_.size(); ++j) v[j] += turns[j];
  }
  nodes.insert(nodes.end(), back.begin(), back.end());
  std::vector<Config> path;
  for (const std::vector<double>& v : nodes) path.push_back(config_of(v));
  return path;
}

// Greedy shortcuts: from each waypoint the farthest later one its straight motion reaches. Every
// motion of the result is proven here, the junction of the trees included.
bool Rrt::shortcut(std::vector<Config>& path) const {
  const Validity& v = problem_.validity;
  std::vector<Config> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !v.is_motion_free(path[i], path[j])) --j;
    if (j == i + 1 && !v.is_motion_free(path[i], path[j])) return false;
    out.push_back(path[j]);
    i = j;
  }
  path = std::move(out);
  return true;
}

// The configuration at fraction f of the straight motion a -> b.
Config between(const Config& a, const Config& b, double f) {
  Config c = a;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t k = 0; k < c.arms[i].size(); ++k) {
      c.arms[i][k] = a.arms[i][k] + f * (b.arms[i][k] - a.arms[i][k]);
    }
  }
  return c;
}

// Random partial shortcuts: two points drawn on two motions of the path are joined straight when
// that is shorter in joint travel and its three motions are proven free.
void Rrt::shorten(std::vector<Config>& path, PlanContext& context) {
  const Validity& v = problem_.validity;
  for (int t = 0; t < settings_.shortcut_trials && path.size() > 2; ++t) {
    if (!context.keep_going(1.0, "transit")) return;
    const auto m = path.size() - 1;  // motions
    auto s1 = static_cast<std::size_t>(rng_.below(m));
    auto s2 = static_cast<std::size_t>(rng_.below(m));
    if (s1 == s2) continue;
    if (s1 > s2) std::swap(s1, s2);
    const double f1 = rng_.unit();
    const double f2 = rng_.unit();
    Config c1 = between(path[s1], path[s1 + 1], f1);
    Config c2 = between(path[s2], path[s2 + 1], f2);
    double before = joint_travel(c1, path[s1 + 1]) + joint_travel(path[s2], c2);
    for (std::size_t w = s1 + 1; w < s2; ++w) before += joint_travel(path[w], path[w + 1]);
    if (joint_travel(c1, c2) >= before) continue;
    if (!v.is_motion_free(c1, c2) || !v.is_motion_free(path[s1], c1) ||
        !v.is_motion_free(c2, path[s2 + 1])) {
      continue;
    }
    path.erase(path.begin() + static_cast<std::ptrdiff_t>(s1) + 1,
               path.begin() + static_cast<std::ptrdiff_t>(s2) + 1);
    const auto at = path.begin() + static_cast<std::ptrdiff_t>(s1) + 1;
    path.insert(at, {std::move(c1), std::move(c2)});
  }
}

bool Rrt::solve(PlanContext& context, TransitResult& result) {
  std::vector<double> x;
  Tree* ta = &start_;
  Tree* tb = &goal_;
  bool found = false;
  long samples = 0;
  const double budget = static_cast<double>(std::max(settings_.max_samples, 1L));
  while (samples < settings_.max_samples) {
    if (!context.keep_going(static_cast<double>(samples) / budget, "transit")) break;
    ++samples;
    sample(x);
    if (extend(*ta, x.data()) != Grow::Trapped) {
      const std::size_t added = ta->size() - 1;
      if (connect(*tb, ta->at(added)) == Grow::Reached) {
        found = true;
        break;
      }
    }
    std::swap(ta, tb);
  }
  result.expanded += static_cast<long>(start_.size() + goal_.size());
  if (!found) return false;
  const bool from_start = ta == &start_;
  const std::size_t a = (from_start ? start_ : goal_).size() - 1;
  const std::size_t b = (from_start ? goal_ : start_).size() - 1;
  std::vector<Config> path = from_start ? joined(start_, goal_, a, b) : joined(start_, goal_, b, a);
  if (!shortcut(path)) return false;
  shorten(path, context);
  result.waypoints = std::move(path);
  return true;
}

}  // namespace

bool rrt_transit(const TransitProblem& problem, const RrtSettings& settings, std::uint64_t seed,
                 PlanContext& context, TransitResult& result) {
  assert(settings.range_fraction > 0.0);
  if (problem.joints.empty()) return false;
  // the trees grow from free nodes only (the door asks a strategy with both ends free)
  if (!problem.validity.is_free(problem.from) || !problem.validity.is_free(problem.to))
    return false;
  Rrt rrt(problem, settings, seed);
  return rrt.solve(context, result);
}

TransitStrategy rrt_strategy(std::uint64_t seed, const RrtSettings& settings) {
  return
      [seed, settings](const TransitProblem& problem, PlanContext& context, TransitResult& result) {
        return rrt_transit(problem, settings, seed, context, result);
      };
}

}  // namespace dualarm

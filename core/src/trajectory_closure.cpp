#include "trajectory_closure.h"

#include "dualarm/detmath.h"
#include "dualarm/kinematics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace dualarm::timing {
namespace {

constexpr int kProjectionSteps = 30;              // Gauss-Newton steps of the re-projection
constexpr double kProjectionTolFraction = 1e-12;  // of the workspace diagonal
constexpr double kMaxProjectionStepRad = 0.5;     // a larger correction jumps branches: failure

// Solves the 4 x 4 system m w = r by Gaussian elimination with partial pivoting (plain loops, so
// that every build rounds alike). False when m is singular.
bool solve4(std::array<std::array<double, 4>, 4> m, std::array<double, 4> r,
            std::array<double, 4>& w) {
  for (std::size_t c = 0; c < 4; ++c) {
    std::size_t p = c;
    for (std::size_t i = c + 1; i < 4; ++i) {
      if (std::abs(m[i][c]) > std::abs(m[p][c])) p = i;
    }
    if (!(std::abs(m[p][c]) > 0.0)) return false;
    std::swap(m[p], m[c]);
    std::swap(r[p], r[c]);
    for (std::size_t i = c + 1; i < 4; ++i) {
      const double f = m[i][c] / m[c][c];
      for (std::size_t k = c; k < 4; ++k) m[i][k] -= f * m[c][k];
      r[i] -= f * r[c];
    }
  }
  for (std::size_t c = 4; c-- > 0;) {
    double v = r[c];
    for (std::size_t k = c + 1; k < 4; ++k) v -= m[c][k] * w[k];
    w[c] = v / m[c][c];
  }
  return true;
}

// The first joint of c beyond its stop, as {arm, joint}, or {-1, -1}.
std::pair<int, int> joint_beyond_limit(const Scene& scene, const Config& c) {
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    for (std::size_t j = 0; j < arm.limits.size() && j < c.arms[i].size(); ++j) {
      const JointLimit& l = arm.limits[j];
      if (l.limited && !(l.lo <= c.arms[i][j] && c.arms[i][j] <= l.hi)) {
        return {static_cast<int>(i), static_cast<int>(j)};
      }
    }
  }
  return {-1, -1};
}

// The closure's residual (each effector minus its grasp point) and its Jacobian: per arm the
// joints' columns (zero for a frozen joint), and for the bar (x, y, theta) the columns -1, -1 and
// -dg/dtheta.
struct ChainJacobian {
  std::array<double, 4> f{};
  std::array<std::array<double, kMaxLinks>, 2> jx{};
  std::array<std::array<double, kMaxLinks>, 2> jy{};
  std::array<Vec2, 2> dg_dtheta{};
  double worst = 0.0;  // the larger effector's distance to its grasp point
};

ChainJacobian chain_jacobian(const Scene& scene, const Config& c, std::array<int, 2> pairing,
                             const Frozen& frozen) {
  ChainJacobian j;
  const Bar& bar = scene.object;
  double st = 0.0;
  double ct = 0.0;
  dm::sincos(c.object.theta, st, ct);
  for (std::size_t i = 0; i < 2; ++i) {
    const Arm& arm = scene.arms[i];
    const ArmPoints pts = forward_kinematics(arm, c.arms[i]);
    const int g = pairing[i];
    const Vec2 e = pts.effector() - grasp_point(bar, c.object, g, st, ct);
    j.f[2 * i] = e.x();
    j.f[2 * i + 1] = e.y();
    j.worst = std::max(j.worst, e.norm());
    const Vec2& gp = bar.grasp_points[static_cast<std::size_t>(g)];
    j.dg_dtheta[i] = Vec2{-st * gp.x() - ct * gp.y(), ct * gp.x() - st * gp.y()};
    // d effector / d q_m = sum over links k >= m of l_k (-sin phi_k, cos phi_k)
    double phi = 0.0;
    const std::size_t n = arm.links.size();
    for (std::size_t k = 0; k < n; ++k) {
      phi += c.arms[i][k];
      double s = 0.0;
      double co = 0.0;
      dm::sincos(phi, s, co);
      j.jx[i][k] = -arm.links[k] * s;
      j.jy[i][k] = arm.links[k] * co;
    }
    for (std::size_t k = n - 1; k-- > 0;) {
      j.jx[i][k] += j.jx[i][k + 1];
      j.jy[i][k] += j.jy[i][k + 1];
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (frozen[i][k]) j.jx[i][k] = j.jy[i][k] = 0.0;
    }
  }
  return j;
}

// J J^T; the arms' rows meet only through the bar's columns.
std::array<std::array<double, 4>, 4> chain_gram(const Scene& scene, const ChainJacobian& j,
                                                bool bar_free) {
  std::array<std::array<double, 4>, 4> m{};
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t k = 0; k < scene.arms[i].links.size(); ++k) {
      const double a[2] = {j.jx[i][k], j.jy[i][k]};
      for (std::size_t r = 0; r < 2; ++r) {
        for (std::size_t q = 0; q < 2; ++q) m[2 * i + r][2 * i + q] += a[r] * a[q];
      }
    }
  }
  for (std::size_t i = 0; i < 2 && bar_free; ++i) {
    for (std::size_t h = 0; h < 2; ++h) {
      const double bi[3][2] = {
          {-1.0, 0.0}, {0.0, -1.0}, {-j.dg_dtheta[i].x(), -j.dg_dtheta[i].y()}};
      const double bh[3][2] = {
          {-1.0, 0.0}, {0.0, -1.0}, {-j.dg_dtheta[h].x(), -j.dg_dtheta[h].y()}};
      for (std::size_t v = 0; v < 3; ++v) {
        for (std::size_t r = 0; r < 2; ++r) {
          for (std::size_t q = 0; q < 2; ++q) m[2 * i + r][2 * h + q] += bi[v][r] * bh[v][q];
        }
      }
    }
  }
  return m;
}

// J^T w added to the path vector d (arm 0's joints, arm 1's, the bar's x, y, theta), times k.
void add_jacobian_transpose(const Scene& scene, const ChainJacobian& j,
                            const std::array<double, 4>& w, bool bar_free, double k, Vec& d) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t m = 0; m < scene.arms[i].links.size(); ++m, ++at) {
      d[at] += k * (j.jx[i][m] * w[2 * i] + j.jy[i][m] * w[2 * i + 1]);
    }
  }
  if (!bar_free) return;
  double bx = 0.0;
  double by = 0.0;
  double bt = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    bx -= w[2 * i];
    by -= w[2 * i + 1];
    bt -= j.dg_dtheta[i].x() * w[2 * i] + j.dg_dtheta[i].y() * w[2 * i + 1];
  }
  d[at] += k * bx;
  d[at + 1] += k * by;
  d[at + 2] += k * bt;
}

// The closed chain onto its grasp points with the joints in `frozen` held: min-norm Gauss-Newton
// over the other joints of both arms and, when bar_free, the bar's pose together (4 equations),
// for when a joint stop leaves an arm too few joints of its own (a 2-link arm has none to spare).
bool project_chain(const Scene& scene, Config& c, std::array<int, 2> pairing, const Frozen& frozen,
                   bool bar_free, double tol) {
  Vec d;
  for (int step = 0; step <= kProjectionSteps; ++step) {
    const ChainJacobian j = chain_jacobian(scene, c, pairing, frozen);
    if (j.worst <= tol) return true;
    if (step == kProjectionSteps) break;
    std::array<double, 4> w{};
    if (!solve4(chain_gram(scene, j, bar_free), j.f, w)) return false;
    // the step -J^T (J J^T)^-1 f
    d.assign(to_vec(c).size(), 0.0);
    add_jacobian_transpose(scene, j, w, bar_free, -1.0, d);
    double largest = 0.0;
    for (double v : d) largest = std::max(largest, std::abs(v));
    if (!(largest <= kMaxProjectionStepRad)) return false;
    Vec q = to_vec(c);
    for (std::size_t k = 0; k < q.size(); ++k) q[k] += d[k];
    from_vec(q, c);
  }
  return false;
}

// Both arms of c onto their grasp points. A joint the correction pushes past its stop is held on
// it, the other joints making up for it (the closure's exact solution may lie a hair beyond a stop
// that the plan touches).
bool project_with(const Scene& scene, Config& c, std::array<int, 2> pairing, bool bar_free,
                  Frozen& frozen) {
  const double tol = kProjectionTolFraction * scene.diagonal();
  frozen = {};
  if (!project_chain(scene, c, pairing, frozen, bar_free, tol)) return false;
  for (int round = 0; round < 2 * kMaxLinks; ++round) {
    const auto [arm, joint] = joint_beyond_limit(scene, c);
    if (arm < 0) return true;
    const auto i = static_cast<std::size_t>(arm);
    const auto j = static_cast<std::size_t>(joint);
    const JointLimit& l = scene.arms[i].limits[j];
    c.arms[i][j] = c.arms[i][j] < l.lo ? l.lo : l.hi;
    frozen[i][j] = true;
    if (!project_chain(scene, c, pairing, frozen, bar_free, tol)) return false;
  }
  return false;
}

}  // namespace

void project_velocity(const Scene& scene, const Config& c, std::array<int, 2> pairing,
                      const Frozen& frozen, Vec& v) {
  const ChainJacobian j = chain_jacobian(scene, c, pairing, frozen);
  std::size_t at = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t m = 0; m < scene.arms[i].links.size(); ++m, ++at) {
      if (frozen[i][m]) v[at] = 0.0;
    }
  }
  // J v
  std::array<double, 4> r{};
  at = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t m = 0; m < scene.arms[i].links.size(); ++m, ++at) {
      r[2 * i] += j.jx[i][m] * v[at];
      r[2 * i + 1] += j.jy[i][m] * v[at];
    }
  }
  for (std::size_t i = 0; i < 2; ++i) {
    r[2 * i] -= v[at] + j.dg_dtheta[i].x() * v[at + 2];
    r[2 * i + 1] -= v[at + 1] + j.dg_dtheta[i].y() * v[at + 2];
  }
  std::array<double, 4> w{};
  if (!solve4(chain_gram(scene, j, true), r, w)) return;
  add_jacobian_transpose(scene, j, w, true, -1.0, v);
}

bool project_config(const Scene& scene, Config& c, std::array<int, 2> pairing, Frozen& frozen,
                    bool hold_bar_first) {
  const Config start = c;
  if (hold_bar_first && project_with(scene, c, pairing, false, frozen)) return true;
  c = start;
  return project_with(scene, c, pairing, true, frozen);
}

}  // namespace dualarm::timing

#include "unfold/outline_truing.h"

#include "unfold/pattern_figures.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace sf {
namespace {

// Outline edge stiffness against the triangles' cotangent weights (about 0.3 to 1 each): an
// outline edge keeps about 1e-5 of the strain the piece would give it (the boot: 11 % before,
// 0.02 % after), far inside the 0.5 % a seam's two sides may differ by. It also holds the
// outline's directions firmly from one iteration to the next, which a softer outline (1e3) did
// not: its boundary buckled and turned triangles over.
constexpr double kOutlineWeight = 1e5;
// ARAP's iterations creep: by the 20th the five examples' area errors and edge p95 are within
// 0.1 % of themselves at the 100th (the purse's 19.96 % against 19.85 %), and their seams within
// 0.001 mm, at two thirds of the unfolding's time.
constexpr int kMaxIterations = 20;
// Stop when no vertex moved more than this share of the pattern's size in an iteration.
constexpr double kStepTolerance = 1e-7;
// A global step that would turn a triangle over or close the outline over itself is halved
// until it does neither, at most this many times (to 1/1024 of it); failing that, truing stops.
constexpr int kMaxHalvings = 10;

struct Edge {
  int i, j;
  double weight;
  Eigen::Vector2d rest;  // p_i - p_j in the triangle's isometric plane (for outline edges: unused)
  double length = 0;     // 3D length (outline edges)
};

// Each triangle laid isometrically in its own plane, counter-clockwise: corner 0 at the origin,
// corner 1 on the x axis.
std::array<Eigen::Vector2d, 3> isometricTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = b - a, w = c - a;
  const double lu = u.norm();
  const double x = lu > 0 ? u.dot(w) / lu : 0.0, y = lu > 0 ? u.cross(w).norm() / lu : 0.0;
  return {Eigen::Vector2d::Zero(), Eigen::Vector2d(lu, 0), Eigen::Vector2d(x, y)};
}

double cotangent(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double cross = std::abs(a.x() * b.y() - a.y() * b.x());
  return a.dot(b) / std::max(cross, 1e-12 * a.norm() * b.norm() + 1e-300);
}

double lengthError(const std::vector<Edge>& outline, const Eigen::MatrixX2d& uv) {
  double worst = 0;
  for (const Edge& e : outline)
    if (e.length > 0) worst = std::max(worst, std::abs((uv.row(e.i) - uv.row(e.j)).norm() / e.length - 1));
  return worst;
}

// The rotation closest to a 2x2 matrix (Frobenius norm): the angle maximizing tr(R^T M).
Eigen::Matrix2d closestRotation(const Eigen::Matrix2d& M) {
  const double angle = std::atan2(M(1, 0) - M(0, 1), M(0, 0) + M(1, 1));
  Eigen::Matrix2d R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return R;
}

// A pattern triangle under this share of its 3D area is squeezed flat.
constexpr double kSqueezedShare = 0.01;
constexpr int kRelaxRounds = 50;

// The outline held, each inner vertex of a squeezed triangle moves toward the middle of its
// neighbours (all the way, half or a quarter) where that leaves every triangle around it
// counter-clockwise and its worst area share better: truing holds the sewn outline stiffly,
// and where the piece cannot take those lengths it squeezes a triangle near a slit's end or
// an obtuse one flat (a 2k boot's 156-degree triangle went to 2e-5 of its area, and the
// piece's L2 stretch read 78). The outline, and with it every seam length, stays as trued.
void relaxSqueezedTriangles(const std::vector<std::array<Eigen::Vector2d, 3>>& rest, const Eigen::MatrixX3i& F,
                            const std::vector<std::vector<int>>& loops, Eigen::MatrixX2d& uv) {
  const auto n = static_cast<size_t>(uv.rows());
  std::vector<char> outline(n, 0);
  for (const auto& loop : loops)
    for (int v : loop) outline[static_cast<size_t>(v)] = 1;
  std::vector<std::vector<int>> faces_of(n), neighbours(n);
  for (Eigen::Index t = 0; t < F.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<size_t>(F(t, k));
      faces_of[v].push_back(static_cast<int>(t));
      for (int j : {F(t, (k + 1) % 3), F(t, (k + 2) % 3)})
        if (std::find(neighbours[v].begin(), neighbours[v].end(), j) == neighbours[v].end()) neighbours[v].push_back(j);
    }
  auto share = [&](int t) {  // pattern area over 3D area
    const auto& p = rest[static_cast<size_t>(t)];
    return signedArea(uv, F(t, 0), F(t, 1), F(t, 2)) / (0.5 * p[1].x() * p[2].y());
  };
  auto worstAround = [&](size_t v) {
    double worst = 1e300;
    for (int t : faces_of[v]) worst = std::min(worst, share(t));
    return worst;
  };
  for (int round = 0; round < kRelaxRounds; ++round) {
    bool moved = false;
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
      if (rest[static_cast<size_t>(t)][2].y() <= 0 || share(static_cast<int>(t)) >= kSqueezedShare) continue;
      for (int k = 0; k < 3; ++k) {
        const auto v = static_cast<size_t>(F(t, k));
        if (outline[v]) continue;
        Eigen::RowVector2d middle = Eigen::RowVector2d::Zero();
        for (int j : neighbours[v]) middle += uv.row(j);
        middle /= static_cast<double>(neighbours[v].size());
        const Eigen::RowVector2d from = uv.row(static_cast<Eigen::Index>(v));
        const double before = worstAround(v);
        for (double step : {1.0, 0.5, 0.25}) {
          uv.row(static_cast<Eigen::Index>(v)) = from + step * (middle - from);
          const double after = worstAround(v);
          if (after > 0 && after > before) {
            moved = true;
            break;
          }
          uv.row(static_cast<Eigen::Index>(v)) = from;
        }
      }
    }
    if (!moved) break;
  }
}

}  // namespace

OutlineTruing trueOutline(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const std::vector<std::vector<int>>& loops,
                          const std::vector<std::array<int, 2>>& sewn,
                          Eigen::MatrixX2d& uv) {
  OutlineTruing result;
  const auto n = static_cast<Eigen::Index>(uv.rows());
  std::vector<Edge> outline;
  for (const auto& [i, j] : sewn) outline.push_back({i, j, kOutlineWeight, Eigen::Vector2d::Zero(), (V.row(i) - V.row(j)).norm()});
  result.edges = static_cast<int>(outline.size());
  if (n == 0 || F.rows() == 0 || outline.empty()) return result;
  result.length_error_before = result.length_error_after = lengthError(outline, uv);

  // Per triangle: its isometric corners (for the local step) and its three edges with half the
  // cotangent of the opposite angle: sum over them of w |(u_i - u_j) - R (p_i - p_j)|^2 is the
  // triangle's area times |J - R|^2, J the Jacobian of its map to the pattern.
  std::vector<std::array<Eigen::Vector2d, 3>> rest(static_cast<size_t>(F.rows()));
  std::vector<Edge> edges;
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const auto p = isometricTriangle(V.row(F(t, 0)), V.row(F(t, 1)), V.row(F(t, 2)));
    rest[static_cast<size_t>(t)] = p;
    for (int k = 0; k < 3; ++k) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;  // the edge opposite corner k
      const double w = 0.5 * cotangent(p[static_cast<size_t>(i)] - p[static_cast<size_t>(k)], p[static_cast<size_t>(j)] - p[static_cast<size_t>(k)]);
      edges.push_back({F(t, i), F(t, j), w, p[static_cast<size_t>(i)] - p[static_cast<size_t>(j)]});
    }
  }

  // The global step's matrix is the same every iteration: factor it once. Vertex 0 is tied to
  // its place (the energy does not see translations, so the tie costs nothing else).
  std::vector<Eigen::Triplet<double>> entries;
  auto couple = [&](int i, int j, double w) {
    entries.emplace_back(i, i, w);
    entries.emplace_back(j, j, w);
    entries.emplace_back(i, j, -w);
    entries.emplace_back(j, i, -w);
  };
  for (const Edge& e : edges) couple(e.i, e.j, e.weight);
  for (const Edge& e : outline) couple(e.i, e.j, e.weight);
  entries.emplace_back(0, 0, 1.0);
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(entries.begin(), entries.end());
  Eigen::CholmodSimplicialLLT<Eigen::SparseMatrix<double>> llt;
  llt.cholmod().print = 0;
  llt.compute(L);
  if (llt.info() != Eigen::Success) return result;

  const Eigen::RowVector2d anchor = uv.row(0);
  // One local/global iteration from x: each triangle's nearest rotation and each outline edge's
  // current direction, then the positions for them (NaN where the solve failed).
  auto globalStep = [&](const Eigen::MatrixX2d& x) -> Eigen::MatrixX2d {
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
      const auto& p = rest[static_cast<size_t>(t)];
      Eigen::Matrix2d U, D;
      U.col(0) = (x.row(F(t, 1)) - x.row(F(t, 0))).transpose();
      U.col(1) = (x.row(F(t, 2)) - x.row(F(t, 0))).transpose();
      D.col(0) = p[1] - p[0];
      D.col(1) = p[2] - p[0];
      if (std::abs(D.determinant()) <= 0) continue;  // a degenerate triangle: no rotation to fit
      const Eigen::Matrix2d R = closestRotation(U * D.inverse());
      for (int k = 0; k < 3; ++k) {
        const Edge& e = edges[static_cast<size_t>(3 * t + k)];
        const Eigen::RowVector2d target = e.weight * (R * e.rest).transpose();
        rhs.row(e.i) += target;
        rhs.row(e.j) -= target;
      }
    }
    for (const Edge& e : outline) {
      const Eigen::RowVector2d d = x.row(e.i) - x.row(e.j);
      if (d.norm() <= 0) continue;
      const Eigen::RowVector2d target = e.weight * e.length * d.normalized();
      rhs.row(e.i) += target;
      rhs.row(e.j) -= target;
    }
    rhs.row(0) += anchor;
    Eigen::MatrixX2d next = llt.solve(rhs);
    if (llt.info() != Eigen::Success) next.setConstant(std::numeric_limits<double>::quiet_NaN());
    return next;
  };
  const double size = (uv.colwise().maxCoeff() - uv.colwise().minCoeff()).norm();
  const int flips_before = flippedTriangles(F, uv);
  const bool crossed_before = outlinesCross(uv, loops);
  // A slit's sides trued shorter may close over each other (the doctor bag's did), and the stiff
  // outline can turn a triangle over on the way. Full steps go on through such iterates, and the
  // last valid one stands: every iterate is checked, the freehand bag's were valid only from the
  // 4th to the 7th. Where none is (a distorted piece whose first step turns a triangle: 15
  // generated designs), the refinement runs again with each step shortened until it is valid,
  // and stops where it can go no further. For fixed rotations the energy is a convex quadratic
  // minimized by the full step, so a shortened one still lowers it.
  auto valid = [&](const Eigen::MatrixX2d& x) { return flippedTriangles(F, x) <= flips_before && (crossed_before || !outlinesCross(x, loops)); };
  auto refine = [&](bool shorten, Eigen::MatrixX2d& best) {
    Eigen::MatrixX2d x = uv;
    int best_iterations = 0;
    for (int it = 0; it < kMaxIterations; ++it) {
      const Eigen::MatrixX2d next = globalStep(x);
      if (!next.allFinite()) break;
      Eigen::MatrixX2d trial = next;
      bool ok = valid(trial);
      double share = 1;
      for (int h = 0; shorten && h < kMaxHalvings && !ok; ++h) share /= 2, trial = x + share * (next - x), ok = valid(trial);
      if (shorten && !ok) break;
      const double step = (trial - x).rowwise().norm().maxCoeff();
      x = trial;
      if (ok) best = x, best_iterations = it + 1;
      if (step <= kStepTolerance * size) break;
    }
    return best_iterations;
  };
  Eigen::MatrixX2d best = uv;
  int iterations = refine(false, best);
  if (iterations == 0) iterations = refine(true, best);
  if (iterations == 0) return result;
  uv = best;
  relaxSqueezedTriangles(rest, F, loops, uv);
  result.iterations = iterations;
  result.length_error_after = lengthError(outline, uv);
  result.kept = true;
  return result;
}

}  // namespace sf

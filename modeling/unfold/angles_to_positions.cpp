#include "unfold/angles_to_positions.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>

#include <cmath>
#include <complex>
#include <vector>

namespace sf {
namespace {

// Two vertices far apart (pinning the ends of one edge skews the far side of the pattern).
std::pair<int, int> farPair(const Eigen::MatrixX3d& V) {
  auto farthest = [&](int from) {
    Eigen::Index best = 0;
    (V.rowwise() - V.row(from)).rowwise().squaredNorm().maxCoeff(&best);
    return static_cast<int>(best);
  };
  const int a = farthest(0);
  return {a, farthest(a)};
}

}  // namespace

std::optional<Eigen::MatrixX2d> positionsFromAngles(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                                    const Eigen::MatrixX3d& angles) {
  const int n = static_cast<int>(V.rows());
  if (n < 3 || F.rows() == 0) return std::nullopt;
  const auto [pa, pb] = farPair(V);
  if (pa == pb) return std::nullopt;
  // Unknowns: the position x + iy of every vertex but the two pinned ones, as complex numbers:
  // the relations below are complex-linear, and the complex least squares equals the real one
  // on (x, y) pairs at half the factorization's size.
  using Complex = std::complex<double>;
  std::vector<int> column(static_cast<size_t>(n), -1);
  int free_count = 0;
  for (int v = 0; v < n; ++v)
    if (v != pa && v != pb) column[static_cast<size_t>(v)] = free_count++;
  const Complex pinned[2] = {0.0, (V.row(pb) - V.row(pa)).norm()};
  auto pinIndex = [&](int v) { return v == pa ? 0 : 1; };

  // Each triangle, from each of its corners i (j, k the next ones): the law of sines gives
  // p_k - p_i = (sin a_j / sin a_k) (cos a_i + sqrt(-1) sin a_i) (p_j - p_i), one complex row.
  // A triangle's three rows involve its three vertices only: their part of the normal equations
  // (A^H A, A^H b) is summed per triangle, over the face's vertices F(f, 0..2).
  std::vector<Eigen::Triplet<Complex>> entries;
  entries.reserve(static_cast<size_t>(9 * F.rows()));
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(free_count);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    Eigen::Matrix3cd block = Eigen::Matrix3cd::Zero();
    Eigen::Vector3cd local_rhs = Eigen::Vector3cd::Zero();
    for (int c = 0; c < 3; ++c) {
      const Complex r = std::sin(angles(f, (c + 1) % 3)) / std::sin(angles(f, (c + 2) % 3)) * std::polar(1.0, angles(f, c));
      Eigen::RowVector3cd coeff;  // of the face's vertices 0, 1, 2
      coeff(c) = r - 1.0, coeff((c + 1) % 3) = -r, coeff((c + 2) % 3) = 1.0;
      Complex b = 0;
      for (int t = 0; t < 3; ++t)
        if (column[static_cast<size_t>(F(f, t))] < 0) b -= coeff(t) * pinned[pinIndex(F(f, t))];
      block += coeff.adjoint() * coeff;
      local_rhs += coeff.adjoint() * b;
    }
    for (int s = 0; s < 3; ++s) {
      const int row = column[static_cast<size_t>(F(f, s))];
      if (row < 0) continue;
      rhs(row) += local_rhs(s);
      for (int t = 0; t < 3; ++t)
        if (const int col = column[static_cast<size_t>(F(f, t))]; col >= 0) entries.emplace_back(row, col, block(s, t));
    }
  }
  Eigen::SparseMatrix<Complex> normal(free_count, free_count);
  normal.setFromTriplets(entries.begin(), entries.end());
  Eigen::CholmodSimplicialLLT<Eigen::SparseMatrix<Complex>> llt;
  llt.cholmod().print = 0;
  llt.compute(normal);
  if (llt.info() != Eigen::Success) return std::nullopt;
  const Eigen::VectorXcd x = llt.solve(rhs);
  if (llt.info() != Eigen::Success || !x.allFinite()) return std::nullopt;
  Eigen::MatrixX2d uv(n, 2);
  for (int v = 0; v < n; ++v) {
    const int col = column[static_cast<size_t>(v)];
    const Complex p = col >= 0 ? x(col) : pinned[pinIndex(v)];
    uv.row(v) = Eigen::RowVector2d(p.real(), p.imag());
  }
  scaleToLengths(V, F, uv);
  return uv;
}

void scaleToLengths(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, Eigen::MatrixX2d& uv) {
  double l2l3 = 0, l2l2 = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      const double l3 = (V.row(a) - V.row(b)).norm(), l2 = (uv.row(a) - uv.row(b)).norm();
      l2l3 += l2 * l3;
      l2l2 += l2 * l2;
    }
  if (l2l2 <= 0) return;
  const Eigen::RowVector2d origin = uv.row(0);
  uv = ((uv.rowwise() - origin) * (l2l3 / l2l2)).rowwise() + origin;
}

}  // namespace sf

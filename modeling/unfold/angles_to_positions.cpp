#include "unfold/angles_to_positions.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>

#include <cmath>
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
  // Unknowns: x and y of every vertex but the two pinned ones.
  std::vector<int> column(static_cast<size_t>(n), -1);
  int free_count = 0;
  for (int v = 0; v < n; ++v)
    if (v != pa && v != pb) column[static_cast<size_t>(v)] = free_count++;
  Eigen::Vector2d pinned[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d((V.row(pb) - V.row(pa)).norm(), 0.0)};
  auto pinIndex = [&](int v) { return v == pa ? 0 : 1; };

  // Each triangle, from each of its corners i (j, k the next ones): the law of sines gives
  // p_k - p_i = (sin a_j / sin a_k) R(a_i) (p_j - p_i), two linear rows.
  std::vector<Eigen::Triplet<double>> rows;
  std::vector<double> rhs;
  int row = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int i = F(f, c), j = F(f, (c + 1) % 3), k = F(f, (c + 2) % 3);
      const double ratio = std::sin(angles(f, (c + 1) % 3)) / std::sin(angles(f, (c + 2) % 3));
      const double co = ratio * std::cos(angles(f, c)), si = ratio * std::sin(angles(f, c));
      // x row: x_k - x_i - co (x_j - x_i) + si (y_j - y_i); y row: y_k - y_i - si (x_j - x_i) - co (y_j - y_i).
      const double cx[3][2] = {{co - 1, -si}, {-co, si}, {1, 0}};   // (x, y) coefficients of i, j, k
      const double cy[3][2] = {{si, co - 1}, {-si, -co}, {0, 1}};
      const int ids[3] = {i, j, k};
      for (const auto* coeff : {cx, cy}) {
        double b = 0;
        for (int t = 0; t < 3; ++t)
          for (int axis = 0; axis < 2; ++axis) {
            const int col = column[static_cast<size_t>(ids[t])];
            if (col >= 0) rows.emplace_back(row, 2 * col + axis, coeff[t][axis]);
            else b -= coeff[t][axis] * pinned[pinIndex(ids[t])](axis);
          }
        rhs.push_back(b);
        ++row;
      }
    }
  Eigen::SparseMatrix<double> A(row, 2 * free_count);
  A.setFromTriplets(rows.begin(), rows.end());
  const Eigen::Map<const Eigen::VectorXd> b(rhs.data(), row);
  const Eigen::SparseMatrix<double> normal = A.transpose() * A;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> llt;
  llt.cholmod().print = 0;
  llt.compute(normal);
  if (llt.info() != Eigen::Success) return std::nullopt;
  const Eigen::VectorXd x = llt.solve(A.transpose() * b);
  if (llt.info() != Eigen::Success || !x.allFinite()) return std::nullopt;
  Eigen::MatrixX2d uv(n, 2);
  for (int v = 0; v < n; ++v) {
    const int col = column[static_cast<size_t>(v)];
    uv.row(v) = col >= 0 ? Eigen::RowVector2d(x(2 * col), x(2 * col + 1)) : pinned[pinIndex(v)].transpose();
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

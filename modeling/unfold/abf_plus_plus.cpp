#include "unfold/abf_plus_plus.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Geometry>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sf {
namespace {

using Sparse = Eigen::SparseMatrix<double>;
using Triplet = Eigen::Triplet<double>;

// The optimal angles are kept within [1 deg, 179 deg] (as common ABF implementations do): a
// sliver's near-0 or near-pi 3D angle would otherwise get a near-infinite weight and a target
// at the edge of the feasible range, where the Newton steps stall.
constexpr double kMinOptimalAngle = M_PI / 180;

struct Wheel {
  std::vector<int> interior;  // interior vertex -> mesh vertex
  std::vector<int> row_of;    // mesh vertex -> interior index, or -1
};

Wheel interiorVertices(const Eigen::MatrixX3i& F, int n) {
  // Interior: every triangle of the fan (v, a, b) has a successor (v, b, c).
  std::vector<std::vector<std::pair<int, int>>> out(static_cast<size_t>(n));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) out[static_cast<size_t>(F(f, k))].push_back({F(f, (k + 1) % 3), F(f, (k + 2) % 3)});
  Wheel w;
  w.row_of.assign(static_cast<size_t>(n), -1);
  for (int v = 0; v < n; ++v) {
    const auto& fan = out[static_cast<size_t>(v)];
    if (fan.empty()) continue;
    bool closed = true;
    for (const auto& [a, b] : fan) {
      bool found = false;
      for (const auto& [c, d] : fan) found = found || c == b;
      closed = closed && found;
    }
    if (!closed) continue;
    w.row_of[static_cast<size_t>(v)] = static_cast<int>(w.interior.size());
    w.interior.push_back(v);
  }
  return w;
}

}  // namespace

Eigen::MatrixX3d cornerAngles(const Eigen::MatrixXd& V, const Eigen::MatrixX3i& F) {
  Eigen::MatrixX3d A(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero(), q = p, r = p;
      p.head(V.cols()) = V.row(F(f, k)).transpose();
      q.head(V.cols()) = V.row(F(f, (k + 1) % 3)).transpose();
      r.head(V.cols()) = V.row(F(f, (k + 2) % 3)).transpose();
      const Eigen::Vector3d u = q - p, w = r - p;
      A(f, k) = std::atan2(u.cross(w).norm(), u.dot(w));
    }
  return A;
}

AbfResult abfPlusPlus(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const AbfOptions& options) {
  const int n = static_cast<int>(V.rows());
  const Eigen::Index m = F.rows();
  const Eigen::Index na = 3 * m;  // angle variables, index 3 f + k
  const Wheel wheel = interiorVertices(F, n);
  const Eigen::Index ni = static_cast<Eigen::Index>(wheel.interior.size());

  // Optimal angles: the 3D ones, scaled to 2 pi around interior vertices; weights 1 / beta^2.
  Eigen::MatrixX3d angles3d = cornerAngles(V, F);
  Eigen::VectorXd beta(na), weight(na);
  std::vector<double> sum(static_cast<size_t>(n), 0.0);
  for (Eigen::Index f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k) sum[static_cast<size_t>(F(f, k))] += angles3d(f, k);
  for (Eigen::Index f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      double b = angles3d(f, k);
      // Only near-flat vertices are scaled: at a sharp cone or saddle (|defect| > 72 or 90 deg) the
      // scaled angles can reach pi, where the damped Newton steps stall; those keep their 3D angles.
      const double total = sum[static_cast<size_t>(v)];
      if (wheel.row_of[static_cast<size_t>(v)] >= 0 && total > 1.6 * M_PI && total < 2.5 * M_PI) b *= 2 * M_PI / total;
      b = std::clamp(b, kMinOptimalAngle, M_PI - kMinOptimalAngle);
      beta(3 * f + k) = b;
      weight(3 * f + k) = 1.0 / (b * b);
    }

  AbfResult result;
  Eigen::VectorXd alpha = beta;
  Eigen::VectorXd lambda_tri = Eigen::VectorXd::Zero(m), lambda2 = Eigen::VectorXd::Zero(2 * ni);
  const Eigen::VectorXd inv_hessian = (2.0 * weight).cwiseInverse();  // Lambda^-1, ABF++'s diagonal Hessian
  Eigen::CholmodSupernodalLLT<Sparse> llt;
  llt.cholmod().print = 0;
  bool analysed = false;

  for (int it = 0;; ++it) {
    // Constraints: C1 (triangle sums), C2 = [planarity; wheel], and J2.
    Eigen::VectorXd c1(m), c2 = Eigen::VectorXd::Zero(2 * ni);
    // Wheel: prod sin(next) - prod sin(prev) around each interior vertex (the product form keeps
    // the rows bounded where a sliver's angle nears 0, where the log form's cotangents blow up).
    Eigen::VectorXd log_next = Eigen::VectorXd::Zero(ni), log_prev = Eigen::VectorXd::Zero(ni);
    for (Eigen::Index f = 0; f < m; ++f)
      for (int k = 0; k < 3; ++k) {
        const int row = wheel.row_of[static_cast<size_t>(F(f, k))];
        if (row < 0) continue;
        log_next(row) += std::log(std::sin(alpha(3 * f + (k + 1) % 3)));
        log_prev(row) += std::log(std::sin(alpha(3 * f + (k + 2) % 3)));
      }
    std::vector<Triplet> j2;
    j2.reserve(static_cast<size_t>(9 * m));
    for (Eigen::Index f = 0; f < m; ++f) {
      c1(f) = alpha(3 * f) + alpha(3 * f + 1) + alpha(3 * f + 2) - M_PI;
      for (int k = 0; k < 3; ++k) {
        const int row = wheel.row_of[static_cast<size_t>(F(f, k))];
        if (row < 0) continue;
        const Eigen::Index a = 3 * f + k, next = 3 * f + (k + 1) % 3, prev = 3 * f + (k + 2) % 3;
        c2(row) += alpha(a);
        j2.emplace_back(row, a, 1.0);
        j2.emplace_back(ni + row, next, std::exp(log_next(row)) / std::tan(alpha(next)));
        j2.emplace_back(ni + row, prev, -std::exp(log_prev(row)) / std::tan(alpha(prev)));
      }
    }
    for (Eigen::Index r = 0; r < ni; ++r) c2(ni + r) = std::exp(log_next(r)) - std::exp(log_prev(r));
    for (Eigen::Index r = 0; r < ni; ++r) c2(r) -= 2 * M_PI;
    Sparse J2(2 * ni, na);
    J2.setFromTriplets(j2.begin(), j2.end());

    result.residual = std::max(c1.lpNorm<Eigen::Infinity>(), ni > 0 ? c2.lpNorm<Eigen::Infinity>() : 0.0);
    result.iterations = it;
    if (!std::isfinite(result.residual)) break;
    if (result.residual < options.tolerance) {
      result.converged = true;
      break;
    }
    if (it >= options.max_iterations) break;

    // b1 = -grad_alpha L; y = Lambda^-1 b1.
    Eigen::VectorXd grad = 2.0 * weight.cwiseProduct(alpha - beta) + J2.transpose() * lambda2;
    for (Eigen::Index f = 0; f < m; ++f)
      for (int k = 0; k < 3; ++k) grad(3 * f + k) += lambda_tri(f);
    const Eigen::VectorXd y = -inv_hessian.cwiseProduct(grad);
    // Per triangle D = J1 Lambda^-1 J1^T (a scalar) and P = Lambda^-1 - Lambda^-1 1 1^T Lambda^-1 / D.
    Eigen::VectorXd d(m), z(na);
    std::vector<Triplet> p;
    p.reserve(static_cast<size_t>(9 * m));
    for (Eigen::Index f = 0; f < m; ++f) {
      const auto h = inv_hessian.segment<3>(3 * f);
      d(f) = h.sum();
      const double q = (y.segment<3>(3 * f).sum() + c1(f)) / d(f);
      z.segment<3>(3 * f) = y.segment<3>(3 * f) - h * q;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) p.emplace_back(3 * f + a, 3 * f + b, (a == b ? h(a) : 0.0) - h(a) * h(b) / d(f));
    }
    Eigen::VectorXd dlambda2 = Eigen::VectorXd::Zero(2 * ni);
    if (ni > 0) {
      Sparse P(na, na);
      P.setFromTriplets(p.begin(), p.end());
      const Sparse J2P = J2 * P;
      const Sparse M = J2P * Sparse(J2.transpose());
      if (!analysed) {
        llt.analyzePattern(M);
        analysed = true;
      }
      llt.factorize(M);
      if (llt.info() != Eigen::Success) break;
      dlambda2 = llt.solve(J2 * z + c2);
      if (llt.info() != Eigen::Success || !dlambda2.allFinite()) break;
    }
    const Eigen::VectorXd u = inv_hessian.cwiseProduct(J2.transpose() * dlambda2);
    Eigen::VectorXd dalpha(na), dlambda1(m);
    for (Eigen::Index f = 0; f < m; ++f) {
      dlambda1(f) = (y.segment<3>(3 * f).sum() + c1(f) - u.segment<3>(3 * f).sum()) / d(f);
      dalpha.segment<3>(3 * f) = y.segment<3>(3 * f) - inv_hessian.segment<3>(3 * f) * dlambda1(f) - u.segment<3>(3 * f);
    }
    // Damped step: no angle may lose more than 90 % of its distance to 0 or to pi in one step,
    // so sin stays positive and the wheel constraint stays smooth on badly shaped triangles.
    double step = 1;
    for (Eigen::Index a = 0; a < na; ++a) {
      if (dalpha(a) < 0) step = std::min(step, 0.9 * alpha(a) / -dalpha(a));
      if (dalpha(a) > 0) step = std::min(step, 0.9 * (M_PI - alpha(a)) / dalpha(a));
    }
    alpha += step * dalpha;
    lambda_tri += step * dlambda1;
    lambda2 += step * dlambda2;
  }
  result.angles.resize(m, 3);
  for (Eigen::Index f = 0; f < m; ++f) result.angles.row(f) = alpha.segment<3>(3 * f).transpose();
  return result;
}

}  // namespace sf

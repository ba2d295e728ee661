#include "unfold/abf_plus_plus.h"

#include "unfold/panel_cut.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Geometry>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace sf {
namespace {

using Sparse = Eigen::SparseMatrix<double>;

// The optimal angles are kept within [1 deg, 179 deg] (as common ABF implementations do): a
// sliver's near-0 or near-pi 3D angle would otherwise get a near-infinite weight and a target
// at the edge of the feasible range, where the Newton steps stall.
constexpr double kMinOptimalAngle = M_PI / 180;

// A damped step shorter than this is a stall (see the Newton loop), and the angles a full step
// takes instead are kept this far (radians) inside (0, pi): clamped at 1 degree, like the
// optimal angles, two of the five corpus panels it rescues fell back to LSCM again.
constexpr double kStalledStep = 1e-2;
constexpr double kClampedAngle = 1e-3;

struct Wheel {
  std::vector<int> interior;  // interior vertex -> mesh vertex
  std::vector<int> row_of;    // mesh vertex -> interior index, or -1
};

Wheel interiorVertices(const Eigen::MatrixX3i& F, int n) {
  // Interior: in a triangle and on no boundary loop.
  std::vector<char> boundary(static_cast<size_t>(n), 0), used(static_cast<size_t>(n), 0);
  for (const auto& loop : boundaryLoops(F, n))
    for (int v : loop) boundary[static_cast<size_t>(v)] = 1;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) used[static_cast<size_t>(F(f, k))] = 1;
  Wheel w;
  w.row_of.assign(static_cast<size_t>(n), -1);
  for (int v = 0; v < n; ++v) {
    if (!used[static_cast<size_t>(v)] || boundary[static_cast<size_t>(v)]) continue;
    w.row_of[static_cast<size_t>(v)] = static_cast<int>(w.interior.size());
    w.interior.push_back(v);
  }
  return w;
}

// Solves M x = b by conjugate gradients preconditioned with the factorization of an earlier
// step's Newton matrix: near convergence M changes little between steps, and a few such iterations
// cost less than factoring M again. False if the residual has not fallen below tol |b| within
// max_iterations.
template <class Factor>
bool solveNearFactored(const Sparse& M, const Eigen::VectorXd& b, const Factor& factor, double tol, int max_iterations,
                       Eigen::VectorXd& x) {
  x = factor.solve(b);
  Eigen::VectorXd r = b - M * x;
  const double goal = tol * b.norm();
  Eigen::VectorXd z = factor.solve(r), p = z;
  double rz = r.dot(z);
  for (int it = 0; it < max_iterations && r.norm() > goal; ++it) {
    const Eigen::VectorXd Mp = M * p;
    const double step = rz / p.dot(Mp);
    x += step * p;
    r -= step * Mp;
    z = factor.solve(r);
    const double rz_next = r.dot(z);
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  return r.norm() <= goal && x.allFinite();
}

// The optimal angles beta (the 3D ones, scaled to 2 pi around near-flat interior vertices) and
// their weights 1 / beta^2, per angle variable 3 f + k.
struct OptimalAngles {
  Eigen::VectorXd beta, weight;
};

OptimalAngles optimalAngles(const Eigen::MatrixX3d& angles3d, const Eigen::MatrixX3i& F, const Wheel& wheel, int n) {
  const Eigen::Index m = F.rows();
  OptimalAngles out{Eigen::VectorXd(3 * m), Eigen::VectorXd(3 * m)};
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
      out.beta(3 * f + k) = b;
      out.weight(3 * f + k) = 1.0 / (b * b);
    }
  return out;
}

// ABF++'s reduced system (Sheffer et al. 2005): the constraints C1 (triangle sums) and
// C2 = [planarity; wheel] at the current angles, the Jacobian J2 of C2 by triangle, and
// M = J2 P J2^T with its right-hand side. J2 restricted to one triangle is the planarity and wheel
// rows of its interior corners (at most six), each with a coefficient per angle of the triangle;
// M is assembled from these 6 x 6 blocks into a pattern built once (P is block diagonal, one block
// per triangle).
class ReducedSystem {
 public:
  ReducedSystem(const Eigen::MatrixX3i& F, const Wheel& wheel)
      : F_(F), wheel_(wheel), ni_(static_cast<Eigen::Index>(wheel.interior.size())) {
    local_.resize(static_cast<size_t>(F.rows()));
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int row = wheel.row_of[static_cast<size_t>(F(f, k))];
        if (row < 0) continue;
        LocalRows& l = local_[static_cast<size_t>(f)];
        l.row[static_cast<size_t>(l.count++)] = row;
        l.row[static_cast<size_t>(l.count++)] = static_cast<int>(ni_) + row;
      }
    buildPattern();
  }

  Eigen::Index interiorCount() const { return ni_; }
  const Sparse& matrix() const { return M_; }

  // C1 and C2 at `alpha`, and J2's coefficients there. Wheel: prod sin(next) - prod sin(prev)
  // around each interior vertex (the product form keeps the rows bounded where a sliver's angle
  // nears 0, where the log form's cotangents blow up).
  void linearize(const Eigen::VectorXd& alpha, Eigen::VectorXd& c1, Eigen::VectorXd& c2) {
    const Eigen::Index m = F_.rows();
    c1.resize(m);
    c2 = Eigen::VectorXd::Zero(2 * ni_);
    Eigen::VectorXd log_next = Eigen::VectorXd::Zero(ni_), log_prev = Eigen::VectorXd::Zero(ni_);
    for (Eigen::Index f = 0; f < m; ++f)
      for (int k = 0; k < 3; ++k) {
        const int row = wheel_.row_of[static_cast<size_t>(F_(f, k))];
        if (row < 0) continue;
        c2(row) += alpha(3 * f + k);
        log_next(row) += std::log(std::sin(alpha(3 * f + (k + 1) % 3)));
        log_prev(row) += std::log(std::sin(alpha(3 * f + (k + 2) % 3)));
      }
    for (Eigen::Index r = 0; r < ni_; ++r) c2(r) -= 2 * M_PI, c2(ni_ + r) = std::exp(log_next(r)) - std::exp(log_prev(r));
    for (Eigen::Index f = 0; f < m; ++f) {
      c1(f) = alpha(3 * f) + alpha(3 * f + 1) + alpha(3 * f + 2) - M_PI;
      LocalRows& l = local_[static_cast<size_t>(f)];
      int i = 0;
      for (int k = 0; k < 3; ++k) {
        const int row = wheel_.row_of[static_cast<size_t>(F_(f, k))];
        if (row < 0) continue;
        const int next = (k + 1) % 3, prev = (k + 2) % 3;
        l.coeff[static_cast<size_t>(i)] = Eigen::RowVector3d::Unit(k);
        Eigen::RowVector3d w = Eigen::RowVector3d::Zero();
        w(next) = std::exp(log_next(row)) / std::tan(alpha(3 * f + next));
        w(prev) = -std::exp(log_prev(row)) / std::tan(alpha(3 * f + prev));
        l.coeff[static_cast<size_t>(i + 1)] = w;
        i += 2;
      }
    }
  }

  // J2^T x, per triangle.
  Eigen::VectorXd j2Transpose(const Eigen::VectorXd& x) const {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(3 * F_.rows());
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
      const LocalRows& l = local_[static_cast<size_t>(f)];
      for (int i = 0; i < l.count; ++i) out.segment<3>(3 * f) += x(l.row[static_cast<size_t>(i)]) * l.coeff[static_cast<size_t>(i)].transpose();
    }
    return out;
  }

  // With Lambda^-1 the inverse diagonal Hessian and y = Lambda^-1 b1: per triangle
  // D = J1 Lambda^-1 J1^T (a scalar, into d) and P = Lambda^-1 - Lambda^-1 1 1^T Lambda^-1 / D;
  // M = J2 P J2^T and its right-hand side J2 z + C2 (returned), block by block.
  Eigen::VectorXd assemble(const Eigen::VectorXd& inv_hessian, const Eigen::VectorXd& y, const Eigen::VectorXd& c1,
                           const Eigen::VectorXd& c2, Eigen::VectorXd& d) {
    const Eigen::Index m = F_.rows();
    d.resize(m);
    Eigen::VectorXd rhs = c2;
    std::fill(M_.valuePtr(), M_.valuePtr() + M_.nonZeros(), 0.0);
    size_t s = 0;
    for (Eigen::Index f = 0; f < m; ++f) {
      const Eigen::Vector3d h = inv_hessian.segment<3>(3 * f);
      d(f) = h.sum();
      const double q = (y.segment<3>(3 * f).sum() + c1(f)) / d(f);
      const Eigen::Vector3d z = y.segment<3>(3 * f) - h * q;
      const Eigen::Matrix3d P = Eigen::Matrix3d(h.asDiagonal()) - h * h.transpose() / d(f);
      const LocalRows& l = local_[static_cast<size_t>(f)];
      for (int i = 0; i < l.count; ++i) {
        rhs(l.row[static_cast<size_t>(i)]) += l.coeff[static_cast<size_t>(i)] * z;
        const Eigen::RowVector3d cp = l.coeff[static_cast<size_t>(i)] * P;
        for (int j = 0; j < l.count; ++j) M_.valuePtr()[slot_[s++]] += cp.dot(l.coeff[static_cast<size_t>(j)]);
      }
    }
    return rhs;
  }

 private:
  struct LocalRows {
    int count = 0;
    std::array<int, 6> row{};
    std::array<Eigen::RowVector3d, 6> coeff{};
  };

  // M's pattern, built directly: rows v and ni + v of an interior vertex v meet rows u and ni + u
  // of every interior vertex u sharing a triangle with it (v itself included); slot_ maps each
  // triangle's (i, j) local entries to M's values.
  void buildPattern() {
    std::vector<std::vector<int>> near(static_cast<size_t>(ni_));
    for (const LocalRows& l : local_)
      for (int i = 0; i < l.count; i += 2)
        for (int j = 0; j < l.count; j += 2) near[static_cast<size_t>(l.row[static_cast<size_t>(i)])].push_back(l.row[static_cast<size_t>(j)]);
    Eigen::Index nnz = 0;
    for (auto& list : near) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      nnz += 4 * static_cast<Eigen::Index>(list.size());
    }
    M_.resize(2 * ni_, 2 * ni_);
    M_.resizeNonZeros(nnz);
    M_.outerIndexPtr()[0] = 0;
    for (Eigen::Index c = 0; c < 2 * ni_; ++c) {
      const auto& list = near[static_cast<size_t>(c % ni_)];
      int* inner = M_.innerIndexPtr() + M_.outerIndexPtr()[c];
      for (size_t k = 0; k < list.size(); ++k) inner[k] = list[k], inner[k + list.size()] = list[k] + static_cast<int>(ni_);
      M_.outerIndexPtr()[c + 1] = M_.outerIndexPtr()[c] + static_cast<int>(2 * list.size());
    }
    std::fill(M_.valuePtr(), M_.valuePtr() + nnz, 0.0);
    for (const LocalRows& l : local_)
      for (int i = 0; i < l.count; ++i)
        for (int j = 0; j < l.count; ++j) {
          const int r = l.row[static_cast<size_t>(i)], c = l.row[static_cast<size_t>(j)];
          const auto& list = near[static_cast<size_t>(c % ni_)];
          const int at = static_cast<int>(std::lower_bound(list.begin(), list.end(), r % ni_) - list.begin());
          slot_.push_back(M_.outerIndexPtr()[c] + (r >= ni_ ? static_cast<int>(list.size()) : 0) + at);
        }
  }

  const Eigen::MatrixX3i& F_;
  const Wheel& wheel_;
  Eigen::Index ni_;
  std::vector<LocalRows> local_;
  Sparse M_;
  std::vector<int> slot_;
};

// The longest step along dalpha (at most 1) by which no angle loses more than 90 % of its
// distance to 0 or to pi: sin stays positive and the wheel constraint smooth on badly shaped
// triangles. (A stall below kStalledStep is handled by the Newton loop.)
double dampedStep(const Eigen::VectorXd& alpha, const Eigen::VectorXd& dalpha) {
  double step = 1;
  for (Eigen::Index a = 0; a < alpha.size(); ++a) {
    if (dalpha(a) < 0) step = std::min(step, 0.9 * alpha(a) / -dalpha(a));
    if (dalpha(a) > 0) step = std::min(step, 0.9 * (M_PI - alpha(a)) / dalpha(a));
  }
  return step;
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
  const Eigen::Index m = F.rows();
  const Wheel wheel = interiorVertices(F, static_cast<int>(V.rows()));
  const OptimalAngles optimal = optimalAngles(cornerAngles(V, F), F, wheel, static_cast<int>(V.rows()));
  ReducedSystem system(F, wheel);
  const Eigen::Index ni = system.interiorCount();
  AbfResult result;
  Eigen::VectorXd alpha = optimal.beta;
  Eigen::VectorXd lambda_tri = Eigen::VectorXd::Zero(m), lambda2 = Eigen::VectorXd::Zero(2 * ni);
  const Eigen::VectorXd inv_hessian = (2.0 * optimal.weight).cwiseInverse();  // Lambda^-1, ABF++'s diagonal Hessian
  // Simplicial: as for the As-2D systems, the supernodal factorization's BLAS calls on small
  // fronts cost more than they save (the doctor bag's 16k triangles: 266 -> 196 ms).
  Eigen::CholmodSimplicialLLT<Sparse> llt;
  llt.cholmod().print = 0;
  if (ni > 0) llt.analyzePattern(system.matrix());
  // Newton steps after the first reuse the latest factorization while a few preconditioned CG
  // iterations solve them to kStepTolerance; M is factored again when they do not.
  constexpr double kStepTolerance = 1e-10;
  constexpr int kStepIterations = 12;
  bool factored = false;

  for (int it = 0;; ++it) {
    Eigen::VectorXd c1, c2;
    system.linearize(alpha, c1, c2);
    // Stopping rule: every constraint within the tolerance (converged), or the iterations spent,
    // or a residual that is no longer finite.
    result.residual = std::max(c1.lpNorm<Eigen::Infinity>(), ni > 0 ? c2.lpNorm<Eigen::Infinity>() : 0.0);
    result.iterations = it;
    if (!std::isfinite(result.residual)) break;
    if (result.residual < options.tolerance) {
      result.converged = true;
      break;
    }
    if (it >= options.max_iterations) break;

    // Newton step: b1 = -grad_alpha L, y = Lambda^-1 b1; the reduced system M dlambda2 = rhs; then
    // dlambda1 and dalpha from it.
    Eigen::VectorXd grad = 2.0 * optimal.weight.cwiseProduct(alpha - optimal.beta) + system.j2Transpose(lambda2);
    for (Eigen::Index f = 0; f < m; ++f) grad.segment<3>(3 * f).array() += lambda_tri(f);
    const Eigen::VectorXd y = -inv_hessian.cwiseProduct(grad);
    Eigen::VectorXd d;
    const Eigen::VectorXd rhs = system.assemble(inv_hessian, y, c1, c2, d);
    Eigen::VectorXd dlambda2 = Eigen::VectorXd::Zero(2 * ni);
    if (ni > 0 && !(factored && solveNearFactored(system.matrix(), rhs, llt, kStepTolerance, kStepIterations, dlambda2))) {
      llt.factorize(system.matrix());
      if (llt.info() != Eigen::Success) break;
      factored = true;
      dlambda2 = llt.solve(rhs);
      if (llt.info() != Eigen::Success || !dlambda2.allFinite()) break;
    }
    const Eigen::VectorXd u = inv_hessian.cwiseProduct(system.j2Transpose(dlambda2));
    Eigen::VectorXd dalpha(3 * m), dlambda1(m);
    for (Eigen::Index f = 0; f < m; ++f) {
      dlambda1(f) = (y.segment<3>(3 * f).sum() + c1(f) - u.segment<3>(3 * f).sum()) / d(f);
      dalpha.segment<3>(3 * f) = y.segment<3>(3 * f) - inv_hessian.segment<3>(3 * f) * dlambda1(f) - u.segment<3>(3 * f);
    }
    // Where the direction drives an angle through 0 or pi, the damped steps shrink tenfold each
    // time and the iteration stalls (a pouch sat at a residual of 1 for 300 steps and fell back
    // to LSCM, which turned 43 triangles over): the full step is taken instead, the angles
    // clamped inside (0, pi).
    double step = dampedStep(alpha, dalpha);
    const bool stalled = step < kStalledStep;
    if (stalled) step = 1;
    alpha += step * dalpha;
    if (stalled) alpha = alpha.cwiseMax(kClampedAngle).cwiseMin(M_PI - kClampedAngle);
    lambda_tri += step * dlambda1;
    lambda2 += step * dlambda2;
  }
  result.angles.resize(m, 3);
  for (Eigen::Index f = 0; f < m; ++f) result.angles.row(f) = alpha.segment<3>(3 * f).transpose();
  return result;
}

}  // namespace sf

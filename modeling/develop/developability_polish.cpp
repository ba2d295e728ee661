#include "develop/developability_polish.h"

#include "develop/angle_defect.h"
#include "develop/polish_constraints.h"
#include "diagnostics/expects.h"
#include "sketch/view_frame.h"
#include "timing/seconds_since.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>

namespace sf {
namespace {

// The regularizer: residual per mm of displacement from the loop's mesh. Small enough that the
// defects it leaves (about its square times the displacement) are far below the report's
// threshold, large enough to pick the nearest of the many developable meshes.
constexpr double kShapeWeight = 1e-6;
// Defects are fitted with a Cauchy loss: a defect far above its scale costs about its logarithm,
// so a vertex that cannot be made developable (a fold's crease, a corner the constraints pin)
// keeps its defect instead of spreading it, in least-squares fashion, as small defects over every
// vertex around it. The report's threshold is about 5e-6 rad for a 1-ring of 60 mm^2, so the last
// scale is 1e-5 rad; starting there leaves every defect of the loop's mesh (1e-3 rad and more) in
// the flat part of the loss, where its weight is about (scale / defect)^2 and it barely moves.
// The scale is lowered over the first rounds instead (graduated non-convexity).
constexpr std::array<double, 3> kDefectScales_rad = {1e-3, 1e-4, 1e-5};
// Bounded by iterations, so that a result does not depend on the machine's load (the window and
// the CLI give the same model): at most 300 in all, fewer on large meshes (an iteration costs
// about V^1.3), at least 30, in rounds of a quarter of it: one per scale, then as many at the
// last scale as the active set needs and the budget allows. The time budget (PolishOptions) is
// only a safety net. (The boot, 3400 interior vertices: 92.6 % developable after 88 iterations,
// 95.3 % after 293.)
constexpr int kMaxRounds = 8;
constexpr int kMaxFoldRetries = 3;
// After the first round, only vertices within 3 rings of one whose D(V) is above half the
// threshold move (activeRegion).
constexpr int kActiveRings = 3;
constexpr double kActiveShare = 0.5;
int iterationBudget(int interior_vertices) { return std::clamp(1000000 / std::max(1, interior_vertices), 30, 300); }
// The penalty for reaching outside a silhouette: residual per mm, against defects in radians. A
// protrusion of 0.01 mm weighs as much as a defect of 1e-3 rad, a hundred times the defects left.
constexpr double kOutsideWeight = 0.1;
constexpr double kOutlineBand_mm = 1.0;  // vertices this close to an outline get the penalty
constexpr double kKeepAreaWeight = 1.0;
// A fold triangle may turn this far from the fold's normal (or from where the loop left it, if
// farther) before its penalty starts: room for the fold's vertices to become developable (a
// folded sheet is developable across its crease) while the fold keeps its angle.
constexpr double kFoldLeeway_deg = 3.0;
// Residual per unit of cosine lost beyond the leeway: 1 degree beyond 3 costs as much as a
// defect of 1e-3 rad, a hundred times the defects left.
constexpr double kFoldWeight = 1.0;

// 2 pi minus the corner angles at the centre vertex (block 0) of its fan. Each corner is a pair
// of blocks (its two other vertices, in the face's order). Analytic derivatives: the angle at c
// between u = a - c and w = b - c changes by -1/|u| per mm that a moves toward w, perpendicular
// to u in the face's plane (likewise for b), and c takes minus their sum.
class DefectCost final : public ceres::CostFunction {
 public:
  DefectCost(int blocks, std::vector<std::array<int, 2>> corners) : corners_(std::move(corners)) {
    set_num_residuals(1);
    for (int i = 0; i < blocks; ++i) mutable_parameter_block_sizes()->push_back(3);
  }

  bool Evaluate(double const* const* p, double* residual, double** jacobians) const override {
    using Point = Eigen::Map<const Eigen::Vector3d>;
    const Point c(p[0]);
    const int blocks = static_cast<int>(parameter_block_sizes().size());
    if (jacobians)
      for (int i = 0; i < blocks; ++i)
        if (jacobians[i]) Eigen::Map<Eigen::Vector3d>(jacobians[i]).setZero();
    double sum = 0;
    for (const auto& [ia, ib] : corners_) {
      const Eigen::Vector3d u = Point(p[ia]) - c, w = Point(p[ib]) - c, n = u.cross(w);
      const double nn = n.norm(), uu = u.squaredNorm(), ww = w.squaredNorm();
      if (!(nn > 1e-12 * std::sqrt(uu * ww))) return false;  // a degenerate corner has no derivative
      sum += std::atan2(nn, u.dot(w));
      if (!jacobians) continue;
      const Eigen::Vector3d ga = -n.cross(u) / (nn * uu), gb = -w.cross(n) / (nn * ww);  // d angle / d a, d b
      if (jacobians[ia]) Eigen::Map<Eigen::Vector3d>(jacobians[ia]) -= ga;
      if (jacobians[ib]) Eigen::Map<Eigen::Vector3d>(jacobians[ib]) -= gb;
      if (jacobians[0]) Eigen::Map<Eigen::Vector3d>(jacobians[0]) += ga + gb;
    }
    residual[0] = 2 * M_PI - sum;
    return true;
  }

 private:
  std::vector<std::array<int, 2>> corners_;
};

struct StayResidual {
  Eigen::Vector3d x0;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = T(kShapeWeight) * (p[k] - T(x0[k]));
    return true;
  }
};

// Penalty for crossing an outline side: residual per mm beyond it (zero inside).
struct OutsideResidual {
  Eigen::Vector2d normal;
  double offset;
  int u_axis, v_axis;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    const T s = T(normal.x()) * p[u_axis] + T(normal.y()) * p[v_axis] - T(offset);
    r[0] = s > T(0) ? T(kOutsideWeight) * s : T(0);
    return true;
  }
};

// (b - a) x (c - a): the triangle's normal, twice its area long.
template <typename T>
std::array<T, 3> areaNormal(const T* a, const T* b, const T* c) {
  T u[3], w[3];
  for (int k = 0; k < 3; ++k) u[k] = b[k] - a[k], w[k] = c[k] - a[k];
  return {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
}

// Keeps a triangle from collapsing or turning over (which defects alone do not see): residual
// per unit of its area lost below half, measured along its original normal.
struct KeepAreaResidual {
  Eigen::Vector3d normal;  // the original unit normal
  double area2 = 0;        // twice the original area
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, T* r) const {
    const std::array<T, 3> n = areaNormal(a, b, c);
    const T along = n[0] * normal.x() + n[1] * normal.y() + n[2] * normal.z();
    const T lost = T(0.5) - along / T(area2);
    r[0] = lost > T(0) ? T(kKeepAreaWeight) * lost : T(0);
    return true;
  }
};

// Keeps a fold triangle's unit normal within its band of the fold's normal t: residual per unit
// of cosine below cos(band) (zero inside).
struct FoldNormalResidual {
  Eigen::Vector3d target;
  double cos_band;
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, T* r) const {
    const std::array<T, 3> n = areaNormal(a, b, c);
    const T len = ceres::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const T lost = T(cos_band) - (n[0] * target.x() + n[1] * target.y() + n[2] * target.z()) / len;
    r[0] = lost > T(0) ? T(kFoldWeight) * lost : T(0);
    return true;
  }
};

// A triangle whose height is this small a share of its longest edge has no reliable normal: it
// may turn over without harm and is left out of the area checks.
bool sliver(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) { return triangleAspect(a, b, c) <= 1e-3; }

// x = x0 + h B delta: the affine subspace a vertex's constraint planes leave free (B: orthonormal
// directions), in units of h mm. Levenberg's damping is the identity on delta, so h sets how far
// a vertex moves for a given decrease: a vertex of a small triangle moves in proportion to it.
class AffineSubspace final : public ceres::Manifold {
 public:
  AffineSubspace(const std::vector<Eigen::Vector3d>& basis, double h) : basis_(3, static_cast<Eigen::Index>(basis.size())) {
    for (size_t k = 0; k < basis.size(); ++k) basis_.col(static_cast<Eigen::Index>(k)) = h * basis[k];
    pinv_ = basis_.transpose() / (h * h);
  }
  int AmbientSize() const override { return 3; }
  int TangentSize() const override { return static_cast<int>(basis_.cols()); }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    Eigen::Map<Eigen::Vector3d> out(x_plus_delta);
    out = Eigen::Map<const Eigen::Vector3d>(x) + basis_ * Eigen::Map<const Eigen::VectorXd>(delta, basis_.cols());
    return true;
  }
  bool PlusJacobian(const double*, double* jacobian) const override {
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jacobian, 3, basis_.cols()) = basis_;
    return true;
  }
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    Eigen::Map<Eigen::VectorXd> out(y_minus_x, basis_.cols());
    out = pinv_ * (Eigen::Map<const Eigen::Vector3d>(y) - Eigen::Map<const Eigen::Vector3d>(x));
    return true;
  }
  bool MinusJacobian(const double*, double* jacobian) const override {
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jacobian, basis_.cols(), 3) = pinv_;
    return true;
  }

 private:
  Eigen::Matrix<double, 3, Eigen::Dynamic> basis_;
  Eigen::Matrix<double, Eigen::Dynamic, 3> pinv_;  // (h B)^+ = B^T / h^2
};

// The smallest altitude of the vertex's triangles (slivers aside), mm: the motion at which one of
// them would collapse. The unit of its steps (AffineSubspace).
double stepUnit_mm(const TriMesh& m, TriMesh::VertexHandle v) {
  double h = std::numeric_limits<double>::max();
  for (auto f : m.vf_range(v)) {
    const auto q = faceCorners(m, f);
    if (sliver(q[0], q[1], q[2])) continue;
    const double longest = std::max({(q[1] - q[0]).norm(), (q[2] - q[1]).norm(), (q[0] - q[2]).norm()});
    h = std::min(h, (q[1] - q[0]).cross(q[2] - q[0]).norm() / longest);
  }
  return h < std::numeric_limits<double>::max() ? h : 1.0;
}

// The vertices of the triangles that turned over or collapsed compared with `before`.
std::vector<int> foldedVertices(const TriMesh& m, const std::vector<Eigen::Vector3d>& before) {
  std::vector<int> out;
  for (auto f : m.faces()) {
    Eigen::Vector3d p[3], q[3];
    int k = 0;
    for (auto v : m.fv_range(f)) p[k] = before[static_cast<size_t>(v.idx())], q[k++] = toEigen(m.point(v));
    const Eigen::Vector3d n0 = (p[1] - p[0]).cross(p[2] - p[0]), n1 = (q[1] - q[0]).cross(q[2] - q[0]);
    if (!sliver(p[0], p[1], p[2]) && n1.dot(n0) <= 0.1 * n0.squaredNorm())
      for (auto v : m.fv_range(f)) out.push_back(v.idx());
  }
  return out;
}

struct Solve {
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;
  bool converged = false;  // rather than stopped by its iteration or time limit
};

// The cosine of each fold triangle's band (FoldNormalResidual) at the loop's mesh; -2 (no band)
// outside the folds.
std::vector<double> foldBands(const TriMesh& m, const FoldTargets& folds) {
  std::vector<double> cos_band(m.n_faces(), -2.0);
  const double leeway = std::cos(kFoldLeeway_deg * M_PI / 180);
  for (auto f : m.faces()) {
    if (folds.in_fold.empty() || !folds.in_fold[static_cast<size_t>(f.idx())]) continue;
    const auto q = faceCorners(m, f);
    const double now = (q[1] - q[0]).cross(q[2] - q[0]).normalized().dot(folds.normal[static_cast<size_t>(f.idx())]);
    cos_band[static_cast<size_t>(f.idx())] = std::min(now, leeway);
  }
  return cos_band;
}

Solve solveOnce(const Sketch& sketch, const ModelMesh& model, const FoldTargets& folds, const std::vector<double>& fold_bands, TriMesh& m,
                const PolishConstraints& c, const std::vector<char>& active, double leeway_mm, double defect_scale_rad, int iterations,
                int threads, double seconds) {
  std::vector<Eigen::Vector3d> x = vertexPositions(m);
  ceres::Problem problem;
  auto besideSliver = [&](TriMesh::VertexHandle v) {
    for (auto f : m.vf_range(v)) {
      const auto c = faceCorners(m, f);
      if (sliver(c[0], c[1], c[2])) return true;
    }
    return false;
  };
  auto touchesActive = [&](TriMesh::VertexHandle v) {
    if (active[static_cast<size_t>(v.idx())]) return true;
    for (auto u : m.vv_range(v))
      if (active[static_cast<size_t>(u.idx())]) return true;
    return false;
  };
  for (auto v : m.vertices()) {
    // A vertex beside a sliver has a corner of about 0 or 180 degrees, where the angle has no
    // usable derivative: its defect is left out (it still counts in the report).
    if (!isPanelInterior(model, v) || besideSliver(v) || !touchesActive(v)) continue;
    std::vector<double*> blocks{x[static_cast<size_t>(v.idx())].data()};
    std::vector<int> index_of(1, v.idx());
    auto block = [&](TriMesh::VertexHandle u) {
      for (size_t i = 0; i < index_of.size(); ++i)
        if (index_of[i] == u.idx()) return static_cast<int>(i);
      index_of.push_back(u.idx());
      blocks.push_back(x[static_cast<size_t>(u.idx())].data());
      return static_cast<int>(blocks.size()) - 1;
    };
    std::vector<std::array<int, 2>> corners;
    for (auto h : m.voh_range(v)) {
      const int a = block(m.to_vertex_handle(h)), b = block(m.to_vertex_handle(m.next_halfedge_handle(h)));
      corners.push_back({a, b});
    }
    problem.AddResidualBlock(new DefectCost(static_cast<int>(blocks.size()), std::move(corners)), new ceres::CauchyLoss(defect_scale_rad), blocks);
  }
  for (auto v : m.vertices()) {
    double* p = x[static_cast<size_t>(v.idx())].data();
    const auto free = c.freeDirections(v.idx());
    if (free.empty() || !active[static_cast<size_t>(v.idx())]) {
      if (problem.HasParameterBlock(p)) problem.SetParameterBlockConstant(p);
      continue;
    }
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<StayResidual, 3, 3>(new StayResidual{x[static_cast<size_t>(v.idx())]}), nullptr, p);
    problem.SetManifold(p, new AffineSubspace(free, stepUnit_mm(m, v)));
  }
  for (auto f : m.faces()) {
    std::array<double*, 3> p;
    std::array<Eigen::Vector3d, 3> q;
    int k = 0;
    for (auto v : m.fv_range(f)) p[static_cast<size_t>(k)] = x[static_cast<size_t>(v.idx())].data(), q[static_cast<size_t>(k++)] = x[static_cast<size_t>(v.idx())];
    if (sliver(q[0], q[1], q[2]) || !std::all_of(p.begin(), p.end(), [&](double* b) { return problem.HasParameterBlock(b); }) ||
        std::all_of(p.begin(), p.end(), [&](double* b) { return problem.IsParameterBlockConstant(b); }))
      continue;
    const Eigen::Vector3d n = (q[1] - q[0]).cross(q[2] - q[0]);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<KeepAreaResidual, 1, 3, 3, 3>(new KeepAreaResidual{n.normalized(), n.norm()}), nullptr, p[0], p[1], p[2]);
    if (const double cos_band = fold_bands[static_cast<size_t>(f.idx())]; cos_band > -2)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<FoldNormalResidual, 1, 3, 3, 3>(
                                   new FoldNormalResidual{folds.normal[static_cast<size_t>(f.idx())], cos_band}),
                               nullptr, p[0], p[1], p[2]);
  }
  for (const OutlineSide& side : outlineSides(sketch, m, kOutlineBand_mm, leeway_mm)) {
    double* p = x[static_cast<size_t>(side.vertex)].data();
    if (!problem.HasParameterBlock(p) || problem.IsParameterBlockConstant(p)) continue;
    const ViewFrame f = ViewFrame::of(side.view);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<OutsideResidual, 1, 3>(new OutsideResidual{side.normal, side.offset, f.u_axis, f.v_axis}),
                             nullptr, p);
  }
  ceres::Solver::Options options;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  // Identity damping (Levenberg, not Marquardt): a vertex whose defect barely depends on its
  // free directions must not get a large step from a rescaled diagonal.
  options.jacobi_scaling = false;
  options.min_lm_diagonal = options.max_lm_diagonal = 1.0;
  // The damping never falls below 1e-8: JᵀJ alone is singular (fewer defects than unknowns).
  options.max_trust_region_radius = 1e8;
  // The penalties are zero until crossed, so a step the linear model judged good may cross one:
  // accepting steps that raise the cost a little, as long as the best cost of recent iterations
  // falls, saves many of the trust region's rejections.
  options.use_nonmonotonic_steps = true;
  options.max_num_iterations = iterations;
  options.function_tolerance = 1e-16;
  options.gradient_tolerance = 1e-20;
  options.parameter_tolerance = 1e-14;
  options.max_solver_time_in_seconds = std::max(0.1, seconds);
  options.num_threads = std::max(1, threads);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  for (auto v : m.vertices()) {
    const Eigen::Vector3d& p = x[static_cast<size_t>(v.idx())];
    m.set_point(v, {p.x(), p.y(), p.z()});
  }
  m.update_normals();
  return {static_cast<int>(summary.iterations.size()), summary.initial_cost, summary.final_cost,
          summary.termination_type == ceres::CONVERGENCE};
}

// The vertices within kActiveRings of a panel-interior vertex whose D(V) is above a share of the
// threshold: after the first round the rest of the mesh is developable, and holding it keeps
// each later round's normal equations (whose factorization is most of an iteration) small.
std::vector<char> activeRegion(const ModelMesh& model, double threshold_deg_per_m2) {
  const TriMesh& m = model.mesh;
  const DevelopabilityFigures d = measureDevelopability(model, threshold_deg_per_m2);
  std::vector<char> active(m.n_vertices(), 0);
  for (auto v : m.vertices())
    if (isPanelInterior(model, v) && d.defect_deg_per_m2[static_cast<size_t>(v.idx())] >= kActiveShare * threshold_deg_per_m2)
      active[static_cast<size_t>(v.idx())] = 1;
  for (int ring = 0; ring < kActiveRings; ++ring) {
    std::vector<char> grown = active;
    for (auto v : m.vertices())
      if (active[static_cast<size_t>(v.idx())])
        for (auto u : m.vv_range(v)) grown[static_cast<size_t>(u.idx())] = 1;
    active = std::move(grown);
  }
  return active;
}

}  // namespace

PolishResult polishDevelopability(const Sketch& sketch, ModelMesh& model, const std::vector<VertexConstraint>& constraints,
                                  const std::vector<StrokeSelection>& selection, const FoldTargets& folds,
                                  const PolishOptions& options) {
  SF_EXPECTS(constraints.size() == model.mesh.n_vertices());
  TriMesh& m = model.mesh;
  PolishResult result;
  int interior = 0;
  for (auto v : m.vertices()) interior += isPanelInterior(model, v) ? 1 : 0;
  if (interior == 0) return result;
  const int budget = iterationBudget(interior);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Eigen::Vector3d> before = vertexPositions(m);
  PolishConstraints c = polishConstraints(sketch, m, constraints, selection);
  const std::vector<double> fold_bands = foldBands(m, folds);
  result.ran = true;
  const int scales = static_cast<int>(kDefectScales_rad.size());
  int retries = 0, used = 0;  // `used`: iterations of the rounds that stood, against the budget
  for (int round = 0; round < kMaxRounds; ++round) {
    const double left = options.time_budget_s - secondsSince(start);
    if (left <= 0) break;
    const bool last_scale = round >= scales - 1;
    const int iterations = std::min(budget - used, std::max(10, budget / (scales + 1)));
    const std::vector<Eigen::Vector3d> round_start = vertexPositions(m);
    const std::vector<char> active =
        round == 0 ? std::vector<char>(m.n_vertices(), 1) : activeRegion(model, sketch.settings.developable_threshold_deg_per_m2);
    const Solve s = solveOnce(sketch, model, folds, fold_bands, m, c, active, options.protrusion_leeway_mm,
                              kDefectScales_rad[static_cast<size_t>(std::min(round, scales - 1))], iterations, options.threads, left);
    if (round == 0 && retries == 0) result.initial_cost = s.initial_cost;
    result.iterations += s.iterations;
    const PolishConstraints before_activation = c;
    const int moved = activateConstraints(sketch, m, c, options.protrusion_tolerance_mm);
    // A round (solve and active set) that turned a triangle over is undone and run again with
    // that triangle's vertices held (a few times at most, outside the budget); the rounds before
    // it stand.
    if (const std::vector<int> bad = foldedVertices(m, before); !bad.empty()) {
      setVertexPositions(m, round_start);
      c = before_activation;
      for (int v : bad) {
        auto& n = c.normals[static_cast<size_t>(v)];
        if (n.size() < 3) ++result.held;
        n = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
      }
      if (++retries > kMaxFoldRetries) break;
      --round;
      continue;
    }
    used += s.iterations;
    result.final_cost = s.final_cost;
    result.rounds = round + 1;
    result.activated += moved;
    // At the last scale, another round when the active set changed or the solve ran out of
    // iterations, while the budget lasts.
    if ((last_scale && moved == 0 && s.converged) || used >= budget) break;
  }
  if (!foldedVertices(m, before).empty()) {  // a safety net: the rounds undo their own folds
    result.folded = true;
    setVertexPositions(m, before);
  }
  return result;
}

}  // namespace sf

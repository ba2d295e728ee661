#include "develop/developability_polish.h"

#include "develop/angle_defect.h"
#include "sketch/view_frame.h"

#include <ceres/ceres.h>

#include <set>

namespace sf {
namespace {

// Weights: residual units per radian of defect, and per mm of displacement from the loop's mesh.
constexpr double kDefectWeight = 1e3;  // residual per radian of defect
constexpr double kShapeWeight = 1e-3;  // residual per mm of displacement
constexpr double kTimeBudget_s = 2.0;   // the polish is a refinement: bounded, whatever the mesh size

// 2 pi minus the corner angles at the centre vertex (block 0) of its fan (blocks 1..n, in order;
// `closed` is always true for an interior vertex).
struct DefectResidual {
  int ring = 0;
  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    T sum = T(0);
    for (int i = 0; i < ring; ++i) {
      const T* a = p[1 + i];
      const T* b = p[1 + (i + 1) % ring];
      T u[3], w[3];
      for (int k = 0; k < 3; ++k) u[k] = a[k] - p[0][k], w[k] = b[k] - p[0][k];
      const T cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2], cz = u[0] * w[1] - u[1] * w[0];
      sum += ceres::atan2(ceres::sqrt(cx * cx + cy * cy + cz * cz), u[0] * w[0] + u[1] * w[1] + u[2] * w[2]);
    }
    residual[0] = T(kDefectWeight) * (T(2 * M_PI) - sum);
    return true;
  }
};

struct StayResidual {
  double x0, y0, z0;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = T(kShapeWeight) * (p[0] - T(x0));
    r[1] = T(kShapeWeight) * (p[1] - T(y0));
    r[2] = T(kShapeWeight) * (p[2] - T(z0));
    return true;
  }
};

}  // namespace

PolishResult polishDevelopability(ModelMesh& model, const std::vector<VertexConstraint>& constraints,
                                  const std::vector<StrokeSelection>& selection, int threads) {
  TriMesh& m = model.mesh;
  const size_t n = m.n_vertices();
  std::vector<std::array<double, 3>> x(n);
  for (auto v : m.vertices()) x[v.idx()] = {m.point(v)[0], m.point(v)[1], m.point(v)[2]};
  // Held coordinates per vertex.
  std::vector<std::set<int>> held(n);
  for (size_t v = 0; v < n; ++v) {
    const VertexConstraint& c = constraints[v];
    if (c.kind == VertexConstraint::Kind::Fixed) held[v] = {0, 1, 2};
    else if (c.kind == VertexConstraint::Kind::SlideAlongDepth) held[v] = {ViewFrame::of(c.view).u_axis, ViewFrame::of(c.view).v_axis};
  }
  for (const StrokeSelection& s : selection) {
    const ViewFrame f = ViewFrame::of(s.stroke.view);
    for (const SilhouetteEdge& e : s.edges)
      for (int v : {e.a, e.b}) held[static_cast<size_t>(v)].insert({f.u_axis, f.v_axis});
  }

  ceres::Problem problem;
  PolishResult result;
  int residuals = 0;
  for (auto v : m.vertices()) {
    if (!isPanelInterior(model, v)) continue;
    std::vector<double*> blocks{x[v.idx()].data()};
    for (auto w : m.vv_range(v)) blocks.push_back(x[w.idx()].data());
    auto* cost = new ceres::DynamicAutoDiffCostFunction<DefectResidual, 8>(new DefectResidual{static_cast<int>(blocks.size()) - 1});
    for (size_t i = 0; i < blocks.size(); ++i) cost->AddParameterBlock(3);
    cost->SetNumResiduals(1);
    problem.AddResidualBlock(cost, nullptr, blocks);
    ++residuals;
  }
  if (residuals == 0) return result;
  for (size_t v = 0; v < n; ++v) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<StayResidual, 3, 3>(new StayResidual{x[v][0], x[v][1], x[v][2]}),
                             nullptr, x[v].data());
    if (held[v].size() == 3) problem.SetParameterBlockConstant(x[v].data());
    else if (!held[v].empty()) problem.SetManifold(x[v].data(), new ceres::SubsetManifold(3, std::vector<int>(held[v].begin(), held[v].end())));
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = 30;
  options.max_solver_time_in_seconds = kTimeBudget_s;
  options.function_tolerance = 1e-12;
  options.num_threads = std::max(1, threads);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  result.ran = true;
  result.iterations = static_cast<int>(summary.iterations.size());
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  for (auto v : m.vertices()) m.set_point(v, {x[v.idx()][0], x[v.idx()][1], x[v.idx()][2]});
  m.update_normals();
  return result;
}

}  // namespace sf

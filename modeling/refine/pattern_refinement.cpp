#include "refine/pattern_refinement.h"

#include "deform/as_2d_as_possible.h"
#include "diagnostics/expects.h"
#include "mesh/mirror_symmetry.h"
#include "silhouette/silhouette_matching.h"
#include "timing/seconds_since.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <chrono>

namespace sf {
namespace {

// A refined model is pulled back within this of its outlines (as the loop's pull-back is).
constexpr double kPullBackTolerance_mm = 0.02;
constexpr int kPullBackRounds = 24;
// Iterations stop once the mean edge error falls by less than this share, or is below the
// floor (a hundredth of a percent: the pattern is already true to print precision).
constexpr double kMinimumGain = 1e-3;
constexpr double kSettledError = 1e-4;

// The As-2D frame [p4-p1, p4-p2, p4-p3] of a triangle (as_2d_as_possible.h).
Eigen::Matrix3d frame(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const Eigen::Vector3d p4 = a + n.normalized() * std::sqrt(n.norm());
  Eigen::Matrix3d P;
  P << p4 - a, p4 - b, p4 - c;
  return P;
}

// The target gradient that gives triangle `q` (3D) the shape of `u` (its pattern triangle, z = 0)
// turned to fit q best: a Kabsch rotation, with the normals in the fit so that it is proper and
// the pattern's up is the triangle's outside. Identity for a degenerate triangle.
Eigen::Matrix3d towardPattern(const std::array<Eigen::Vector3d, 3>& q, const std::array<Eigen::Vector3d, 3>& u) {
  const Eigen::Vector3d qc = (q[0] + q[1] + q[2]) / 3, uc = (u[0] + u[1] + u[2]) / 3;
  const Eigen::Vector3d nq = (q[1] - q[0]).cross(q[2] - q[0]);
  if (!usableTriangle(q[0], q[1], q[2]) || !usableTriangle(u[0], u[1], u[2])) return Eigen::Matrix3d::Identity();
  Eigen::Matrix3d S = std::sqrt(nq.norm()) * nq.normalized() * Eigen::Vector3d::UnitZ().transpose();
  for (int k = 0; k < 3; ++k) S += (q[k] - qc) * (u[k] - uc).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  if ((U * svd.matrixV().transpose()).determinant() < 0) U.col(2) *= -1;
  const Eigen::Matrix3d R = U * svd.matrixV().transpose();
  std::array<Eigen::Vector3d, 3> w;
  for (int k = 0; k < 3; ++k) w[k] = R * (u[k] - uc) + qc;
  return frame(w[0], w[1], w[2]) * frame(q[0], q[1], q[2]).inverse();
}

// Per model face, the target toward its pattern triangle (identity for a face in no pattern).
std::vector<Eigen::Matrix3d> patternTargets(const TriMesh& mesh, const UnfoldResult& unfolding) {
  std::vector<Eigen::Matrix3d> targets(mesh.n_faces(), Eigen::Matrix3d::Identity());
  for (const Pattern& p : unfolding.patterns)
    for (Eigen::Index j = 0; j < p.panel.F.rows(); ++j) {
      const int f = p.panel.model_face[static_cast<size_t>(j)];
      std::array<Eigen::Vector3d, 3> u;
      for (int k = 0; k < 3; ++k) u[static_cast<size_t>(k)] = {p.uv(p.panel.F(j, k), 0), p.uv(p.panel.F(j, k), 1), 0};
      targets[static_cast<size_t>(f)] = towardPattern(faceCorners(mesh, TriMesh::FaceHandle(f)), u);
    }
  return targets;
}

// Area-weighted mean of the patterns' mean edge-length error: the figure the iterations lower.
double meanEdgeError(const UnfoldResult& unfolding) {
  double sum = 0, weight = 0;
  for (const Pattern& p : unfolding.patterns) sum += p.figures.area_3d_mm2 * p.figures.edge_error_mean, weight += p.figures.area_3d_mm2;
  return weight > 0 ? sum / weight : 0;
}

}  // namespace

RefinementResult refineTowardPatterns(const Sketch& sketch, const Tessellation& tess, const std::vector<StrokeSelection>& selection,
                                      const std::function<UnfoldResult(const ModelMesh&)>& unfold, int iterations, ModelMesh& model,
                                      UnfoldResult& unfolding) {
  SF_EXPECTS(model.mesh.n_vertices() == tess.mesh.mesh.n_vertices() && model.mesh.n_faces() == tess.mesh.mesh.n_faces());
  const auto t0 = std::chrono::steady_clock::now();
  RefinementResult result;
  const TriMesh& H = tess.mesh.mesh;
  const FixedCoordinates features = featureCoordinates(tess.constraints);
  As2DAsPossibleSolver solver;
  std::vector<Eigen::Vector3d> best = vertexPositions(model.mesh);
  UnfoldResult best_unfolding = unfolding;
  double best_error = meanEdgeError(unfolding);
  result.mean_edge_error.push_back(best_error);
  for (int it = 1; it <= iterations && best_error > kSettledError; ++it) {
    FixedCoordinates fixed = features;
    holdSilhouetteEdges(selection, H, fixed, features);
    for (const Pattern& p : unfolding.patterns)
      for (const auto& loop : p.panel.boundary_loops)
        for (int pv : loop) {
          const int v = p.panel.model_vertex[static_cast<size_t>(pv)];
          const Eigen::Vector3d x = toEigen(model.mesh.point(TriMesh::VertexHandle(v)));
          for (int c = 0; c < 3; ++c)
            if (!fixed.fixed[static_cast<size_t>(v)][static_cast<size_t>(c)]) fixed.fix(v, c, x[c]);
        }
    fixGauge(fixed, model.mesh);
    Diagnostics unsolved;  // a step that cannot be solved ends the refinement; the best iterate stands
    const auto solved = solver.solve(model.mesh, patternTargets(model.mesh, unfolding), fixed, unsolved);
    if (!solved) break;
    result.iterations = it;
    setVertexPositions(model.mesh, *solved);
    pullBackProtrusions(solver, model.mesh, H, sketch, selection, tess.constraints, kPullBackTolerance_mm, kPullBackRounds);
    symmetrize(model.mesh, tess.mirror);
    unfolding = unfold(model);
    const double error = meanEdgeError(unfolding);
    result.mean_edge_error.push_back(error);
    const bool gained = error < best_error * (1 - kMinimumGain);
    if (error < best_error) best_error = error, best = vertexPositions(model.mesh), best_unfolding = unfolding, result.kept_iteration = it;
    if (!gained) break;
  }
  setVertexPositions(model.mesh, best);
  unfolding = std::move(best_unfolding);
  result.seconds = secondsSince(t0);
  return result;
}

}  // namespace sf

// The As-2D-as-possible deformation (paper eq. 2, after Brouet et al. 2012 and Sumner & Popovic
// 2004): one solver for fold initialization, developability and silhouette matching.
//
// Each triangle t = (p1, p2, p3) of the rest mesh gets a fourth vertex p4 = p1 + n_t sqrt(|e1 x e2|)
// (n_t its unit normal, e1, e2 two edges: a length of the triangle's own scale). With the frame
// P^t = [p4-p1, p4-p2, p4-p3] of the rest mesh and P~^t of the unknown one, the energy
//     E = sum_t || P~^t (P^t)^-1 - T^t ||_F^2
// asks every triangle to deform by its target gradient T^t (identity: keep its shape and
// orientation; a rotation: turn its normal). E separates into one linear least-squares system
// per world coordinate over the V vertices and T fourth vertices; the fourth vertices appear in
// their own triangle only and are eliminated by a diagonal Schur complement, leaving a V x V
// system per coordinate. Fixed coordinates keep their values bit for bit: one never free is
// removed from its coordinate's unknowns; one free in an earlier call keeps its row, the
// identity's while it is held. Systems are solved by sparse Cholesky (CHOLMOD, simplicial: at
// these sizes it is twice as fast as the supernodal one, whose BLAS calls on small fronts cost
// more in thread hand-offs than they save); the symbolic factorization is kept until a
// coordinate frees a vertex it has no row for (silhouette matching holds other vertices at every
// call, among the same ones after a few), or holds more than a quarter of its rows (a traced
// bag's pull-back: those are then left out, as identity rows cost as much as free ones). The
// pattern, and where each triangle's entries go in it, are kept with it: a call fills in values.
// The three coordinates are solved on three threads; a solver serves one call at a time.
//
// All positions are world millimetres.
#pragma once

#include "diagnostics/diagnostic.h"
#include "mesh/model_mesh.h"

#include <Eigen/Core>

#include <array>
#include <atomic>
#include <memory>
#include <optional>
#include <vector>

namespace sf {

// Whether a triangle enters the system: a sliver (height below 1e-9 of its longest edge) has no
// usable deformation gradient and is left out; its vertices move with their other triangles.
bool usableTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

// Which coordinates of which vertices are held, and at what value (world mm).
struct FixedCoordinates {
  std::vector<std::array<char, 3>> fixed;  // per vertex, per coordinate x, y, z
  std::vector<Eigen::Vector3d> value;      // per vertex; read only where fixed

  explicit FixedCoordinates(size_t vertices = 0) : fixed(vertices, {0, 0, 0}), value(vertices, Eigen::Vector3d::Zero()) {}
  void fix(int v, int coordinate, double x) {
    fixed[static_cast<size_t>(v)][static_cast<size_t>(coordinate)] = 1;
    value[static_cast<size_t>(v)][coordinate] = x;
  }
};

class As2DAsPossibleSolver {
 public:
  As2DAsPossibleSolver();
  ~As2DAsPossibleSolver();

  // New positions for the vertices of `rest` (same order). `targets` holds T^t per face
  // (identity or a rotation). nullopt, with a Code::Internal error in `diag` naming the
  // coordinate and why, when a system cannot be factored (e.g. a coordinate with no fixed value
  // in a component: the solution would not be unique) or its solution is not finite. A caller
  // that can go on without the step (the loop, refinement) passes its own Diagnostics and
  // decides what to report.
  std::optional<std::vector<Eigen::Vector3d>> solve(const TriMesh& rest, const std::vector<Eigen::Matrix3d>& targets,
                                                    const FixedCoordinates& fixed, Diagnostics& diag);

  // Times a system had to be analysed anew (the rest of the solves reused the analysis).
  int symbolicAnalyses() const { return analyses_.load(); }

 private:
  struct Coordinate;
  std::array<std::unique_ptr<Coordinate>, 3> coordinate_;
  std::atomic<int> analyses_{0};
};

}  // namespace sf

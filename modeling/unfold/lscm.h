// CGAL's least-squares conformal map: the fallback when ABF++ does not converge, and the
// reference the tests and benchmarks compare ABF++ with.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace sf {

// V (mm), F: a topological disk. The pattern is scaled like positionsFromAngles' (best 3D
// lengths) and counter-clockwise where the 3D triangles are. Empty (nullopt) if CGAL fails: a
// face it will not add, no border, a parameterization error or a non-finite result.
std::optional<Eigen::MatrixX2d> cgalLscm(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

}  // namespace sf

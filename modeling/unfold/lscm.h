// CGAL's least-squares conformal map: the fallback when ABF++ does not converge, and the
// reference the tests and benchmarks compare ABF++ with.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace sf {

// V (mm), F: a topological disk. The pattern is scaled like positionsFromAngles' (best 3D
// lengths) and counter-clockwise where the 3D triangles are. Empty if CGAL fails.
std::optional<Eigen::MatrixX2d> cgalLscm(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

}  // namespace sf

// Pipeline stage 4b: ABF++ (Sheffer, Levy, Mogilnitsky, Bogomyakov 2005), the angles of a
// pattern that stay closest to the 3D angles while forming a valid planar triangulation.
#pragma once

#include <Eigen/Core>

namespace sf {

struct AbfOptions {
  int max_iterations = 30;
  double tolerance = 1e-9;  // on the largest constraint residual (radians; the sine-product difference for the wheel)
};

struct AbfResult {
  bool converged = false;
  int iterations = 0;          // Newton steps taken
  double residual = 0;         // largest constraint residual at the end
  Eigen::MatrixX3d angles;     // per face and corner (radians), rows as F
};

// V: 3D positions (any unit), F: triangles of a topological disk. Never throws; a factorization
// failure, a non-finite residual or step, or max_iterations without reaching the tolerance
// ends with converged = false, the angles and residual of the last iterate kept.
AbfResult abfPlusPlus(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const AbfOptions& options = {});

// The corner angles of a mesh (radians), rows as F. Works for 2D (z = 0) and 3D positions.
Eigen::MatrixX3d cornerAngles(const Eigen::MatrixXd& V, const Eigen::MatrixX3i& F);

}  // namespace sf

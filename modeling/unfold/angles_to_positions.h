// Pipeline stage 4c: pattern positions from pattern angles (the angle-based LSCM system of
// ABF++), at the scale that best preserves the 3D edge lengths (patterns are cut at 1:1).
#pragma once

#include <Eigen/Core>
#include <optional>

namespace sf {

// F: triangles of a disk; angles: per face and corner (radians). The result is 2D, in the unit of
// V (mm), counter-clockwise where the 3D triangles are, with two far-apart vertices pinned
// to remove the similarity freedom. Empty (nullopt) if the system cannot be solved, or for fewer
// than three vertices, no faces, or all vertices at one point. angles: abfPlusPlus's.
std::optional<Eigen::MatrixX2d> positionsFromAngles(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                                    const Eigen::MatrixX3d& angles);

// Scales a pattern about its first vertex so that sum (l3 - s l2)^2 over the edges is least:
// s = sum l2 l3 / sum l2^2. A pattern with no extent is left as it is.
void scaleToLengths(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, Eigen::MatrixX2d& uv);

}  // namespace sf

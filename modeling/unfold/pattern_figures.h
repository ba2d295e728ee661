// The figures of one pattern against its 3D panel, as CLI-AND-REPORT.md defines them:
// stretch (Sander et al. 2001), angle error, flips, outline self-overlap, areas.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace sf {

struct PatternFigures {
  double area_3d_mm2 = 0, area_2d_mm2 = 0;
  double l2_stretch = 1, linf_stretch = 1;  // after scaling the pattern to the 3D area
  double l2_weight = 0;                     // sum A3(t) L2(t)^2 and
  double area_weight = 0;                   // sum A3(t), to combine panels into the model's l2
  double angle_error_mean_deg = 0, angle_error_max_deg = 0;
  int corner_count = 0;                     // to combine means
  int flipped_triangles = 0;                // pattern triangles with area <= 0 (counter-clockwise is up)
  bool self_overlap = false;                // the outline crosses itself or another loop
};

// V: 3D (mm), F: faces, uv: pattern (mm), loops: the pattern's boundary loops (vertex ids).
PatternFigures measurePattern(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv,
                              const std::vector<std::vector<int>>& loops);

// Pattern triangles with area <= 0 (counter-clockwise is up): PatternFigures::flipped_triangles.
int flippedTriangles(const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv);

// Whether the pattern's outline edges cross (edges sharing an end are not counted). A sweep would
// be O(n log n); outlines have hundreds of edges, where this is already instantaneous.
bool outlinesCross(const Eigen::MatrixX2d& uv, const std::vector<std::vector<int>>& loops);

}  // namespace sf

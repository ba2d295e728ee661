// The figures of one pattern against its 3D panel, as docs/report.md defines them:
// stretch (Sander et al. 2001), angle error, flips, outline self-overlap, areas, and the
// fidelity figures measured on the pattern as cut (never rescaled): area and edge-length error
// and the curvature the flat piece cannot take.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace sf {

struct PatternFigures {
  double area_3d_mm2 = 0, area_2d_mm2 = 0;
  double l2_stretch = 1, linf_stretch = 1;  // after scaling the pattern to the 3D area
  double l2_weight = 0;                     // sum A3(t) L2(t)^2 and
  double area_weight = 0;                   // sum A3(t), to combine panels into the model's l2
  double angle_error_mean_deg = 0, angle_error_max_deg = 0;
  int corner_count = 0;                     // to combine means
  double area_error = 0;                    // signed, unscaled: area_2d / area_3d - 1
  double edge_error_mean = 0, edge_error_p95 = 0, edge_error_max = 0;  // |2D / 3D length - 1| over mesh edges
  double curvature_deg = 0;                 // sum of |angle defect| over the interior vertices (degrees)
  int flipped_triangles = 0;                // pattern triangles with area <= 0 (counter-clockwise is up)
  bool self_overlap = false;                // the outline crosses itself or another loop
};

// V: 3D (mm), F: faces, uv: pattern (mm), loops: the pattern's boundary loops (vertex ids).
// Errors are fractions (0.01: 1 %), angles degrees. Cannot fail.
PatternFigures measurePattern(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv,
                              const std::vector<std::vector<int>>& loops);

// Per vertex, |2 pi - the sum of its corner angles| (radians), 0 on the boundary loops: the
// curvature a flat piece cannot take there. corner_angles: per face, its corners' 3D angles.
std::vector<double> interiorAngleDefects(const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& corner_angles, Eigen::Index vertex_count,
                                         const std::vector<std::vector<int>>& loops);

// A pattern the cut pieces would not sew back into the drawn shape: |area_error| above 1 % or
// edge_error_p95 above 2 % (the report's `pattern-distorted`).
constexpr double kAreaErrorTolerance = 0.01;
constexpr double kEdgeErrorP95Tolerance = 0.02;
inline bool patternDistorted(const PatternFigures& f) {
  return std::abs(f.area_error) > kAreaErrorTolerance || f.edge_error_p95 > kEdgeErrorP95Tolerance;
}

// How far a seam's two pattern edges may differ in length and still be sewn edge to edge (mm;
// the report's `seam-sides-differ`).
constexpr double kSeamSidesTolerance_mm = 0.2;

// The signed area (mm^2, counter-clockwise positive) of the pattern triangle on vertices a, b, c.
double signedArea(const Eigen::MatrixX2d& uv, int a, int b, int c);

// Pattern triangles with area <= 0 (counter-clockwise is up): PatternFigures::flipped_triangles.
int flippedTriangles(const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv);

// Whether the pattern's outline edges cross (edges sharing an end are not counted). A sweep would
// be O(n log n); outlines have hundreds of edges, where this is already instantaneous.
bool outlinesCross(const Eigen::MatrixX2d& uv, const std::vector<std::vector<int>>& loops);

}  // namespace sf

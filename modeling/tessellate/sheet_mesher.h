// Tessellation of one sheet in its unrolled chart: a CGAL 2D constrained Delaunay triangulation
// of the sheet's boundary and the feature curves on it, refined by CGAL's Delaunay mesher to the
// target edge length with angles of at least ~20.7 degrees where the constraints allow.
//
// Two modes: with `split_constraints` the mesher may split constrained edges (Ruppert-style, for
// quality) and reports where it did; without, constrained edges stay as given, so sheets that
// share a boundary conform exactly when their boundaries are given the same points.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace sf {

struct SheetMeshInput {
  std::vector<Eigen::Vector2d> points;       // chart coordinates (mm)
  std::vector<std::array<int, 2>> boundary;  // the sheet's outline, as point index pairs
  std::vector<int> boundary_tag;             // per boundary segment, passed through to the output
  std::vector<char> boundary_inside;         // per boundary segment: a line inside the sheet (does not bound it)
  std::vector<std::array<int, 2>> features;  // feature segments inside the sheet
  std::vector<int> feature_tag;              // per feature segment, passed through to the output
  double target_edge_mm = 6;
  bool split_constraints = false;
};

struct SheetMeshOutput {
  std::vector<Eigen::Vector2d> points;          // the input points first, then the mesher's
  std::vector<std::array<int, 3>> triangles;    // counter-clockwise in the chart
  std::vector<std::array<int, 3>> feature_edges;  // (a, b, tag): feature edges of the output
  struct Split {
    bool boundary;    // on a boundary segment, else on a feature segment
    int tag;          // that segment's tag
    double fraction;  // where along it (0 at its first point)
  };
  std::vector<Split> splits;  // points the mesher put on constrained segments (split_constraints only)
  std::vector<int> dropped_feature_tags;  // feature segments left out: they cross a constraint where no point was given
  bool shape_relaxed = false;       // the angle bound cascaded (crowded input): meshed to a 5.7 degree bound
  bool refinement_stopped = false;  // the mesher would not finish (input too fine to separate): no triangles
  bool mesher_failed = false;       // ... because one of CGAL's assertions failed in it
  bool no_area = false;             // ... because the input has no area (its points all on one line)
};

// Never an error of its own: failure is refinement_stopped (no points or triangles), which
// tessellateHull reports as Code::TessellationFailed; shape_relaxed becomes its
// Code::MeshQualityRelaxed warning. CGAL's assertions during refinement are caught. Requires one
// tag (and inside flag) per segment and every index a point of `points`.
SheetMeshOutput meshSheet(const SheetMeshInput& in);

}  // namespace sf

// The trimmed hull split into sheets: connected pieces of one silhouette stroke's prism wall.
// A sheet is unrolled isometrically into its stroke's chart, where it is tessellated (§3.3).
#pragma once

#include "mesh/model_mesh.h"
#include "sketch/sketch.h"

#include <Eigen/Core>

#include <vector>

namespace sf {

// The unrolled prism of a silhouette stroke: s = arclength along the stroke from its point 0,
// d = the view's depth coordinate, both mm. The map to world space is an isometry on each wall
// segment; a closed stroke's prism is cut along the depth line through point 0 (s = 0 and
// s = length() are the two sides of that cut).
class StrokeChart {
 public:
  // `stroke`: a silhouette of `view` (std::out_of_range for an index past its strokes).
  StrokeChart(const Sketch& sketch, View view, int stroke);

  // Chart coordinates of a world point on the wall of `segment` (the segment's line is used,
  // so a point on a neighbouring collinear segment maps correctly too).
  Eigen::Vector2d toChart(const Eigen::Vector3d& world, int segment) const;
  // World point (mm) of chart coordinates, on the segment holding s.
  Eigen::Vector3d toWorld(const Eigen::Vector2d& sd) const;
  // The stroke segment holding arclength s (the last one for s at or beyond the end).
  int segmentAt(double s) const;
  double length() const { return cumulative_.back(); }
  // Arclength (mm) at the start of stroke segment k.
  double segmentStartArclength(int k) const { return cumulative_[static_cast<size_t>(k)]; }
  bool closed() const { return closed_; }
  View view() const { return view_; }

 private:
  View view_;
  bool closed_;
  std::vector<Eigen::Vector2d> points_;  // canvas (mm)
  std::vector<double> cumulative_;       // arclength at each segment start, then the total
};

struct Sheet {
  View view = View::Front;
  int stroke = -1;         // silhouette stroke (index in the view) whose wall holds the sheet
  std::vector<int> faces;  // hull face indices
};

struct HullSheets {
  std::vector<Sheet> sheets;
  std::vector<int> sheet_of_face;  // per hull face
  // Per hull edge: true where a feature curve must bend or a tessellation must conform
  // (sheet boundaries, creases between non-coplanar faces, the hull's own boundary).
  std::vector<char> break_edge;
  std::vector<char> sheet_boundary;  // per hull edge: between two sheets, or on the hull boundary
  // Per hull edge inside a sheet, kept as a mesh edge (a line the sheet's tessellation conforms
  // to): where the hull only touches another silhouette's extrusion (a cylinder's tangent lines,
  // for zippering), and the prism's corner lines at stroke points at least `corner_spacing_mm`
  // of arclength apart. A corner line is straight; kept as a chain of mesh edges it lets the
  // surface keep a crease there with every vertex on it developable.
  std::vector<char> inside_line;
};

// Requires a hull whose faces all have a HullSource and up-to-date face normals. With
// `symmetry: x` no sheet crosses x = 0, so the hull should be split there (hull/symmetry_plane.h).
// Throws std::runtime_error for a face without a source (tessellateHull turns it into
// Code::TessellationFailed). Corner lines closer together than the spacing are not all kept:
// they would crowd the tessellation.
HullSheets findSheets(const Sketch& sketch, const ModelMesh& hull, double corner_spacing_mm);

}  // namespace sf

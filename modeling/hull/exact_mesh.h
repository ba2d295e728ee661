// Exact geometry shared by the visual-hull translation units (not a public header: it pulls in
// CGAL). The hull is built and trimmed with exact constructions (CGAL Epeck) so that walls of
// different views meet exactly; the result is rounded to double only at the end.
#pragma once

#include "sketch/outline.h"
#include "sketch/sketch.h"
#include "sketch/view_frame.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Core>

#include <array>
#include <vector>

namespace sf::hull {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<EK::Point_3>;
using ExactPolygon = std::vector<EK::Point_2>;

// One silhouette outline of a view, in its canvas (mm), counter-clockwise.
struct RegionOutline {
  int stroke = -1;                // index into the view's strokes
  Outline outline;                // cleaned stroke; outline segment k -> stroke segment
  std::vector<int> ccw_segment;   // segment k of `polygon` is outline segment ccw_segment[k]
  ExactPolygon polygon;           // counter-clockwise copy of outline.points
  bool hole = false;              // inside an odd number of other outlines of the view
};

// The silhouette region of one view: solids minus holes.
struct ViewRegion {
  View view = View::Front;
  std::vector<RegionOutline> outlines;
  bool empty() const { return outlines.empty(); }
};

// The view's silhouette strokes as exact outlines (canvas mm), holes found by nesting; empty for
// a view without silhouettes. Requires a sketch that passed validateSketch() (closed, simple
// outlines); cannot fail.
ViewRegion buildViewRegion(const Sketch& sketch, View view);

inline EK::Point_3 toWorld(const ViewFrame& f, const EK::Point_2& uv, const EK::FT& depth) {
  EK::FT c[3];
  c[f.u_axis] = uv.x();
  c[f.v_axis] = uv.y();
  c[f.depth_axis] = depth;
  return {c[0], c[1], c[2]};
}
inline EK::Point_2 toCanvas(const ViewFrame& f, const EK::Point_3& p) { return {p[f.u_axis], p[f.v_axis]}; }
// The point rounded to double (world mm).
inline Eigen::Vector3d rounded(const EK::Point_3& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}; }
// The corners of a face, rounded.
inline std::array<Eigen::Vector3d, 3> roundedCorners(const ExactMesh& mesh, ExactMesh::Face_index f) {
  std::array<Eigen::Vector3d, 3> p;
  size_t i = 0;
  for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) p[i++] = rounded(mesh.point(v));
  return p;
}

// The closed prism extruding a counter-clockwise, simple canvas polygon (mm) along the view's
// depth axis from depth d0 to d1 (world mm, d0 != d1), triangulated, outward oriented.
ExactMesh extrudeOutline(const ExactPolygon& polygon, const ViewFrame& frame, double d0, double d1);

}  // namespace sf::hull

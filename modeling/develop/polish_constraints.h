// The hard constraints of the developability polish, as planes every vertex must stay on.
//
// Each constraint is a plane through the vertex's current position, given by its unit normal
// (world): a fixed vertex has three (x, y, z), a one-view feature vertex two (its view's canvas
// axes: only its depth is free), and an s-edge end one, the plane through its stroke segment
// along the view's depth: it may slide along that segment, so its projection stays exactly on
// the silhouette stroke while the surface finds its developable shape. (An end at a corner of
// the stroke is held in both canvas coordinates.) Because every constraint is linear, motion in
// the complement of a vertex's normals keeps all of them exactly.
//
// Two things a plane cannot say are checked after each solve and turned into constraints for
// the next one (an active set): an s-edge end that slid past the end of its segment goes back to
// that end and is held there, and a vertex whose projection reaches outside a view's silhouettes
// is put onto the outline and slides along it.
#pragma once

#include "mesh/model_mesh.h"
#include "mesh/vertex_constraint.h"
#include "silhouette/zippering.h"
#include "sketch/sketch.h"

#include <Eigen/Core>

#include <vector>

namespace sf {

struct PolishConstraints {
  // A vertex whose canvas point in `view` must stay on segment [a, b] (canvas mm).
  struct Slide {
    int vertex;
    View view;
    Eigen::Vector2d a, b;
  };
  std::vector<std::vector<Eigen::Vector3d>> normals;  // per vertex
  std::vector<Slide> slides;

  explicit PolishConstraints(size_t vertices = 0) : normals(vertices) {}
  void holdCanvas(int vertex, View view);
  // On the line through a and b, or held where the point sits at one of them.
  void slideOn(int vertex, View view, const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  // Orthonormal world directions in which the vertex may move (0 to 3 of them).
  std::vector<Eigen::Vector3d> freeDirections(int vertex) const;
};

// The features' constraints (`constraints`, one per vertex of M) and the s-edge ends of
// `selection`, at the mesh's current positions (the s-edge ends on their strokes, as silhouette
// matching left them). `selection`'s strokes index `sketch`. Cannot fail.
PolishConstraints polishConstraints(const Sketch& sketch, const TriMesh& M, const std::vector<VertexConstraint>& constraints,
                                    const std::vector<StrokeSelection>& selection);

// The side of an outline segment a vertex near it must not cross: its canvas point q in `view`
// should satisfy normal . q <= offset (normal: the segment's outward unit normal, canvas).
struct OutlineSide {
  int vertex;
  View view;
  Eigen::Vector2d normal;
  double offset;
};
// For every vertex within `band_mm` of a view's silhouette outline, or outside it: the side of
// the nearest outline segment, moved `leeway_mm` outward. The polish penalizes crossing it, so the
// surface finds its developable shape inside the silhouettes (up to the leeway) instead of being
// pushed back afterwards.
std::vector<OutlineSide> outlineSides(const Sketch& sketch, const TriMesh& M, double band_mm, double leeway_mm);

// After a solve: brings back the s-edge ends that left their segment and the vertices that reach
// beyond a silhouette by more than `tolerance_mm` (canvas mm), with the constraints that keep
// them there. A vertex is moved only along its free directions: one that cannot reach its point
// so stays where it is (an s-edge end is held on its canvas point all the same). Moves M's
// positions in place, face normals updated; cannot fail. Returns the number of vertices moved.
int activateConstraints(const Sketch& sketch, TriMesh& M, PolishConstraints& c, double tolerance_mm);

}  // namespace sf

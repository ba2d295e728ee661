// Trimming the exact hull by border strokes (private to the hull stage; rule in visual_hull.h).
#pragma once

#include "diagnostics/diagnostic.h"
#include "hull/exact_mesh.h"
#include "mesh/model_mesh.h"

#include <array>

namespace sf::hull {

struct BorderCuts {
  struct Covered {
    SegmentRef segment;     // an outline segment a border runs along: its wall goes...
    View view;
    EK::Segment_2 part;     // ...where it projects on this part of it, the border's extent along
                            // the segment (exact, in the view's canvas)
  };
  std::vector<Covered> covered;
  struct Side {
    View view;
    ExactPolygon polygon;  // the smaller side of a crossing border, in the view's canvas
    std::string stroke;
  };
  std::vector<Side> removed_sides;
};

// Cuts `hull` (corefined in place) along the extrusion of every border part that crosses a
// silhouette, and returns what trimming removes. depth_range[axis] bounds the hull along each
// world axis (mm). Never an error: a border in a view without silhouette, or one that neither
// runs along its silhouette nor crosses it from edge to edge, trims nothing and gets a
// Code::BorderEnclosesNothing warning naming it.
BorderCuts cutAlongBorders(ExactMesh& hull, const Sketch& sketch, const std::array<ViewRegion, 3>& regions,
                           const std::array<std::array<double, 2>, 3>& depth_range, Diagnostics& diag);

// True when the face lies in something `cuts` removes.
bool isTrimmed(const ExactMesh& hull, ExactMesh::Face_index f, const HullSource& source, const BorderCuts& cuts);

// True when the edge lies along a covered outline segment in its view: the hull only touches
// that wall there (a ridge of one view just reaching the flat top of another), so the wall left
// no face to trim, and the opening goes on along the edge as a cut.
bool isCutAlong(const ExactMesh& hull, ExactMesh::Edge_index e, const BorderCuts& cuts);

}  // namespace sf::hull

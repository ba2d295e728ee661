// The model's orthographic projection into a view (world mm -> canvas mm), as the silhouette
// constraints and the report's coverage/protrusion figures see it.
#pragma once

#include "mesh/model_mesh.h"
#include "sketch/sketch.h"

namespace sf {

// Area in mm^2 of the union of the projections of all faces into the view's canvas, computed
// exactly (CGAL Boolean set operations on Epeck) from the double coordinates (world mm). Faces
// seen edge-on add nothing; cannot fail.
double projectedArea(const TriMesh& mesh, View view);

}  // namespace sf

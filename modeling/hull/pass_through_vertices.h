// Removal of hull vertices that carry no shape (private to the hull stage).
//
// Corefinement leaves T-vertices wherever an edge of one prism crossed a facet of another: a
// vertex in the middle of a straight crease or boundary line, or inside a flat facet. They change
// nothing geometrically, but each one is a point the tessellation must keep, and two of them a
// fraction of a millimetre apart force a band of tiny triangles along a rim. Such a vertex is
// collapsed onto a neighbour along its line (or, inside a facet, onto any neighbour) when every
// face it leaves keeps its plane, its silhouette source and its orientation. A vertex at the same
// point as a neighbour (where a crease of one prism just touches a facet of another, the exact
// intersection leaves two, or where three views' creases meet a fraction of a micrometre apart)
// is merged into it, and the faces between them, too thin to mesh, go. World mm.
#pragma once

#include "mesh/model_mesh.h"

namespace sf::hull {

// Returns the number of vertices removed. `tolerance_mm` bounds how far a removed vertex may lie
// off the line or plane it is removed from (its position is rounded from exact coordinates);
// `merge_mm` how close a neighbour must be to be merged into. Garbage-collects the mesh (vertex,
// edge and face indices change) and updates its normals; cannot fail.
int removePassThroughVertices(ModelMesh& hull, double tolerance_mm, double merge_mm);

}  // namespace sf::hull

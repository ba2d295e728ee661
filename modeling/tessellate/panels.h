// Panels: the regions of the mesh bounded by seams and borders (folds do not split a panel).
#pragma once

#include "mesh/model_mesh.h"
#include "mesh/vertex_constraint.h"

#include <vector>

namespace sf {

// True for the edges a panel is cut along: those on a seam or a border stroke.
bool separatesPanels(const ModelMesh& model, TriMesh::EdgeHandle e);

// Sets ModelMesh::panel for every face: the connected regions across edges that do not
// separate panels, labelled 0, 1, ... in the order of their first face. Returns the count.
int labelPanels(ModelMesh& model);

// A panel whose faces all lie on one silhouette's extrusion (their hull sources of one view and
// stroke: a gusset or an end panel cut out by seams along an outline) lies on a general cylinder,
// which unrolls with no distortion. Its vertices keep their canvas position in that view and
// slide only along its depth (a vertex already held in another view is fixed), so smoothing and
// the loop keep it on its wall. A panel with a fold is left free: the fold bends it off the wall.
// `constraints`: per vertex of `model`, whose panels are labelled.
void holdPanelsOnTheirWalls(const ModelMesh& model, std::vector<VertexConstraint>& constraints);

}  // namespace sf

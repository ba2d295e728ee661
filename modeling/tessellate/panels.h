// Panels: the regions of the mesh bounded by seams and borders (folds do not split a panel).
#pragma once

#include "mesh/model_mesh.h"

namespace sf {

// True for the edges a panel is cut along: those on a seam or a border stroke.
bool separatesPanels(const ModelMesh& model, TriMesh::EdgeHandle e);

// Sets ModelMesh::panel for every face: the connected regions across edges that do not
// separate panels, labelled 0, 1, ... in the order of their first face. Returns the count.
int labelPanels(ModelMesh& model);

}  // namespace sf

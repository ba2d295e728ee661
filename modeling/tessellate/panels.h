// Panels: the regions of the mesh bounded by seams and borders (folds do not split a panel).
#pragma once

#include "mesh/model_mesh.h"

namespace sf {

// Sets ModelMesh::panel for every face (0, 1, ... in order of first face); returns the count.
int labelPanels(ModelMesh& model);

// Euler characteristic V - E + F of one panel's faces (1 for a topological disk).
int panelEulerCharacteristic(const ModelMesh& model, int panel);
// Boundary loops of one panel, cut along its seams.
int panelBoundaryLoops(const ModelMesh& model, int panel);

}  // namespace sf

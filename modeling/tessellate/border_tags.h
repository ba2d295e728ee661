// Border tags: which border stroke each boundary edge of the tessellated hull belongs to.
#pragma once

#include "mesh/model_mesh.h"
#include "sketch/sketch.h"

namespace sf {

// Tags each boundary edge whose midpoint projects within kBorderOnOutline_mm (canvas mm, the
// trimming tolerance) of a border stroke in that stroke's view with the nearest such border, and
// its partner if paired; a boundary edge near no border keeps its tag. Cannot fail.
void tagBorderEdges(const Sketch& sketch, ModelMesh& model);

}  // namespace sf

// Border tags: which border stroke each boundary edge of the tessellated hull belongs to.
#pragma once

#include "mesh/model_mesh.h"
#include "sketch/sketch.h"

namespace sf {

// Tags every boundary edge with the border stroke it projects onto in that stroke's view (the
// nearest within kBorderOnOutline_mm, the trimming tolerance), with its partner if paired.
void tagBorderEdges(const Sketch& sketch, ModelMesh& model);

}  // namespace sf

// Conversion of the exact hull to the modeling mesh (private to the hull stage).
#pragma once

#include "hull/exact_mesh.h"
#include "mesh/model_mesh.h"

namespace sf::hull {

// Copies the faces with keep[f] set, rounding coordinates to double; edges with cut[e] set become
// boundary on both sides. A vertex where the kept faces form several fans (two trimmed regions
// touching at a point, or a cut through it) becomes one vertex per fan, so the result is a
// manifold surface (world mm, panel 0 on every face, face normals set). `sources` and `keep`
// have one entry per face index of `mesh`, `cut` one per edge index (removed ones included).
// Throws std::runtime_error if OpenMesh still refuses a kept face (an edge with more than two
// kept faces); buildVisualHull turns that into Code::HullFailed.
ModelMesh toModelMesh(const ExactMesh& mesh, const std::vector<HullSource>& sources, const std::vector<char>& keep,
                      const std::vector<char>& cut);

}  // namespace sf::hull

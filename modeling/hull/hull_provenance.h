// Which silhouette segment's extrusion each exact hull face lies on (private to the hull stage).
#pragma once

#include "hull/exact_mesh.h"
#include "mesh/model_mesh.h"

#include <array>

namespace sf::hull {

// One entry per face index of `mesh`. A face lies on the wall of outline segment s of view v
// when its plane contains v's depth axis and its projection lies on s.
std::vector<HullSource> tagHullSources(const ExactMesh& mesh, const std::array<ViewRegion, 3>& regions);

}  // namespace sf::hull

// Which silhouette segment's extrusion each exact hull face lies on (private to the hull stage).
#pragma once

#include "hull/exact_mesh.h"
#include "mesh/model_mesh.h"

#include <array>

namespace sf::hull {

// One entry per face index of `mesh` (removed faces included). A face lies on the wall of
// outline segment s of view v when its plane contains v's depth axis and its projection lies on
// s (tested on rounded coordinates, within 1e-9 of the hull's size). A sliver that matches no
// wall takes a neighbour's source; a face can still be left with none (count 0) when nothing
// around it matched, which findSheets refuses. Cannot fail.
std::vector<HullSource> tagHullSources(const ExactMesh& mesh, const std::array<ViewRegion, 3>& regions);

}  // namespace sf::hull

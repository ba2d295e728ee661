// A symmetric design's tessellation made exactly symmetric (`symmetry: x`, FORMAT.md).
//
// The hull was split along x = 0 and each side meshed as its own sheets (hull/symmetry_plane.h),
// so the halves meet along a chain of vertices on the plane, but the mesher lays them out only
// roughly alike. The x >= 0 half is kept and its mirror image replaces the other: positions,
// hull positions and constraint targets reflected, each face's provenance the mirror segment of
// its outline, each feature edge tagged with the mirror stroke (sketch/symmetry.h), panels
// labelled again. Tessellation::mirror then pairs every vertex with its mirror image, which the
// later stages keep (mesh/mirror_symmetry.h). World mm.
#pragma once

#include "diagnostics/diagnostic.h"
#include "sketch/sketch.h"
#include "tessellate/tessellation.h"

#include <optional>
#include <vector>

namespace sf {

// Returns, per vertex of the mirrored tessellation, the vertex of the given one it is or
// reflects; nullopt, with a warning, when the halves cannot be mirrored (a face crosses the
// plane, or an outline is not its own mirror image): the tessellation is then left as it was.
std::optional<std::vector<int>> mirrorPositiveHalf(const Sketch& sketch, Tessellation& t, Diagnostics& diag);

}  // namespace sf

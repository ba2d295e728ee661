// A symmetric design's tessellation made exactly symmetric (`symmetry: x`, docs/format.md).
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

// `t`: the tessellation of a hull split at x = 0, of the sketch as mirrorForSymmetry made it.
// Returns, per vertex of the mirrored tessellation, the vertex of the given one it is or
// reflects (t.mirror is set; t.features, laid on the hull, are kept). nullopt, with a
// Code::NotSymmetric warning, when the halves cannot be mirrored (a face crosses or lies in the
// plane, the halves do not join along it, or an outline is not its own mirror image): the
// tessellation is then left as it was.
std::optional<std::vector<int>> mirrorPositiveHalf(const Sketch& sketch, Tessellation& t, Diagnostics& diag);

}  // namespace sf

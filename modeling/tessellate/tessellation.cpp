// Stage 2a's driver (tessellation.h): the sheets found, the features laid on them, their chains
// of shared points, every sheet meshed on its chains until the sheets conform, and the whole
// assembled (the steps: tessellation_steps.h).
#include "tessellate/tessellation.h"

#include "tessellate/tessellation_steps.h"

#include <algorithm>
#include <stdexcept>

namespace sf {
namespace {

// The hull's corner lines kept as mesh edges are at least this many target edges apart
// (hull_sheets.h): closer ones would force triangles narrower than the target.
constexpr double kCornerSpacing = 0.75;

// The mesher may split constrained edges where quality needs it. Its splits on a shared boundary
// go into that boundary's chain for both sheets, and the sheets whose chains changed are meshed
// again, until no sheet adds a point (the meshes then conform). If that takes too many rounds, a
// last round keeps the constraints as they are.
constexpr int kRounds = 6;

std::optional<Tessellation> meshHull(const Sketch& sketch, const ModelMesh& hull, double h, Diagnostics& diag) {
  HullSheets sheets = findSheets(sketch, hull, kCornerSpacing * h);
  // A crease seamed along an outline is kept as mesh edges, also where it is no sheet boundary
  // (a wall that shares its sheet with the one beside it, across a corner line); the features
  // laid next bend there, so that none crosses it between two of its points.
  const std::vector<CreaseSeam> creases = findCreaseSeams(sketch, hull, diag);
  for (const CreaseSeam& c : creases)
    for (int e : c.hull_edges)
      if (!sheets.sheet_boundary[static_cast<size_t>(e)]) sheets.inside_line[static_cast<size_t>(e)] = sheets.break_edge[static_cast<size_t>(e)] = 1;
  const std::vector<FeatureCurve> features = layFeatureCurves(sketch, hull, sheets, diag);
  const tessellate::HullInput in{sketch, hull, sheets, features, creases, h};
  tessellate::SharedPoints points;
  tessellate::Chains chains = tessellate::layChains(in, points);
  Tessellation t;
  t.features = features;
  t.stats.sheets = static_cast<int>(sheets.sheets.size());
  t.stats.feature_runs = static_cast<int>(features.size());
  std::vector<tessellate::SheetTriangles> triangles(sheets.sheets.size());
  std::set<std::string> warned;
  std::vector<char> dirty(sheets.sheets.size(), 1);
  const TriMesh& m = hull.mesh;
  for (int round = 0; round <= kRounds; ++round) {
    const bool split = round < kRounds;
    for (size_t s = 0; s < sheets.sheets.size(); ++s)
      if (dirty[s] && !tessellate::meshSheetOnChains(in, static_cast<int>(s), split, points, chains, triangles[s], warned, diag))
        return std::nullopt;
    t.stats.mesh_rounds = round + 1;
    if (!split || (chains.boundary_splits.empty() && chains.feature_splits.empty())) break;
    std::fill(dirty.begin(), dirty.end(), 0);
    for (const auto& [e, ts] : chains.boundary_splits)
      for (int side = 0; side < 2; ++side) {
        const auto f = m.face_handle(m.halfedge_handle(TriMesh::EdgeHandle(e), side));
        if (f.is_valid()) dirty[static_cast<size_t>(sheets.sheet_of_face[f.idx()])] = 1;
      }
    for (const auto& [piece, fr] : chains.feature_splits) {
      const int face = chains.feature[static_cast<size_t>(piece.first)].face[static_cast<size_t>(piece.second)];
      dirty[static_cast<size_t>(sheets.sheet_of_face[static_cast<size_t>(face)])] = 1;
    }
    tessellate::insertSplits(chains, points);
  }
  if (!tessellate::assembleTessellation(in, points, chains, triangles, t, diag)) return std::nullopt;
  return t;
}

}  // namespace

std::optional<Tessellation> tessellateHull(const Sketch& sketch, const ModelMesh& hull, double target_edge_mm,
                                           Diagnostics& diag) {
  // findSheets throws on a hull face without provenance (an inconsistent hull): this stage's
  // contract is an error, not an exception.
  try {
    return meshHull(sketch, hull, target_edge_mm, diag);
  } catch (const std::runtime_error& e) {
    diag.error(Code::TessellationFailed, std::string("The visual hull could not be tessellated: ") + e.what() + ".");
    return std::nullopt;
  }
}

}  // namespace sf

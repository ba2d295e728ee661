// The wall of a run of one silhouette outline: the faces of a mesh lying on the extrusion of some
// of the outline's segments (paper §3.3's H(S), for a run). The mesh is the visual hull, or a
// model whose faces keep the hull's provenance (HullSource). Its creases are the edges where it
// meets the walls of other views: what a seam along the outline cuts (crease_seams.h) and what a
// suggested one would (suggest/outline_seam_cuts.h).
#pragma once

#include "mesh/model_mesh.h"
#include "sketch/sketch.h"

#include <functional>
#include <set>
#include <vector>

namespace sf {

class OutlineWall {
 public:
  // `outline`: a silhouette's index among `view`'s strokes; `segments`: the run's segments.
  OutlineWall(const ModelMesh& mesh, View view, int outline, const std::vector<int>& segments);

  bool onRun(TriMesh::FaceHandle f) const { return f.is_valid() && segment(f, true) >= 0; }
  bool onOutline(TriMesh::FaceHandle f) const { return f.is_valid() && segment(f, false) >= 0; }
  // The run's segment a face of the wall lies on (-1 for a face off it).
  int segmentOf(TriMesh::FaceHandle f) const { return segment(f, true); }
  // Per crease edge (between a face on the run and a face on no wall of the outline, both
  // accepted by `keep` when given), its halfedge on the wall's side.
  std::vector<TriMesh::HalfedgeHandle> creases(const std::function<bool(TriMesh::FaceHandle)>& keep = {}) const;

 private:
  int segment(TriMesh::FaceHandle f, bool run_only) const;
  const ModelMesh& mesh_;
  View view_;
  int outline_;
  std::set<int> run_;
};

}  // namespace sf

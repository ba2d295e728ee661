#include "tessellate/outline_wall.h"

namespace sf {

OutlineWall::OutlineWall(const ModelMesh& mesh, View view, int outline, const std::vector<int>& segments)
    : mesh_(mesh), view_(view), outline_(outline), run_(segments.begin(), segments.end()) {}

int OutlineWall::segment(TriMesh::FaceHandle f, bool run_only) const {
  const HullSource& s = mesh_.hullSource(f);
  for (int i = 0; i < s.count; ++i) {
    const SegmentRef& seg = s.segments[static_cast<size_t>(i)];
    if (seg.view == view_ && seg.stroke == outline_ && (!run_only || run_.count(seg.segment))) return seg.segment;
  }
  return -1;
}

std::vector<TriMesh::HalfedgeHandle> OutlineWall::creases(const std::function<bool(TriMesh::FaceHandle)>& keep) const {
  const TriMesh& m = mesh_.mesh;
  std::vector<TriMesh::HalfedgeHandle> out;
  for (auto e : m.edges()) {
    const auto h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
    const auto f0 = m.face_handle(h0), f1 = m.face_handle(h1);
    if (!f0.is_valid() || !f1.is_valid() || (keep && (!keep(f0) || !keep(f1)))) continue;
    if (onRun(f0) && !onOutline(f1)) out.push_back(h0);
    else if (onRun(f1) && !onOutline(f0)) out.push_back(h1);
  }
  return out;
}

}  // namespace sf

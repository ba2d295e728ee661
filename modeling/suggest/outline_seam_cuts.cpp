#include "suggest/outline_seam_cuts.h"

#include "sketch/outline.h"
#include "sketch/outline_seams.h"

#include <map>
#include <set>

namespace sf {
namespace {

// The wall (view, silhouette, segment) a model face lies on, or an invalid ref.
SegmentRef wallOf(const ModelMesh& model, TriMesh::FaceHandle f) {
  const HullSource& s = model.hullSource(f);
  return s.count > 0 ? s.segments[0] : SegmentRef{};
}

}  // namespace

std::vector<OutlineSeamCut> outlineSeamCuts(const ModelMesh& model, const Sketch& sketch, int panel) {
  const TriMesh& m = model.mesh;
  // Per silhouette, the segments whose wall has faces in the piece.
  std::map<std::pair<View, int>, std::set<int>> segments;
  for (auto f : m.faces()) {
    const SegmentRef w = wallOf(model, f);
    if (model.panel(f) == panel && w.valid()) segments[{w.view, w.stroke}].insert(w.segment);
  }
  std::vector<OutlineSeamCut> out;
  if (segments.size() < 2) return out;  // one extrusion: nothing to cut apart
  for (const auto& [key, in_piece] : segments) {
    const auto& [view, outline] = key;
    const Stroke& o = strokeAt(sketch, {view, outline});
    const int n = o.segmentCount();
    // Maximal runs of consecutive segments in the piece, round the closed outline.
    std::vector<std::vector<int>> runs;
    if (static_cast<int>(in_piece.size()) == n) {
      runs.emplace_back();
      for (int k = 0; k < n; ++k) runs.back().push_back(k);
    } else {
      int start = 0;
      while (in_piece.count(start)) ++start;  // a segment not in the piece: runs begin after it
      for (int i = 1; i <= n; ++i) {
        const int k = (start + i) % n;
        if (!in_piece.count(k)) continue;
        if (runs.empty() || !in_piece.count((k + n - 1) % n)) runs.emplace_back();
        runs.back().push_back(k);
      }
    }
    for (const auto& run : runs) {
      OutlineSeamCut cut;
      cut.view = view;
      cut.outline = outline;
      cut.segments = run;
      cut.closed = static_cast<int>(run.size()) == n;
      for (int k : run) cut.points.push_back(o.segmentStart(k));
      if (!cut.closed) cut.points.push_back(o.segmentEnd(run.back()));
      if (PolylineArclength(cut.points, cut.closed).total() < kMinOutlineRun_mm) continue;
      const std::set<int> covered(run.begin(), run.end());
      auto onRun = [&](TriMesh::FaceHandle f) {
        const SegmentRef w = wallOf(model, f);
        return w.valid() && w.view == view && w.stroke == outline && covered.count(w.segment);
      };
      auto onOutline = [&](TriMesh::FaceHandle f) {
        const SegmentRef w = wallOf(model, f);
        return w.valid() && w.view == view && w.stroke == outline;
      };
      for (auto e : m.edges()) {
        const auto f0 = m.face_handle(m.halfedge_handle(e, 0)), f1 = m.face_handle(m.halfedge_handle(e, 1));
        if (!f0.is_valid() || !f1.is_valid() || model.panel(f0) != panel || model.panel(f1) != panel) continue;
        if ((onRun(f0) && !onOutline(f1)) || (onRun(f1) && !onOutline(f0))) cut.edges.push_back(e.idx());
      }
      if (!cut.edges.empty()) out.push_back(std::move(cut));
    }
  }
  return out;
}

}  // namespace sf

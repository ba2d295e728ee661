#include "suggest/outline_seam_cuts.h"

#include "sketch/outline.h"
#include "sketch/outline_seams.h"
#include "tessellate/outline_wall.h"

#include <map>
#include <set>

namespace sf {

std::vector<OutlineSeamCut> outlineSeamCuts(const ModelMesh& model, const Sketch& sketch, int panel) {
  const TriMesh& m = model.mesh;
  // Per silhouette, the segments whose wall has faces in the piece.
  std::map<std::pair<View, int>, std::set<int>> segments;
  for (auto f : m.faces()) {
    if (model.panel(f) != panel) continue;
    const HullSource& s = model.hullSource(f);
    for (int i = 0; i < s.count; ++i) {
      const SegmentRef& w = s.segments[static_cast<size_t>(i)];
      segments[{w.view, w.stroke}].insert(w.segment);
    }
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
      const OutlineWall wall(model, view, outline, run);
      for (const auto h : wall.creases([&](TriMesh::FaceHandle f) { return model.panel(f) == panel; }))
        cut.edges.push_back(m.edge_handle(h).idx());
      if (!cut.edges.empty()) out.push_back(std::move(cut));
    }
  }
  return out;
}

}  // namespace sf

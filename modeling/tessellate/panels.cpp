#include "tessellate/panels.h"

#include <map>
#include <set>

namespace sf {

bool separatesPanels(const ModelMesh& model, TriMesh::EdgeHandle e) {
  const FeatureTag& t = model.feature(e);
  return t.valid() && (t.type == StrokeType::Seam || t.type == StrokeType::Border);
}

int labelPanels(ModelMesh& model) {
  TriMesh& m = model.mesh;
  for (auto f : m.faces()) model.panel(f) = -1;
  int next = 0;
  for (auto f : m.faces()) {
    if (model.panel(f) >= 0) continue;
    std::vector<TriMesh::FaceHandle> stack{f};
    model.panel(f) = next;
    while (!stack.empty()) {
      const auto g = stack.back();
      stack.pop_back();
      for (auto h : m.fh_range(g)) {
        const auto nb = m.opposite_face_handle(h);
        if (!nb.is_valid() || model.panel(nb) >= 0 || separatesPanels(model, m.edge_handle(h))) continue;
        model.panel(nb) = next;
        stack.push_back(nb);
      }
    }
    ++next;
  }
  return next;
}

void holdPanelsOnTheirWalls(const ModelMesh& model, std::vector<VertexConstraint>& constraints) {
  const TriMesh& m = model.mesh;
  // Per panel: the one (view, stroke) all its faces lie on, or none.
  struct Wall {
    View view = View::Front;
    int stroke = -1;
    bool single = true;
  };
  std::map<int, Wall> walls;
  for (auto f : m.faces()) {
    const HullSource& s = model.hullSource(f);
    Wall& w = walls[model.panel(f)];
    if (s.count != 1) w.single = false;
    if (!w.single) continue;
    const SegmentRef& seg = s.segments[0];
    if (w.stroke < 0) w.view = seg.view, w.stroke = seg.stroke;
    else if (w.view != seg.view || w.stroke != seg.stroke) w.single = false;
  }
  for (auto e : m.edges())
    if (model.feature(e).valid() && model.feature(e).type == StrokeType::Fold)
      for (int side = 0; side < 2; ++side)
        if (const auto f = m.face_handle(m.halfedge_handle(e, side)); f.is_valid()) walls[model.panel(f)].single = false;
  for (auto v : m.vertices()) {
    std::set<int> panels;
    for (auto f : m.vf_range(v)) panels.insert(model.panel(f));
    for (int p : panels) {
      const Wall& w = walls[p];
      if (!w.single || w.stroke < 0) continue;
      VertexConstraint& c = constraints[static_cast<size_t>(v.idx())];
      if (c.kind == VertexConstraint::Kind::Free) c.kind = VertexConstraint::Kind::SlideAlongDepth, c.view = w.view;
      else if (c.kind == VertexConstraint::Kind::SlideAlongDepth && c.view != w.view) c.kind = VertexConstraint::Kind::Fixed;
    }
  }
}

}  // namespace sf

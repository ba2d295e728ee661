#include "develop/hold_on_hull.h"

#include "develop/angle_defect.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

namespace sf {
namespace {

using Wall = std::pair<View, int>;  // a view's silhouette stroke: the extrusion a face lies on

struct PanelState {
  std::set<Wall> walls;
  bool folded = false;
  double curvature_deg = 0;  // sum of |defect| over its interior vertices
};

}  // namespace

int holdDevelopablePanelsOnHull(const ModelMesh& hull, std::vector<VertexConstraint>& constraints) {
  const TriMesh& m = hull.mesh;
  std::map<int, PanelState> panels;
  for (auto f : m.faces()) {
    const HullSource& s = hull.hullSource(f);
    PanelState& p = panels[hull.panel(f)];
    for (int i = 0; i < s.count; ++i) p.walls.insert({s.segments[static_cast<size_t>(i)].view, s.segments[static_cast<size_t>(i)].stroke});
  }
  for (auto e : m.edges())
    if (hull.feature(e).valid() && hull.feature(e).type == StrokeType::Fold)
      for (int side = 0; side < 2; ++side)
        if (const auto f = m.face_handle(m.halfedge_handle(e, side)); f.is_valid()) panels[hull.panel(f)].folded = true;
  const DevelopabilityFigures d = measureDevelopability(hull, 0);
  for (auto v : m.vertices())
    if (isPanelInterior(hull, v) && !m.is_isolated(v)) panels[hull.panel(*m.vf_range(v).begin())].curvature_deg += d.defect_deg[v.idx()];
  auto held = [&](int panel) {
    const PanelState& p = panels[panel];
    return !p.folded && !p.walls.empty() && (p.walls.size() == 1 || p.curvature_deg < kDevelopableOnHull_deg);
  };
  for (auto v : m.vertices()) {
    std::set<Wall> walls;
    bool hold = false;
    for (auto f : m.vf_range(v)) {
      if (!held(hull.panel(f))) continue;
      hold = true;
      const HullSource& s = hull.hullSource(f);
      for (int i = 0; i < s.count; ++i) walls.insert({s.segments[static_cast<size_t>(i)].view, s.segments[static_cast<size_t>(i)].stroke});
    }
    if (!hold) continue;
    VertexConstraint& c = constraints[static_cast<size_t>(v.idx())];
    const View view = walls.begin()->first;
    const bool one_view = std::all_of(walls.begin(), walls.end(), [&](const Wall& w) { return w.first == view; });
    if (!one_view) c.kind = VertexConstraint::Kind::Fixed;
    else if (c.kind == VertexConstraint::Kind::Free) c.kind = VertexConstraint::Kind::SlideAlongDepth, c.view = view;
    else if (c.kind == VertexConstraint::Kind::SlideAlongDepth && c.view != view) c.kind = VertexConstraint::Kind::Fixed;
  }
  int count = 0;
  for (const auto& [panel, state] : panels) count += held(panel) ? 1 : 0;
  return count;
}

}  // namespace sf

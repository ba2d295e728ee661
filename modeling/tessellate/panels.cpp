#include "tessellate/panels.h"

#include <set>

namespace sf {
namespace {

bool separates(const ModelMesh& model, TriMesh::EdgeHandle e) {
  const FeatureTag& t = model.feature(e);
  return t.valid() && (t.type == StrokeType::Seam || t.type == StrokeType::Border);
}

}  // namespace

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
        if (!nb.is_valid() || model.panel(nb) >= 0 || separates(model, m.edge_handle(h))) continue;
        model.panel(nb) = next;
        stack.push_back(nb);
      }
    }
    ++next;
  }
  return next;
}

int panelEulerCharacteristic(const ModelMesh& model, int panel) {
  const TriMesh& m = model.mesh;
  // Cut along seams: a vertex on a seam counts once per fan of the panel's faces around it.
  std::set<std::pair<int, int>> corners;  // (vertex, fan representative face)
  int faces = 0;
  std::set<int> edges_inner;
  int edges = 0;
  for (auto f : m.faces()) {
    if (model.panel(f) != panel) continue;
    ++faces;
    for (auto h : m.fh_range(f)) {
      const auto e = m.edge_handle(h);
      const auto g = m.opposite_face_handle(h);
      const bool shared = g.is_valid() && model.panel(g) == panel && !separates(model, e);
      if (!shared) ++edges;
      else if (edges_inner.insert(e.idx()).second) ++edges;
    }
  }
  // Vertices: fans of panel faces around each vertex, joined across non-separating edges.
  int vertices = 0;
  for (auto v : m.vertices()) {
    std::vector<TriMesh::HalfedgeHandle> out;
    for (auto h : m.voh_range(v))
      if (m.face_handle(h).is_valid() && model.panel(m.face_handle(h)) == panel) out.push_back(h);
    if (out.empty()) continue;
    // Count fan starts: an outgoing halfedge whose previous face around v is not joined to it.
    int starts = 0;
    for (auto h : out) {
      const auto prev_in = m.opposite_halfedge_handle(h);  // edge shared with the face before h around v
      const auto g = m.face_handle(prev_in);
      const bool joined = g.is_valid() && model.panel(g) == panel && !separates(model, m.edge_handle(h));
      if (!joined) ++starts;
    }
    vertices += std::max(starts, 1);
  }
  return vertices - edges + faces;
}

int panelBoundaryLoops(const ModelMesh& model, int panel) {
  // For a connected orientable panel, chi = 2 - 2g - b; this counts b with g = 0.
  return 2 - panelEulerCharacteristic(model, panel);
}

}  // namespace sf

#include "tessellate/panels.h"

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

}  // namespace sf

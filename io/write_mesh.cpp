#include "io/write_mesh.h"

#include "io/atomic_file.h"

#include <algorithm>
#include <climits>
#include <map>
#include <sstream>

namespace sf::io {
namespace {

std::vector<int> vertexPanels(const ModelMesh& model) {
  const TriMesh& m = model.mesh;
  std::vector<int> panel(m.n_vertices(), INT_MAX);
  for (auto f : m.faces())
    for (auto v : m.fv_range(f)) panel[v.idx()] = std::min(panel[v.idx()], model.panel(f));
  for (int& p : panel)
    if (p == INT_MAX) p = -1;
  return panel;
}

}  // namespace

std::vector<std::pair<std::string, std::vector<TriMesh::EdgeHandle>>> featureEdges(const ModelMesh& model, const Sketch& sketch) {
  std::map<std::string, std::vector<TriMesh::EdgeHandle>> by_id;
  for (auto e : model.mesh.edges())
    if (model.feature(e).valid()) by_id[strokeAt(sketch, model.feature(e).stroke).id].push_back(e);
  return {by_id.begin(), by_id.end()};
}

bool writeObj(const ModelMesh& model, const Sketch& sketch, const std::string& path, Diagnostics& diag) {
  const TriMesh& m = model.mesh;
  std::ostringstream out;
  out.precision(17);
  out << "# sketchfold model, millimetres (x right, y away from the front viewer, z up)\n";
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  std::map<int, std::vector<TriMesh::FaceHandle>> by_panel;
  for (auto f : m.faces()) by_panel[model.panel(f)].push_back(f);
  for (const auto& [panel, faces] : by_panel) {
    out << "g panel_" << panel << '\n';
    for (auto f : faces) {
      out << 'f';
      for (auto v : m.fv_range(f)) out << ' ' << v.idx() + 1;
      out << '\n';
    }
  }
  for (const auto& [id, edges] : featureEdges(model, sketch)) {
    out << "g feature_" << id << '\n';
    for (auto e : edges) {
      const auto h = m.halfedge_handle(e, 0);
      out << "l " << m.from_vertex_handle(h).idx() + 1 << ' ' << m.to_vertex_handle(h).idx() + 1 << '\n';
    }
  }
  return writeFileAtomically(path, out.str(), diag);
}

bool writePly(const ModelMesh& model, const Sketch& sketch, const std::vector<double>& defect_deg_per_m2,
              const std::string& path, Diagnostics& diag) {
  const TriMesh& m = model.mesh;
  const auto vpanel = vertexPanels(model);
  const auto features = featureEdges(model, sketch);
  size_t feature_edge_count = 0;
  for (const auto& f : features) feature_edge_count += f.second.size();
  std::ostringstream out;
  out.precision(17);
  out << "ply\nformat ascii 1.0\ncomment sketchfold model, millimetres\n";
  for (size_t i = 0; i < features.size(); ++i) out << "comment feature " << i << ' ' << features[i].first << '\n';
  out << "element vertex " << m.n_vertices() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "property double defect\nproperty int panel\n"
      << "element face " << m.n_faces() << "\nproperty list uchar int vertex_indices\nproperty int panel\n"
      << "element edge " << feature_edge_count << "\nproperty int vertex1\nproperty int vertex2\nproperty int feature\nend_header\n";
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    const double d = defect_deg_per_m2.empty() ? 0.0 : defect_deg_per_m2[v.idx()];
    out << p[0] << ' ' << p[1] << ' ' << p[2] << ' ' << d << ' ' << vpanel[v.idx()] << '\n';
  }
  for (auto f : m.faces()) {
    out << m.valence(f);
    for (auto v : m.fv_range(f)) out << ' ' << v.idx();
    out << ' ' << model.panel(f) << '\n';
  }
  for (size_t i = 0; i < features.size(); ++i)
    for (auto e : features[i].second) {
      const auto h = m.halfedge_handle(e, 0);
      out << m.from_vertex_handle(h).idx() << ' ' << m.to_vertex_handle(h).idx() << ' ' << i << '\n';
    }
  return writeFileAtomically(path, out.str(), diag);
}

}  // namespace sf::io

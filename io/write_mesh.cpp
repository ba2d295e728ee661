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

bool writeObj(const ModelMesh& model, const std::string& path, std::string& error) {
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
  return writeFileAtomically(path, out.str(), error);
}

bool writePly(const ModelMesh& model, const std::vector<double>& defect_deg_per_m2, const std::string& path,
              std::string& error) {
  const TriMesh& m = model.mesh;
  const auto vpanel = vertexPanels(model);
  std::ostringstream out;
  out.precision(17);
  out << "ply\nformat ascii 1.0\ncomment sketchfold model, millimetres\n"
      << "element vertex " << m.n_vertices() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "property double defect\nproperty int panel\n"
      << "element face " << m.n_faces() << "\nproperty list uchar int vertex_indices\nproperty int panel\nend_header\n";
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
  return writeFileAtomically(path, out.str(), error);
}

}  // namespace sf::io

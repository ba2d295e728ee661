#include "unfold/panel_cut.h"

#include "mesh/union_find.h"
#include "tessellate/panels.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>

namespace sf {
namespace {

int cornerOf(const TriMesh& m, TriMesh::FaceHandle f, TriMesh::VertexHandle v, int face_slot) {
  int k = 0;
  for (auto w : m.fv_range(f)) {
    if (w == v) return 3 * face_slot + k;
    ++k;
  }
  return -1;
}

}  // namespace

PanelMesh cutPanel(const ModelMesh& model, int panel, std::vector<int> also_cut) {
  std::sort(also_cut.begin(), also_cut.end());
  const TriMesh& m = model.mesh;
  PanelMesh out;
  out.panel = panel;
  std::map<int, int> slot;  // model face -> panel face
  for (auto f : m.faces())
    if (model.panel(f) == panel) {
      slot[f.idx()] = static_cast<int>(out.model_face.size());
      out.model_face.push_back(f.idx());
    }
  UnionFind corners(3 * out.model_face.size());  // face corners joined across uncut edges become one vertex
  int edges = 0;
  for (auto e : m.edges()) {
    const auto h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
    const auto f0 = m.face_handle(h0), f1 = m.face_handle(h1);
    const bool in0 = f0.is_valid() && model.panel(f0) == panel, in1 = f1.is_valid() && model.panel(f1) == panel;
    if (!in0 && !in1) continue;
    if (!(in0 && in1) || separatesPanels(model, e) || std::binary_search(also_cut.begin(), also_cut.end(), e.idx())) {
      edges += (in0 ? 1 : 0) + (in1 ? 1 : 0);  // each side of a cut is its own edge
      continue;
    }
    ++edges;
    const int s0 = slot[f0.idx()], s1 = slot[f1.idx()];
    for (auto v : {m.from_vertex_handle(h0), m.to_vertex_handle(h0)}) corners.join(cornerOf(m, f0, v, s0), cornerOf(m, f1, v, s1));
  }
  std::map<int, int> vertex_of_root;
  out.F.resize(static_cast<Eigen::Index>(out.model_face.size()), 3);
  for (size_t s = 0; s < out.model_face.size(); ++s) {
    int k = 0;
    for (auto v : m.fv_range(TriMesh::FaceHandle(out.model_face[s]))) {
      const int root = corners.find(static_cast<int>(3 * s) + k);
      auto [it, fresh] = vertex_of_root.emplace(root, static_cast<int>(out.model_vertex.size()));
      if (fresh) out.model_vertex.push_back(v.idx());
      out.F(static_cast<Eigen::Index>(s), k++) = it->second;
    }
  }
  out.V.resize(static_cast<Eigen::Index>(out.model_vertex.size()), 3);
  for (size_t i = 0; i < out.model_vertex.size(); ++i)
    out.V.row(static_cast<Eigen::Index>(i)) = toEigen(m.point(TriMesh::VertexHandle(out.model_vertex[i]))).transpose();
  out.euler_characteristic = static_cast<int>(out.V.rows()) - edges + static_cast<int>(out.F.rows());
  out.boundary_loops = boundaryLoops(out.F, static_cast<int>(out.V.rows()));
  return out;
}

std::vector<std::vector<int>> boundaryLoops(const Eigen::MatrixX3i& F, int vertex_count) {
  // A directed edge without its reverse is on the boundary; follow them head to tail. Each
  // vertex's outgoing edges, sorted (where two leave a vertex along the boundary, a pinched
  // panel, the one to the higher index is followed).
  std::vector<int> start(static_cast<size_t>(vertex_count) + 1, 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) ++start[static_cast<size_t>(F(f, k)) + 1];
  for (size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  std::vector<int> to(static_cast<size_t>(start.back())), filled(start.begin(), start.end() - 1);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) to[static_cast<size_t>(filled[static_cast<size_t>(F(f, k))]++)] = F(f, (k + 1) % 3);
  for (int v = 0; v < vertex_count; ++v) std::sort(to.begin() + start[static_cast<size_t>(v)], to.begin() + start[static_cast<size_t>(v) + 1]);
  auto hasEdge = [&](int a, int b) {
    return std::binary_search(to.begin() + start[static_cast<size_t>(a)], to.begin() + start[static_cast<size_t>(a) + 1], b);
  };
  std::vector<int> next(static_cast<size_t>(vertex_count), -1);
  for (int a = 0; a < vertex_count; ++a)
    for (int k = start[static_cast<size_t>(a)]; k < start[static_cast<size_t>(a) + 1]; ++k)
      if (!hasEdge(to[static_cast<size_t>(k)], a)) next[static_cast<size_t>(a)] = to[static_cast<size_t>(k)];
  std::vector<std::vector<int>> loops;
  std::vector<bool> seen(next.size(), false);
  for (int start = 0; start < vertex_count; ++start) {
    if (next[static_cast<size_t>(start)] < 0 || seen[static_cast<size_t>(start)]) continue;
    std::vector<int> loop;
    for (int v = start; v >= 0 && !seen[static_cast<size_t>(v)]; v = next[static_cast<size_t>(v)]) {
      seen[static_cast<size_t>(v)] = true;
      loop.push_back(v);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

std::vector<PanelMesh> cutPanels(const ModelMesh& model) {
  int count = 0;
  for (auto f : model.mesh.faces()) count = std::max(count, model.panel(f) + 1);
  std::vector<PanelMesh> panels;
  for (int p = 0; p < count; ++p) panels.push_back(cutPanel(model, p));
  return panels;
}

std::vector<Eigen::Vector3d> areaWeightedNormals(const PanelMesh& panel) {
  std::vector<Eigen::Vector3d> normal(static_cast<size_t>(panel.V.rows()), Eigen::Vector3d::Zero());
  for (Eigen::Index f = 0; f < panel.F.rows(); ++f) {
    const Eigen::Vector3d a = panel.V.row(panel.F(f, 0)), b = panel.V.row(panel.F(f, 1)), c = panel.V.row(panel.F(f, 2));
    const Eigen::Vector3d area_normal = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k) normal[static_cast<size_t>(panel.F(f, k))] += area_normal;
  }
  return normal;
}

}  // namespace sf

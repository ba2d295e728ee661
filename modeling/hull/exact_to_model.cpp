#include "hull/exact_to_model.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>

namespace sf::hull {
namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

using Corners = std::vector<ExactMesh::Vertex_index>;

// The kept faces in an order set by their geometry alone: each face's corners start at its
// lexicographically smallest point (the orientation kept), and faces are sorted by their corner
// sequences. Corefinement creates faces and vertices in the order its box intersections are
// reported, which varies with the memory layout; copied in that order, the model, and every
// figure after it, changed between runs.
std::vector<std::pair<ExactMesh::Face_index, Corners>> facesInCanonicalOrder(const ExactMesh& mesh, const std::vector<char>& keep) {
  auto pointLess = [&](ExactMesh::Vertex_index a, ExactMesh::Vertex_index b) {
    return CGAL::compare_xyz(mesh.point(a), mesh.point(b)) == CGAL::SMALLER;
  };
  std::vector<std::pair<ExactMesh::Face_index, Corners>> faces;
  for (auto f : mesh.faces()) {
    if (!keep[f.idx()]) continue;
    Corners c;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) c.push_back(v);
    std::rotate(c.begin(), std::min_element(c.begin(), c.end(), pointLess), c.end());
    faces.emplace_back(f, std::move(c));
  }
  std::sort(faces.begin(), faces.end(), [&](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.second.begin(), a.second.end(), b.second.begin(), b.second.end(), pointLess);
  });
  return faces;
}

}  // namespace

ModelMesh toModelMesh(const ExactMesh& mesh, const std::vector<HullSource>& sources, const std::vector<char>& keep,
                      const std::vector<char>& cut) {
  // Corners (face, vertex) of kept faces; corners of one vertex joined across kept shared edges.
  std::map<std::pair<int, int>, int> corner_id;  // (face, vertex) -> corner
  for (auto f : mesh.faces()) {
    if (!keep[f.idx()]) continue;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      corner_id.emplace(std::make_pair(static_cast<int>(f.idx()), static_cast<int>(v.idx())), static_cast<int>(corner_id.size()));
  }
  UnionFind fans(corner_id.size());
  for (auto h : mesh.halfedges()) {
    const auto f = mesh.face(h), g = mesh.face(mesh.opposite(h));
    if (f == ExactMesh::null_face() || g == ExactMesh::null_face() || !keep[f.idx()] || !keep[g.idx()] ||
        cut[mesh.edge(h).idx()])
      continue;
    // Faces f and g share the edge (source, target): their corners at both ends are in one fan.
    for (auto v : {mesh.source(h), mesh.target(h)})
      fans.unite(corner_id.at({static_cast<int>(f.idx()), static_cast<int>(v.idx())}),
                 corner_id.at({static_cast<int>(g.idx()), static_cast<int>(v.idx())}));
  }

  ModelMesh out;
  std::map<int, TriMesh::VertexHandle> fan_vertex;  // fan root -> output vertex
  for (const auto& [f, corners] : facesInCanonicalOrder(mesh, keep)) {
    std::vector<TriMesh::VertexHandle> vs;
    for (auto v : corners) {
      const int root = fans.find(corner_id.at({static_cast<int>(f.idx()), static_cast<int>(v.idx())}));
      auto it = fan_vertex.find(root);
      if (it == fan_vertex.end()) {
        const auto& p = mesh.point(v);
        CGAL::exact(p);  // rounded from the exact value, not from an interval that depends on how it was built
        it = fan_vertex.emplace(root, out.mesh.add_vertex({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())})).first;
      }
      vs.push_back(it->second);
    }
    const auto fh = out.mesh.add_face(vs);
    if (!fh.is_valid()) throw std::runtime_error("hull conversion: a face could not be added (non-manifold edge)");
    out.hullSource(fh) = sources[f.idx()];
    out.panel(fh) = 0;
  }
  out.mesh.update_face_normals();
  return out;
}

}  // namespace sf::hull

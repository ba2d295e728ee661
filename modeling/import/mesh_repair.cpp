#include "import/mesh_repair.h"

#include "mesh/union_find.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace sf {
namespace {

using EdgeKey = std::pair<int, int>;
EdgeKey edgeKey(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

struct Triangle {
  std::array<int, 3> v;     // welded vertex ids
  std::array<int, 3> file;  // the file's vertex ids of the same corners
  int panel;
};

// The faces around each undirected edge.
using EdgeMap = std::map<EdgeKey, std::vector<int>>;
EdgeMap edgeFaces(const std::vector<Triangle>& tris) {
  EdgeMap edges;
  for (size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) edges[edgeKey(tris[t].v[static_cast<size_t>(k)], tris[t].v[static_cast<size_t>((k + 1) % 3)])].push_back(static_cast<int>(t));
  return edges;
}

// +1 when the triangle runs a -> b, -1 when b -> a.
int direction(const Triangle& t, int a, int b) {
  for (size_t k = 0; k < 3; ++k) {
    if (t.v[k] == a && t.v[(k + 1) % 3] == b) return 1;
    if (t.v[k] == b && t.v[(k + 1) % 3] == a) return -1;
  }
  return 0;
}

void flipFace(Triangle& t) {
  std::swap(t.v[1], t.v[2]);
  std::swap(t.file[1], t.file[2]);
}

int fileIdOf(const Triangle& t, int welded) {
  for (size_t k = 0; k < 3; ++k)
    if (t.v[k] == welded) return t.file[k];
  return -1;
}

std::string at(const std::vector<Eigen::Vector3d>& p, const EdgeKey& e) {
  const Eigen::Vector3d m = 0.5 * (p[static_cast<size_t>(e.first)] + p[static_cast<size_t>(e.second)]);
  std::ostringstream s;
  s.precision(4);
  s << "(" << m.x() << ", " << m.y() << ", " << m.z() << ") mm";
  return s.str();
}

void removePanels(std::vector<Triangle>& tris, const std::set<int>& refused) {
  tris.erase(std::remove_if(tris.begin(), tris.end(), [&](const Triangle& t) { return refused.count(t.panel) > 0; }), tris.end());
}

// Welds, triangulates, and drops degenerate and repeated faces.
std::vector<Triangle> cleanTriangles(const MeshSoup& soup, std::vector<Eigen::Vector3d>& points, ImportRepairs& rep) {
  // Coincident within a billionth of the model's size (an exporter's rounding), found by a
  // sweep along x.
  Eigen::AlignedBox3d box;
  for (const auto& p : soup.vertices) box.extend(p);
  const double tolerance = 1e-9 * box.diagonal().norm();
  std::vector<int> by_x(soup.vertices.size());
  std::iota(by_x.begin(), by_x.end(), 0);
  std::sort(by_x.begin(), by_x.end(), [&](int a, int b) { return soup.vertices[static_cast<size_t>(a)].x() < soup.vertices[static_cast<size_t>(b)].x(); });
  std::vector<int> welded(soup.vertices.size(), -1);
  for (size_t i = 0; i < by_x.size(); ++i) {
    const int a = by_x[i];
    if (welded[static_cast<size_t>(a)] >= 0) continue;
    welded[static_cast<size_t>(a)] = static_cast<int>(points.size());
    const Eigen::Vector3d& p = soup.vertices[static_cast<size_t>(a)];
    points.push_back(p);
    for (size_t j = i + 1; j < by_x.size() && soup.vertices[static_cast<size_t>(by_x[j])].x() - p.x() <= tolerance; ++j) {
      const int b = by_x[j];
      if (welded[static_cast<size_t>(b)] < 0 && (soup.vertices[static_cast<size_t>(b)] - p).norm() <= tolerance) {
        welded[static_cast<size_t>(b)] = welded[static_cast<size_t>(a)];
        ++rep.welded_vertices;
      }
    }
  }
  const double min_area2 = 1e-12 * std::max(1e-300, box.diagonal().squaredNorm());
  std::vector<Triangle> tris;
  std::set<std::array<int, 3>> seen;
  for (size_t f = 0; f < soup.faces.size(); ++f) {
    const std::vector<int>& poly = soup.faces[f];
    if (poly.size() < 3) {
      ++rep.degenerate_faces_removed;
      continue;
    }
    if (poly.size() > 3) ++rep.triangulated_polygons;
    for (size_t k = 1; k + 1 < poly.size(); ++k) {
      const std::array<int, 3> file{poly[0], poly[k], poly[k + 1]};
      const Triangle t{{welded[static_cast<size_t>(file[0])], welded[static_cast<size_t>(file[1])], welded[static_cast<size_t>(file[2])]}, file, soup.face_panel[f]};
      const Eigen::Vector3d &a = points[static_cast<size_t>(t.v[0])], &b = points[static_cast<size_t>(t.v[1])], &c = points[static_cast<size_t>(t.v[2])];
      if (t.v[0] == t.v[1] || t.v[1] == t.v[2] || t.v[0] == t.v[2] || (b - a).cross(c - a).squaredNorm() <= min_area2 * min_area2) {
        ++rep.degenerate_faces_removed;
        continue;
      }
      std::array<int, 3> key = t.v;
      std::sort(key.begin(), key.end());
      if (!seen.insert(key).second) {
        ++rep.duplicate_faces_removed;
        continue;
      }
      tris.push_back(t);
    }
  }
  return tris;
}

// Orients every connected piece consistently (outward when it is closed); returns the panels of
// pieces that cannot be oriented.
std::set<int> orient(std::vector<Triangle>& tris, const std::vector<Eigen::Vector3d>& p, ImportRepairs& rep) {
  const auto edges = edgeFaces(tris);
  std::vector<int> piece(tris.size(), -1);
  std::vector<char> flipped(tris.size(), 0);
  std::set<int> refused;
  int pieces = 0;
  for (size_t seed = 0; seed < tris.size(); ++seed) {
    if (piece[seed] >= 0) continue;
    std::vector<int> members{static_cast<int>(seed)}, stack{static_cast<int>(seed)};
    piece[seed] = pieces;
    bool orientable = true, closed = true;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (size_t k = 0; k < 3; ++k) {
        const int a = tris[static_cast<size_t>(f)].v[k], b = tris[static_cast<size_t>(f)].v[(k + 1) % 3];
        const std::vector<int>& around = edges.at(edgeKey(a, b));
        if (around.size() != 2) {
          closed = false;
          continue;
        }
        const int g = around[0] == f ? around[1] : around[0];
        Triangle& tg = tris[static_cast<size_t>(g)];
        const bool agrees = direction(tg, a, b) == -1;
        if (piece[static_cast<size_t>(g)] < 0) {
          if (!agrees) flipFace(tg), flipped[static_cast<size_t>(g)] = 1;
          piece[static_cast<size_t>(g)] = pieces;
          members.push_back(g);
          stack.push_back(g);
        } else if (!agrees) {
          orientable = false;
        }
      }
    }
    if (!orientable)
      for (int f : members) refused.insert(tris[static_cast<size_t>(f)].panel);
    // The seed's orientation may have been the odd one out: the majority's wins.
    const int turned = static_cast<int>(std::count_if(members.begin(), members.end(), [&](int f) { return flipped[static_cast<size_t>(f)] != 0; }));
    if (2 * turned > static_cast<int>(members.size()))
      for (int f : members) flipFace(tris[static_cast<size_t>(f)]);
    rep.flipped_faces += std::min(turned, static_cast<int>(members.size()) - turned);
    if (orientable && closed) {
      double volume = 0;
      for (int f : members) {
        const Triangle& t = tris[static_cast<size_t>(f)];
        volume += p[static_cast<size_t>(t.v[0])].dot(p[static_cast<size_t>(t.v[1])].cross(p[static_cast<size_t>(t.v[2])]));
      }
      if (volume < 0)
        for (int f : members) flipFace(tris[static_cast<size_t>(f)]);
    }
    ++pieces;
  }
  return refused;
}

// Gives each extra fan of faces around a vertex its own copy of the vertex. The fans are found
// on the mesh as it was; the copies are put in afterwards.
void splitFans(std::vector<Triangle>& tris, std::vector<Eigen::Vector3d>& points, ImportRepairs& rep) {
  const auto edges = edgeFaces(tris);
  std::vector<std::vector<int>> around(points.size());
  for (size_t t = 0; t < tris.size(); ++t)
    for (int v : tris[t].v) around[static_cast<size_t>(v)].push_back(static_cast<int>(t));
  std::vector<std::array<int, 3>> split(tris.size());
  for (size_t t = 0; t < tris.size(); ++t) split[t] = tris[t].v;
  const size_t original = points.size();
  for (size_t v = 0; v < original; ++v) {
    const std::vector<int>& faces = around[v];
    if (faces.size() < 2) continue;
    UnionFind fans(faces.size());
    for (size_t i = 0; i < faces.size(); ++i)
      for (int w : tris[static_cast<size_t>(faces[i])].v) {
        if (w == static_cast<int>(v)) continue;
        const auto it = edges.find(edgeKey(static_cast<int>(v), w));
        if (it == edges.end() || it->second.size() != 2) continue;
        for (size_t j = 0; j < faces.size(); ++j)
          if (faces[j] != faces[i] && (faces[j] == it->second[0] || faces[j] == it->second[1])) fans.join(static_cast<int>(i), static_cast<int>(j));
      }
    std::map<int, int> copy_of_fan{{fans.find(0), static_cast<int>(v)}};
    for (size_t i = 0; i < faces.size(); ++i) {
      auto [it, fresh] = copy_of_fan.emplace(fans.find(static_cast<int>(i)), static_cast<int>(points.size()));
      if (fresh) {
        points.push_back(points[v]);
        ++rep.split_vertices;
      }
      for (size_t k = 0; k < 3; ++k)
        if (tris[static_cast<size_t>(faces[i])].v[k] == static_cast<int>(v)) split[static_cast<size_t>(faces[i])][k] = it->second;
    }
  }
  for (size_t t = 0; t < tris.size(); ++t) tris[t].v = split[t];
}

// Cuts: in an indexed file, two faces of one panel that meet at an edge only through welded
// copies were apart in the file.
std::set<EdgeKey> keptCuts(const std::vector<Triangle>& tris, const EdgeMap& edges) {
  std::set<EdgeKey> cuts;
  for (const auto& [e, faces] : edges) {
    if (faces.size() != 2) continue;
    const Triangle &a = tris[static_cast<size_t>(faces[0])], &b = tris[static_cast<size_t>(faces[1])];
    if (a.panel == b.panel && (fileIdOf(a, e.first) != fileIdOf(b, e.first) || fileIdOf(a, e.second) != fileIdOf(b, e.second))) cuts.insert(e);
  }
  return cuts;
}

// One panel per connected piece of a file panel: the label of each triangle, the panels'
// names in label order (a file panel's second piece is "<name> (2)", ...).
std::vector<int> labelPieces(const std::vector<Triangle>& tris, const EdgeMap& edges, const std::vector<std::string>& file_names,
                             std::vector<std::string>& names, ImportRepairs& rep) {
  UnionFind pieces(tris.size());
  for (const auto& [e, faces] : edges)
    if (faces.size() == 2 && tris[static_cast<size_t>(faces[0])].panel == tris[static_cast<size_t>(faces[1])].panel) pieces.join(faces[0], faces[1]);
  std::vector<int> in_order(tris.size());  // triangles by file panel, stably
  std::iota(in_order.begin(), in_order.end(), 0);
  std::stable_sort(in_order.begin(), in_order.end(), [&](int a, int b) { return tris[static_cast<size_t>(a)].panel < tris[static_cast<size_t>(b)].panel; });
  std::map<std::pair<int, int>, int> label_of;  // (file panel, piece root) -> label
  std::map<int, int> pieces_of_panel;
  std::vector<int> label(tris.size());
  for (int t : in_order) {
    const int panel = tris[static_cast<size_t>(t)].panel;
    auto [it, fresh] = label_of.emplace(std::pair{panel, pieces.find(t)}, static_cast<int>(names.size()));
    if (fresh) {
      const int n = ++pieces_of_panel[panel];
      const std::string& name = file_names[static_cast<size_t>(panel)];
      names.push_back(n == 1 ? name : name + " (" + std::to_string(n) + ")");
      if (n == 2) ++rep.split_panels;
    }
    label[static_cast<size_t>(t)] = it->second;
  }
  return label;
}

// Seams between panels and cuts inside one, as seam strokes of the model's own sketch: one per
// connected run of edges (the two sides of a sleeve are two seams). `point_of`: per mesh vertex,
// its welded id (the ids `cuts` is given in).
void tagSeams(ImportedModel& out, const std::vector<int>& point_of, const std::set<EdgeKey>& cuts) {
  TriMesh& m = out.model.mesh;
  std::map<std::string, std::vector<TriMesh::EdgeHandle>> by_id;
  for (auto e : m.edges()) {
    const auto f0 = m.face_handle(m.halfedge_handle(e, 0)), f1 = m.face_handle(m.halfedge_handle(e, 1));
    if (!f0.is_valid() || !f1.is_valid()) continue;
    const int p0 = out.model.panel(f0), p1 = out.model.panel(f1);
    const auto h = m.halfedge_handle(e, 0);
    const EdgeKey key = edgeKey(point_of[static_cast<size_t>(m.from_vertex_handle(h).idx())], point_of[static_cast<size_t>(m.to_vertex_handle(h).idx())]);
    if (p0 != p1) by_id[out.panel_names[static_cast<size_t>(std::min(p0, p1))] + " | " + out.panel_names[static_cast<size_t>(std::max(p0, p1))]].push_back(e);
    else if (cuts.count(key)) by_id["cut in " + out.panel_names[static_cast<size_t>(p0)]].push_back(e);
  }
  auto& strokes = out.sketch.view(View::Front).strokes;
  for (const auto& [id, edges] : by_id) {
    UnionFind runs(m.n_vertices());
    auto runOf = [&](TriMesh::EdgeHandle e) { return runs.find(m.from_vertex_handle(m.halfedge_handle(e, 0)).idx()); };
    for (auto e : edges) runs.join(m.from_vertex_handle(m.halfedge_handle(e, 0)).idx(), m.to_vertex_handle(m.halfedge_handle(e, 0)).idx());
    std::map<int, int> stroke_of_run;
    for (auto e : edges) stroke_of_run.emplace(runOf(e), 0);
    int k = 0;
    for (auto& [run, stroke] : stroke_of_run) {
      Stroke seam;
      seam.id = stroke_of_run.size() == 1 ? id : id + " (" + std::to_string(++k) + ")";
      seam.type = StrokeType::Seam;
      stroke = static_cast<int>(strokes.size());
      strokes.push_back(seam);
    }
    for (auto e : edges) {
      FeatureTag& tag = out.model.feature(e);
      tag.stroke = {View::Front, stroke_of_run.at(runOf(e))};
      tag.type = StrokeType::Seam;
    }
  }
}

// One warning listing what was repaired, if anything was.
void reportRepairs(const ImportRepairs& r, Diagnostics& diag) {
  std::vector<std::string> done;
  auto add = [&](int n, const char* what) {
    if (n > 0) done.push_back(std::to_string(n) + " " + what);
  };
  add(r.welded_vertices, "coincident vertices welded");
  add(r.triangulated_polygons, "polygons triangulated");
  add(r.degenerate_faces_removed, "degenerate faces removed");
  add(r.duplicate_faces_removed, "repeated faces removed");
  add(r.flipped_faces, "faces turned to agree with their neighbours");
  add(r.split_vertices, "vertices split where separate fans of faces met");
  add(r.split_panels, "panels of several pieces split, one panel per piece");
  add(r.cut_edges, "edges kept apart where the file cut a panel");
  if (done.empty()) return;
  std::string message = "the model was repaired: ";
  for (size_t i = 0; i < done.size(); ++i) message += (i ? "; " : "") + done[i];
  diag.warning(Code::ModelRepaired, message);
}

}  // namespace

std::optional<ImportedModel> repairMesh(const MeshSoup& soup, Diagnostics& diag) {
  ImportedModel out;
  ImportRepairs& rep = out.repairs;
  std::vector<Eigen::Vector3d> points;
  std::vector<Triangle> tris = cleanTriangles(soup, points, rep);

  // Panels with an edge of three or more faces are refused: which faces belong together there
  // is a guess the designer should make.
  std::set<int> refused;
  for (const auto& [e, faces] : edgeFaces(tris)) {
    if (faces.size() <= 2) continue;
    for (int f : faces) {
      const int panel = tris[static_cast<size_t>(f)].panel;
      if (refused.insert(panel).second)
        diag.error(Code::NonManifoldEdge, "panel '" + soup.panel_names[static_cast<size_t>(panel)] + "' is refused: its edge at " + at(points, e) + " has " +
                                              std::to_string(faces.size()) + " faces (a surface edge has one or two)");
    }
  }
  removePanels(tris, refused);
  const std::set<int> unorientable = orient(tris, points, rep);
  for (int panel : unorientable)
    diag.error(Code::PanelNotOrientable, "panel '" + soup.panel_names[static_cast<size_t>(panel)] + "' is refused: its faces cannot be oriented consistently (a Moebius strip?)");
  removePanels(tris, unorientable);
  for (int panel : refused) rep.refused_panels.push_back(soup.panel_names[static_cast<size_t>(panel)]);
  for (int panel : unorientable) rep.refused_panels.push_back(soup.panel_names[static_cast<size_t>(panel)]);
  if (tris.empty()) {
    diag.error(Code::ModelUnreadable, "no panel is left to flatten");
    return std::nullopt;
  }

  splitFans(tris, points, rep);
  const EdgeMap edges = edgeFaces(tris);
  const std::set<EdgeKey> cuts = soup.indexed ? keptCuts(tris, edges) : std::set<EdgeKey>{};
  rep.cut_edges = static_cast<int>(cuts.size());
  const std::vector<int> label = labelPieces(tris, edges, soup.panel_names, out.panel_names, rep);

  // The mesh.
  TriMesh& m = out.model.mesh;
  std::vector<TriMesh::VertexHandle> handle(points.size());
  std::vector<int> point_of;  // per mesh vertex: its id among `points`
  for (const Triangle& t : tris)
    for (int v : t.v)
      if (!handle[static_cast<size_t>(v)].is_valid()) {
        const Eigen::Vector3d& p = points[static_cast<size_t>(v)];
        handle[static_cast<size_t>(v)] = m.add_vertex({p.x(), p.y(), p.z()});
        point_of.push_back(v);
      }
  for (size_t t = 0; t < tris.size(); ++t) {
    const auto f = m.add_face(handle[static_cast<size_t>(tris[t].v[0])], handle[static_cast<size_t>(tris[t].v[1])], handle[static_cast<size_t>(tris[t].v[2])]);
    if (!f.is_valid()) {
      diag.error(Code::Internal, "a face of panel '" + out.panel_names[static_cast<size_t>(label[t])] + "' could not be added after the repair");
      return std::nullopt;
    }
    out.model.panel(f) = label[t];
  }
  m.update_normals();
  tagSeams(out, point_of, cuts);
  reportRepairs(rep, diag);
  return out;
}

}  // namespace sf

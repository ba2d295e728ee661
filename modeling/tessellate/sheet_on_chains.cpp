// One sheet meshed in its chart on the chains it shares (tessellation_steps.h).
#include "tessellate/tessellation_steps.h"

#include "sketch/outline.h"
#include "sketch/view_frame.h"
#include "tessellate/sheet_mesher.h"

#include <cmath>

namespace sf::tessellate {
namespace {

// Chart side for points on a closed stroke's cut: s = 0 and s = L are distinct chart points.
struct LocalKey {
  int id;
  int side;
  bool operator<(const LocalKey& o) const { return id != o.id ? id < o.id : side < o.side; }
};

// A boundary segment handed to the mesher: a piece of a hull edge's chain.
struct BoundaryPiece {
  int edge;
  double t0, t1;  // along the hull edge's halfedge 0
};

}  // namespace

bool meshSheetOnChains(const HullInput& in, int s, bool split, SharedPoints& points, Chains& chains, SheetTriangles& result,
                       std::set<std::string>& warned, Diagnostics& diag) {
  std::vector<BoundaryPiece> boundary_pieces;           // per boundary segment handed to the mesher
  std::vector<std::pair<int, int>> feature_pieces;      // per feature segment handed over: (curve, piece)
  result = {};
  const Sheet& sheet = in.sheets.sheets[static_cast<size_t>(s)];
  const StrokeChart chart(in.sketch, sheet.view, sheet.stroke);
  const double L = chart.length(), cut_tol = 1e-9 * std::max(1.0, L);
  const TriMesh& m = in.hull.mesh;
  SheetMeshInput mesher_in;
  mesher_in.target_edge_mm = in.h;
  std::map<LocalKey, int> local;
  std::vector<int> global;
  auto localPoint = [&](int id, const Eigen::Vector2d& sd) {
    const int side = chart.closed() && std::abs(sd.x() - L) <= cut_tol ? 1 : 0;
    auto [it, fresh] = local.emplace(LocalKey{id, side}, static_cast<int>(mesher_in.points.size()));
    if (fresh) {
      mesher_in.points.push_back(sd);
      global.push_back(id);
    }
    return it->second;
  };
  auto segmentOf = [&](int face) { return in.hull.hullSource(TriMesh::FaceHandle(face)).segments[0].segment; };

  // Outline: boundary halfedges of the sheet's faces, with their chains.
  bool orientation_known = false, flip = false;
  for (int fi : sheet.faces) {
    const auto f = TriMesh::FaceHandle(fi);
    const int seg = segmentOf(fi);
    if (!orientation_known) {
      std::vector<Eigen::Vector2d> c;
      for (auto v : m.fv_range(f)) c.push_back(chart.toChart(toEigen(m.point(v)), seg));
      flip = signedArea(c) < 0;
      orientation_known = true;
    }
    for (auto h : m.fh_range(f)) {
      const auto e = m.edge_handle(h);
      const bool inside = in.sheets.inside_line[e.idx()] != 0;
      if (!in.sheets.sheet_boundary[e.idx()] && !(inside && h == m.halfedge_handle(e, 0))) continue;
      const auto& chain = chains.boundary.at(e.idx());
      const bool reversed = h != m.halfedge_handle(e, 0);
      const Eigen::Vector2d ca = chart.toChart(points.position[chain.front().second], seg);
      const Eigen::Vector2d cb = chart.toChart(points.position[chain.back().second], seg);
      int prev = -1;
      double prev_t = 0;
      for (size_t k = 0; k < chain.size(); ++k) {
        const auto& [t, id] = chain[reversed ? chain.size() - 1 - k : k];
        const int li = localPoint(id, ca + t * (cb - ca));
        if (prev >= 0) {
          mesher_in.boundary.push_back({prev, li});
          mesher_in.boundary_inside.push_back(inside ? 1 : 0);
          mesher_in.boundary_tag.push_back(static_cast<int>(boundary_pieces.size()));
          boundary_pieces.push_back({e.idx(), prev_t, t});
        }
        prev = li;
        prev_t = t;
      }
    }
  }
  // Features whose pieces lie on this sheet's faces.
  for (size_t c = 0; c < chains.feature.size(); ++c) {
    const auto& chain = chains.feature[c];
    for (size_t k = 0; k + 1 < chain.ids.size(); ++k) {
      const int face = chain.face[k];
      if (in.sheets.sheet_of_face[static_cast<size_t>(face)] != s || chain.along[k]) continue;
      const int seg = segmentOf(face);
      const int a = localPoint(chain.ids[k], chart.toChart(points.position[chain.ids[k]], seg));
      const int b = localPoint(chain.ids[k + 1], chart.toChart(points.position[chain.ids[k + 1]], seg));
      mesher_in.features.push_back({a, b});
      mesher_in.feature_tag.push_back(static_cast<int>(feature_pieces.size()));
      feature_pieces.push_back({static_cast<int>(c), static_cast<int>(k)});
    }
  }
  mesher_in.split_constraints = split;
  const SheetMeshOutput out = meshSheet(mesher_in);
  const std::string silhouette = strokeAt(in.sketch, {sheet.view, sheet.stroke}).id;
  if (out.refinement_stopped) {
    const std::string why = out.no_area ? "it has no area (its points lie on one line, where outlines of two views meet along an "
                                          "edge). Move that silhouette slightly so the views overlap with some thickness."
                            : out.mesher_failed
                                ? "CGAL's mesher failed on a configuration of its lines it cannot refine (seen where silhouettes "
                                  "meet at sharp corners). Change that silhouette slightly, e.g. round its corners."
                                : "the mesher kept refining between lines or points closer together than it can separate. "
                                  "Simplify that silhouette or move apart the lines that crowd it.";
    diag.error(Code::TessellationFailed,
                "The piece of the hull on '" + silhouette + "' (" + viewName(sheet.view) + " view) could not be tessellated: " + why,
                silhouette);
    return false;
  }
  if (out.shape_relaxed)
    diag.warning(Code::MeshQualityRelaxed,
                  "The piece of the hull on '" + silhouette + "' (" + viewName(sheet.view) +
                      " view) has lines or points too close together for a well-shaped mesh; it is meshed with angles down to "
                      "about 6 degrees there (see the tessellation figures).",
                  silhouette);
  for (int tag : out.dropped_feature_tags) {
    const FeatureCurve& fc = in.features[static_cast<size_t>(feature_pieces[static_cast<size_t>(tag)].first)];
    const std::string& id = strokeAt(in.sketch, fc.stroke).id;
    if (!warned.insert(id).second) continue;
    diag.warning(Code::FeatureMissesModel, "A piece of '" + id + "' crosses another line of the mesh where the two could not be joined; that piece is left out.", id);
  }
  if (split) {
    // Split points go into the chains; the sheets are meshed again next round.
    for (const auto& sp : out.splits) {
      if (sp.boundary) {
        const BoundaryPiece& bp = boundary_pieces[static_cast<size_t>(sp.tag)];
        chains.boundary_splits[bp.edge].push_back(bp.t0 + sp.fraction * (bp.t1 - bp.t0));
      } else {
        chains.feature_splits[feature_pieces[static_cast<size_t>(sp.tag)]].push_back({sp.fraction, -1});
      }
    }
    if (!out.splits.empty()) return true;
  }
  // Into the shared vertex space: input points keep their global id, new ones get one.
  std::vector<int> gid(out.points.size());
  for (size_t i = 0; i < out.points.size(); ++i)
    gid[i] = i < global.size() ? global[i] : points.add(chart.toWorld(out.points[i]));
  for (const auto& t : out.triangles) {
    result.triangles.push_back(flip ? std::array<int, 3>{gid[t[0]], gid[t[2]], gid[t[1]]} : std::array<int, 3>{gid[t[0]], gid[t[1]], gid[t[2]]});
    const double s_mid = (out.points[t[0]].x() + out.points[t[1]].x() + out.points[t[2]].x()) / 3;
    result.segment.push_back(chart.segmentAt(s_mid));
  }
  for (const auto& fe : out.feature_edges)
    result.feature_edges.push_back({gid[fe[0]], gid[fe[1]], feature_pieces[static_cast<size_t>(fe[2])].first});
  if (out.triangles.empty()) {
    diag.error(Code::TessellationFailed, std::string("A piece of the hull on the ") + viewName(sheet.view) +
                                              " silhouette could not be tessellated.");
    return false;
  }
  return true;
}

}  // namespace sf::tessellate

// Over 450 lines: one Builder, whose stages (features registered as shared points, sheet
// boundaries split into chains, each sheet meshed until the sheets conform, the mesh assembled
// with its tags and constraints) share one point table and the chains between them. Splitting
// them into files would make that state a public struct; it stays one class until a stage is
// needed on its own.
#include "tessellate/tessellation.h"

#include "sketch/outline.h"
#include "sketch/view_frame.h"
#include "tessellate/hull_sheets.h"
#include "tessellate/mirror_halves.h"
#include "tessellate/border_tags.h"
#include "tessellate/panels.h"
#include "tessellate/sheet_mesher.h"
#include "hull/symmetry_plane.h"
#include "hull/visual_hull.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace sf {
namespace {

// Points shared by the sheets: hull vertices first, then points on hull edges and on features.
struct PointTable {
  std::vector<Eigen::Vector3d> position;
  int add(const Eigen::Vector3d& p) {
    position.push_back(p);
    return static_cast<int>(position.size()) - 1;
  }
};

// What a global point is constrained by (features through it).
struct PointFeatures {
  std::vector<int> curves;  // indices into the feature curves
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
};

// The hull's corner lines kept as mesh edges are at least this many target edges apart
// (hull_sheets.h): closer ones would force triangles narrower than the target.
constexpr double kCornerSpacing = 0.75;

int pieces(double length, double h) { return std::max(1, static_cast<int>(std::ceil(length / h - 1e-9))); }

class Builder {
 public:
  Builder(const Sketch& sketch, const ModelMesh& hull, double h, Diagnostics& diag)
      : sketch_(sketch), hull_(hull), m_(hull.mesh), h_(h), diag_(diag) {}

  std::optional<Tessellation> run() {
    sheets_ = findSheets(sketch_, hull_, kCornerSpacing * h_);
    features_ = layFeatureCurves(sketch_, hull_, sheets_, diag_);
    for (auto v : m_.vertices()) table_.add(toEigen(m_.point(v)));
    registerFeatures();
    splitAtCrossings();
    splitSheetBoundaries();
    Tessellation t;
    t.features = features_;
    t.stats.sheets = static_cast<int>(sheets_.sheets.size());
    t.stats.feature_runs = static_cast<int>(features_.size());
    // The mesher may split constrained edges where quality needs it. Its splits on a shared
    // boundary go into that boundary's chain for both sheets, and the sheets are meshed again,
    // until no sheet adds a point (the meshes then conform). If that takes too many rounds, a
    // last round keeps the constraints as they are.
    // Only the sheets whose chains changed are meshed again.
    constexpr int kRounds = 6;
    results_.assign(sheets_.sheets.size(), {});
    std::vector<char> dirty(sheets_.sheets.size(), 1);
    for (int round = 0; round <= kRounds; ++round) {
      const bool split = round < kRounds;
      for (size_t s = 0; s < sheets_.sheets.size(); ++s)
        if (dirty[s] && !meshOneSheet(static_cast<int>(s), split)) return std::nullopt;
      t.stats.mesh_rounds = round + 1;
      if (!split || (boundary_splits_.empty() && feature_splits_.empty())) break;
      std::fill(dirty.begin(), dirty.end(), 0);
      for (const auto& [e, ts] : boundary_splits_)
        for (int side = 0; side < 2; ++side) {
          const auto f = m_.face_handle(m_.halfedge_handle(TriMesh::EdgeHandle(e), side));
          if (f.is_valid()) dirty[static_cast<size_t>(sheets_.sheet_of_face[f.idx()])] = 1;
        }
      for (const auto& [piece, fr] : feature_splits_)
        dirty[static_cast<size_t>(sheets_.sheet_of_face[static_cast<size_t>(feature_chain_[static_cast<size_t>(piece.first)].face[static_cast<size_t>(piece.second)])])] = 1;
      refineChains();
    }
    if (!assemble(t)) return std::nullopt;
    return t;
  }

 private:
  // Feature points become global points (hull vertices and edge points shared), and feature
  // segments are split to the target length.
  void registerFeatures() {
    feature_chain_.resize(features_.size());
    for (size_t c = 0; c < features_.size(); ++c) {
      const FeatureCurve& fc = features_[c];
      std::vector<int> ids;
      for (const FeaturePoint& p : fc.points) {
        int id;
        if (p.hull_vertex >= 0) id = p.hull_vertex;
        else if (p.hull_edge >= 0) id = edgePoint(p.hull_edge, p.edge_t, p.position);
        else id = table_.add(p.position);
        ids.push_back(id);
        noteFeature(id, static_cast<int>(c), p.target);
      }
      // Split each segment; remember, per piece, the face of its segment.
      auto& chain = feature_chain_[c];
      chain.ids.push_back(ids[0]);
      for (size_t k = 0; k + 1 < ids.size(); ++k) {
        const auto &a = fc.points[k], &b = fc.points[k + 1];
        const int n = pieces((b.position - a.position).norm(), h_);
        const int along = hullEdgeAlong(a, b);
        for (int j = 1; j <= n; ++j) {
          const double t = static_cast<double>(j) / n;
          const Eigen::Vector3d p = a.position + t * (b.position - a.position);
          const int id = j == n ? ids[k + 1] : along >= 0 ? edgePoint(along, edgeParameter(along, p), p) : table_.add(p);
          if (j < n) noteFeature(id, static_cast<int>(c), a.target + t * (b.target - a.target));
          chain.ids.push_back(id);
          chain.face.push_back(fc.segment_face[k]);
        }
      }
    }
  }

  // Where two feature curves cross on a sheet, both get the crossing point: the sheet mesher is
  // never handed intersecting constraints (CGAL's mesher is fragile with constructed crossings).
  void splitAtCrossings() {
    struct Piece {
      int curve, k;
      Eigen::Vector2d a, b;
    };
    std::map<int, std::vector<Piece>> by_sheet;
    for (size_t c = 0; c < feature_chain_.size(); ++c) {
      const Chain& chain = feature_chain_[c];
      for (size_t k = 0; k + 1 < chain.ids.size(); ++k) {
        const int face = chain.face[k];
        const Sheet& sheet = sheets_.sheets[static_cast<size_t>(sheets_.sheet_of_face[static_cast<size_t>(face)])];
        const StrokeChart chart(sketch_, sheet.view, sheet.stroke);
        const int seg = hull_.hullSource(TriMesh::FaceHandle(face)).segments[0].segment;
        by_sheet[sheets_.sheet_of_face[static_cast<size_t>(face)]].push_back(
            {static_cast<int>(c), static_cast<int>(k), chart.toChart(table_.position[chain.ids[k]], seg),
             chart.toChart(table_.position[chain.ids[k + 1]], seg)});
      }
    }
    auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
    for (auto& [sheet, pieces] : by_sheet)
      for (size_t i = 0; i < pieces.size(); ++i)
        for (size_t j = i + 1; j < pieces.size(); ++j) {
          const Piece &p = pieces[i], &q = pieces[j];
          if (p.curve == q.curve && std::abs(p.k - q.k) <= 1) continue;
          const Eigen::Vector2d r = p.b - p.a, s = q.b - q.a;
          const double den = cross(r, s);
          if (std::abs(den) <= 1e-12 * r.norm() * s.norm()) continue;
          const double t = cross(q.a - p.a, s) / den, u = cross(q.a - p.a, r) / den;
          if (t <= 1e-9 || t >= 1 - 1e-9 || u <= 1e-9 || u >= 1 - 1e-9) continue;
          const auto& pc = feature_chain_[static_cast<size_t>(p.curve)];
          const int id = table_.add(table_.position[pc.ids[p.k]] + t * (table_.position[pc.ids[p.k + 1]] - table_.position[pc.ids[p.k]]));
          feature_splits_[{p.curve, p.k}].push_back({t, id});
          feature_splits_[{q.curve, q.k}].push_back({u, id});
        }
    if (!feature_splits_.empty()) refineFeatureChains();
  }

  // The hull edge a feature segment runs along (both its ends on it), or -1. Points put on such a
  // segment are points of that edge, shared with the edge's boundary chain when it has one (a
  // seam drawn along an inside line), so the mesher never sees two points at one place.
  int hullEdgeAlong(const FeaturePoint& a, const FeaturePoint& b) const {
    auto edgesOf = [&](const FeaturePoint& p) {
      std::vector<int> edges;
      if (p.hull_edge >= 0) edges.push_back(p.hull_edge);
      if (p.hull_vertex >= 0)
        for (auto e : m_.ve_range(TriMesh::VertexHandle(p.hull_vertex))) edges.push_back(e.idx());
      return edges;
    };
    const auto ea = edgesOf(a), eb = edgesOf(b);
    for (int e : ea)
      if (std::find(eb.begin(), eb.end(), e) != eb.end()) return e;
    return -1;
  }

  double edgeParameter(int edge, const Eigen::Vector3d& p) const {
    const auto h = m_.halfedge_handle(TriMesh::EdgeHandle(edge), 0);
    const Eigen::Vector3d p0 = toEigen(m_.point(m_.from_vertex_handle(h))), p1 = toEigen(m_.point(m_.to_vertex_handle(h)));
    return (p - p0).dot(p1 - p0) / (p1 - p0).squaredNorm();
  }

  int edgePoint(int edge, double t, const Eigen::Vector3d& p) {
    auto& list = edge_points_[edge];
    for (const auto& [tt, id] : list)
      if (std::abs(tt - t) <= 1e-12) return id;
    const int id = table_.add(p);
    list.push_back({t, id});
    return id;
  }

  void noteFeature(int id, int curve, const Eigen::Vector3d& target) {
    auto& pf = point_features_[id];
    if (std::find(pf.curves.begin(), pf.curves.end(), curve) == pf.curves.end()) pf.curves.push_back(curve);
    pf.target = target;
  }

  // Every sheet-boundary hull edge becomes a chain of points at most h apart, the feature points
  // on it included; both sheets along the edge use this one chain.
  void splitSheetBoundaries() {
    for (auto e : m_.edges()) {
      if (!sheets_.sheet_boundary[e.idx()] && !sheets_.inside_line[e.idx()]) continue;
      const auto h = m_.halfedge_handle(e, 0);
      const int a = m_.from_vertex_handle(h).idx(), b = m_.to_vertex_handle(h).idx();
      std::vector<std::pair<double, int>> stops{{0.0, a}};
      auto extra = edge_points_[e.idx()];
      std::sort(extra.begin(), extra.end());
      stops.insert(stops.end(), extra.begin(), extra.end());
      stops.push_back({1.0, b});
      const Eigen::Vector3d pa = table_.position[a], pb = table_.position[b];
      std::vector<std::pair<double, int>> chain{stops[0]};
      for (size_t k = 0; k + 1 < stops.size(); ++k) {
        const double t0 = stops[k].first, t1 = stops[k + 1].first;
        const int n = pieces((t1 - t0) * (pb - pa).norm(), h_);
        for (int j = 1; j < n; ++j) {
          const double t = t0 + (t1 - t0) * j / n;
          chain.push_back({t, table_.add(pa + t * (pb - pa))});
        }
        chain.push_back(stops[k + 1]);
      }
      boundary_chain_[e.idx()] = chain;
    }
  }

  // Chart side for points on a closed stroke's cut: s = 0 and s = L are distinct chart points.
  struct LocalKey {
    int id;
    int side;
    bool operator<(const LocalKey& o) const { return id != o.id ? id < o.id : side < o.side; }
  };

  // Inserts the points pass 1 put on boundary and feature segments into their chains.
  void refineChains() {
    for (auto& [e, fractions] : boundary_splits_) {
      auto& chain = boundary_chain_.at(e);
      const Eigen::Vector3d pa = table_.position[chain.front().second], pb = table_.position[chain.back().second];
      for (double t : fractions) {
        const bool present = std::any_of(chain.begin(), chain.end(), [&](const auto& c) { return std::abs(c.first - t) <= 1e-9; });
        if (!present) chain.push_back({t, table_.add(pa + t * (pb - pa))});
      }
      std::sort(chain.begin(), chain.end());
    }
    boundary_splits_.clear();
    refineFeatureChains();
  }

  void refineFeatureChains() {
    for (size_t c = 0; c < feature_chain_.size(); ++c) {
      Chain& chain = feature_chain_[c];
      Chain out;
      out.ids.push_back(chain.ids[0]);
      for (size_t k = 0; k + 1 < chain.ids.size(); ++k) {
        auto fr = feature_splits_[{static_cast<int>(c), static_cast<int>(k)}];
        std::sort(fr.begin(), fr.end());
        const int a = chain.ids[k], b = chain.ids[k + 1];
        const Eigen::Vector3d ta = targetOf(a), tb = targetOf(b);
        double last = 0;
        for (const auto& [f, given] : fr) {
          if (f - last <= 1e-9 || f >= 1 - 1e-9) continue;
          const int id = given >= 0 ? given : table_.add(table_.position[a] + f * (table_.position[b] - table_.position[a]));
          noteFeature(id, static_cast<int>(c), ta + f * (tb - ta));
          out.ids.push_back(id);
          out.face.push_back(chain.face[k]);
          last = f;
        }
        out.ids.push_back(b);
        out.face.push_back(chain.face[k]);
      }
      chain = std::move(out);
    }
    feature_splits_.clear();
  }

  Eigen::Vector3d targetOf(int id) const {
    auto it = point_features_.find(id);
    return it == point_features_.end() ? table_.position[id] : it->second.target;
  }

  bool meshOneSheet(int s, bool split) {
    std::vector<BoundaryPiece> boundary_pieces;           // per boundary segment handed to the mesher
    std::vector<std::pair<int, int>> feature_pieces;      // per feature segment handed over: (curve, piece)
    SheetResult& result = results_[static_cast<size_t>(s)];
    result = {};
    const Sheet& sheet = sheets_.sheets[static_cast<size_t>(s)];
    const StrokeChart chart(sketch_, sheet.view, sheet.stroke);
    const double L = chart.length(), cut_tol = 1e-9 * std::max(1.0, L);
    SheetMeshInput in;
    in.target_edge_mm = h_;
    std::map<LocalKey, int> local;
    std::vector<int> global;
    auto localPoint = [&](int id, const Eigen::Vector2d& sd) {
      const int side = chart.closed() && std::abs(sd.x() - L) <= cut_tol ? 1 : 0;
      auto [it, fresh] = local.emplace(LocalKey{id, side}, static_cast<int>(in.points.size()));
      if (fresh) {
        in.points.push_back(sd);
        global.push_back(id);
      }
      return it->second;
    };
    auto segmentOf = [&](int face) { return hull_.hullSource(TriMesh::FaceHandle(face)).segments[0].segment; };

    // Outline: boundary halfedges of the sheet's faces, with their chains.
    bool orientation_known = false, flip = false;
    for (int fi : sheet.faces) {
      const auto f = TriMesh::FaceHandle(fi);
      const int seg = segmentOf(fi);
      if (!orientation_known) {
        std::vector<Eigen::Vector2d> c;
        for (auto v : m_.fv_range(f)) c.push_back(chart.toChart(toEigen(m_.point(v)), seg));
        flip = signedArea(c) < 0;
        orientation_known = true;
      }
      for (auto h : m_.fh_range(f)) {
        const auto e = m_.edge_handle(h);
        const bool inside = sheets_.inside_line[e.idx()] != 0;
        if (!sheets_.sheet_boundary[e.idx()] && !(inside && h == m_.halfedge_handle(e, 0))) continue;
        const auto& chain = boundary_chain_.at(e.idx());
        const bool reversed = h != m_.halfedge_handle(e, 0);
        const Eigen::Vector2d ca = chart.toChart(table_.position[chain.front().second], seg);
        const Eigen::Vector2d cb = chart.toChart(table_.position[chain.back().second], seg);
        int prev = -1, prev_id = -1;
        double prev_t = 0;
        for (size_t k = 0; k < chain.size(); ++k) {
          const auto& [t, id] = chain[reversed ? chain.size() - 1 - k : k];
          const int li = localPoint(id, ca + t * (cb - ca));
          if (prev >= 0) {
            chain_edges_.insert({std::min(id, prev_id), std::max(id, prev_id)});
            in.boundary.push_back({prev, li});
            in.boundary_inside.push_back(inside ? 1 : 0);
            in.boundary_tag.push_back(static_cast<int>(boundary_pieces.size()));
            boundary_pieces.push_back({e.idx(), prev_t, t});
          }
          prev = li;
          prev_t = t;
          prev_id = id;
        }
      }
    }
    // Features whose pieces lie on this sheet's faces.
    for (size_t c = 0; c < feature_chain_.size(); ++c) {
      const auto& chain = feature_chain_[c];
      for (size_t k = 0; k + 1 < chain.ids.size(); ++k) {
        const int face = chain.face[k];
        if (sheets_.sheet_of_face[static_cast<size_t>(face)] != s || inSymmetryPlane(chain.ids, k)) continue;
        const int seg = segmentOf(face);
        const int a = localPoint(chain.ids[k], chart.toChart(table_.position[chain.ids[k]], seg));
        const int b = localPoint(chain.ids[k + 1], chart.toChart(table_.position[chain.ids[k + 1]], seg));
        in.features.push_back({a, b});
        in.feature_tag.push_back(static_cast<int>(feature_pieces.size()));
        feature_pieces.push_back({static_cast<int>(c), static_cast<int>(k)});
      }
    }
    in.split_constraints = split;
    const SheetMeshOutput out = meshSheet(in);
    const std::string silhouette = strokeAt(sketch_, {sheet.view, sheet.stroke}).id;
    if (out.refinement_stopped) {
      const std::string why = out.no_area ? "it has no area (its points lie on one line, where outlines of two views meet along an "
                                            "edge). Move that silhouette slightly so the views overlap with some thickness."
                              : out.mesher_failed
                                  ? "CGAL's mesher failed on a configuration of its lines it cannot refine (seen where silhouettes "
                                    "meet at sharp corners). Change that silhouette slightly, e.g. round its corners."
                                  : "the mesher kept refining between lines or points closer together than it can separate. "
                                    "Simplify that silhouette or move apart the lines that crowd it.";
      diag_.error(Code::TessellationFailed,
                  "The piece of the hull on '" + silhouette + "' (" + viewName(sheet.view) + " view) could not be tessellated: " + why,
                  silhouette);
      return false;
    }
    if (out.shape_relaxed)
      diag_.warning(Code::MeshQualityRelaxed,
                    "The piece of the hull on '" + silhouette + "' (" + viewName(sheet.view) +
                        " view) has lines or points too close together for a well-shaped mesh; it is meshed with angles down to "
                        "about 6 degrees there (see the tessellation figures).",
                    silhouette);
    for (int tag : out.dropped_feature_tags) {
      const FeatureCurve& fc = features_[static_cast<size_t>(feature_pieces[static_cast<size_t>(tag)].first)];
      const std::string& id = strokeAt(sketch_, fc.stroke).id;
      if (!dropped_warned_.insert(id).second) continue;
      diag_.warning(Code::FeatureMissesModel, "A piece of '" + id + "' crosses another line of the mesh where the two could not be joined; that piece is left out.", id);
    }
    if (split) {
      // Split points go into the chains; the sheets are meshed again next round.
      for (const auto& sp : out.splits) {
        if (sp.boundary) {
          const BoundaryPiece& bp = boundary_pieces[static_cast<size_t>(sp.tag)];
          boundary_splits_[bp.edge].push_back(bp.t0 + sp.fraction * (bp.t1 - bp.t0));
        } else {
          feature_splits_[feature_pieces[static_cast<size_t>(sp.tag)]].push_back({sp.fraction, -1});
        }
      }
      if (!out.splits.empty()) return true;
    }
    // Into the shared vertex space: input points keep their global id, new ones get one.
    std::vector<int> gid(out.points.size());
    for (size_t i = 0; i < out.points.size(); ++i)
      gid[i] = i < global.size() ? global[i] : table_.add(chart.toWorld(out.points[i]));
    for (const auto& t : out.triangles) {
      result.triangles.push_back(flip ? std::array<int, 3>{gid[t[0]], gid[t[2]], gid[t[1]]} : std::array<int, 3>{gid[t[0]], gid[t[1]], gid[t[2]]});
      const double s_mid = (out.points[t[0]].x() + out.points[t[1]].x() + out.points[t[2]].x()) / 3;
      result.segment.push_back(chart.segmentAt(s_mid));
    }
    for (const auto& fe : out.feature_edges)
      result.feature_edges.push_back({gid[fe[0]], gid[fe[1]], feature_pieces[static_cast<size_t>(fe[2])].first});
    if (out.triangles.empty()) {
      diag_.error(Code::TessellationFailed, std::string("A piece of the hull on the ") + viewName(sheet.view) +
                                                " silhouette could not be tessellated.");
      return false;
    }
    return true;
  }

  bool assemble(Tessellation& t) {
    ModelMesh& model = t.mesh;
    std::vector<TriMesh::VertexHandle> vh(table_.position.size());
    auto vertex = [&](int id) {
      if (!vh[id].is_valid()) {
        const auto& p = table_.position[id];
        vh[id] = model.mesh.add_vertex({p.x(), p.y(), p.z()});
        global_of_.push_back(id);
      }
      return vh[id];
    };
    // Faces keep their provenance: the silhouette stroke of their sheet (H(S) for zippering).
    for (size_t s = 0; s < results_.size(); ++s) {
      const SheetResult& r = results_[s];
      const Sheet& sheet = sheets_.sheets[s];
      for (size_t k = 0; k < r.triangles.size(); ++k) {
        const auto& tri = r.triangles[k];
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
        const auto f = model.mesh.add_face(vertex(tri[0]), vertex(tri[1]), vertex(tri[2]));
        if (!f.is_valid()) {
          diag_.error(Code::TessellationFailed, "The tessellated sheets do not join into one manifold surface.");
          return false;
        }
        model.hullSource(f).add({sheet.view, sheet.stroke, r.segment[k]});
      }
    }
    model.mesh.update_normals();
    // Feature edges.
    for (const SheetResult& r : results_)
      for (const auto& fe : r.feature_edges) {
        if (!vh[fe[0]].is_valid() || !vh[fe[1]].is_valid()) continue;
        const auto h = model.mesh.find_halfedge(vh[fe[0]], vh[fe[1]]);
        if (!h.is_valid()) continue;
        const FeatureCurve& c = features_[static_cast<size_t>(fe[2])];
        model.feature(model.mesh.edge_handle(h)) = FeatureTag{c.stroke, c.partner, c.type};
      }
    tagFeaturesInSymmetryPlane(model);
    tagBorderEdges(sketch_, model);
    // Vertex data.
    const size_t nv = model.mesh.n_vertices();
    t.hull_position.resize(nv);
    t.constraints.resize(nv);
    for (auto v : model.mesh.vertices()) {
      const int id = global_of_[v.idx()];
      t.hull_position[v.idx()] = table_.position[id];
      t.constraints[v.idx()] = constraintOf(model, v, id);
    }
    labelPanels(model);
    if (sketch_.symmetry == Symmetry::X)
      if (const auto source = mirrorPositiveHalf(sketch_, t, diag_)) {
        std::vector<int> global_of(source->size());
        for (size_t i = 0; i < source->size(); ++i) global_of[i] = global_of_[static_cast<size_t>((*source)[i])];
        global_of_ = std::move(global_of);
      }
    measureAngles(model, t.stats);
    return true;
  }

  // A symmetric design's halves are meshed apart and meet along a chain of edges in the plane
  // x = 0 (hull/symmetry_plane.h). A feature drawn in that plane (a seam down the boot's front at
  // u = 0) runs along the chain: its pieces there go to no sheet's mesher, whose edge the chain is
  // (with its own points), and tag instead the chain edges whose ends lie on them (within a tenth
  // of the target edge: a piece cuts the chain's bends short).
  bool inSymmetryPlane(const std::vector<int>& ids, size_t k) const {
    return sketch_.symmetry == Symmetry::X && hull::sideOfSymmetryPlane(table_.position[static_cast<size_t>(ids[k])]) == 0 &&
           hull::sideOfSymmetryPlane(table_.position[static_cast<size_t>(ids[k + 1])]) == 0;
  }

  void tagFeaturesInSymmetryPlane(ModelMesh& model) const {
    if (sketch_.symmetry != Symmetry::X) return;
    TriMesh& m = model.mesh;
    const double tol = 0.1 * h_;
    auto onCurve = [&](size_t c, const Eigen::Vector3d& p) {
      const auto& chain = feature_chain_[c];
      for (size_t k = 0; k + 1 < chain.ids.size(); ++k) {
        if (!inSymmetryPlane(chain.ids, k)) continue;
        const Eigen::Vector3d a = table_.position[static_cast<size_t>(chain.ids[k])], b = table_.position[static_cast<size_t>(chain.ids[k + 1])];
        const double t = std::clamp((p - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
        if ((a + t * (b - a) - p).norm() <= tol) return true;
      }
      return false;
    };
    for (size_t c = 0; c < feature_chain_.size(); ++c) {
      const auto& chain = feature_chain_[c];
      bool any = false;
      for (size_t k = 0; k + 1 < chain.ids.size() && !any; ++k) any = inSymmetryPlane(chain.ids, k);
      if (!any) continue;
      const FeatureCurve& fc = features_[c];
      for (auto e : m.edges()) {
        const auto h = m.halfedge_handle(e, 0);
        const Eigen::Vector3d p = toEigen(m.point(m.from_vertex_handle(h))), q = toEigen(m.point(m.to_vertex_handle(h)));
        if (model.feature(e).valid() || hull::sideOfSymmetryPlane(p) != 0 || hull::sideOfSymmetryPlane(q) != 0) continue;
        if (onCurve(c, p) && onCurve(c, q)) model.feature(e) = FeatureTag{fc.stroke, fc.partner, fc.type};
      }
    }
  }

  VertexConstraint constraintOf(const ModelMesh& model, TriMesh::VertexHandle v, int id) const {
    VertexConstraint c;
    c.target = table_.position[id];
    // Views constraining the vertex's canvas coordinates; a paired feature fixes all three.
    std::vector<View> views;
    bool fixed = false;
    auto consider = [&](const FeatureTag& tag) {
      if (!tag.valid()) return;
      if (tag.partner.valid()) fixed = true;
      if (std::find(views.begin(), views.end(), tag.stroke.view) == views.end()) views.push_back(tag.stroke.view);
    };
    if (auto it = point_features_.find(id); it != point_features_.end())
      for (int curve : it->second.curves) {
        const FeatureCurve& fc = features_[static_cast<size_t>(curve)];
        consider(FeatureTag{fc.stroke, fc.partner, fc.type});
        if (fc.partner.valid()) c.target = it->second.target;
      }
    // Feature edges through the vertex count too: where a feature runs along a kept hull line,
    // the line's points become vertices of the feature without being laid as its points.
    bool on_boundary = false;
    for (auto e : model.mesh.ve_range(v)) {
      on_boundary = on_boundary || model.mesh.is_boundary(e);
      consider(model.feature(e));
    }
    if (fixed || views.size() > 1 || (on_boundary && views.empty()) || onOutlineCorner(table_.position[id])) {
      c.kind = VertexConstraint::Kind::Fixed;
    } else if (views.size() == 1) {
      c.kind = VertexConstraint::Kind::SlideAlongDepth;
      c.view = views[0];
    }
    return c;
  }

  // A point of the hull that a view sees at a corner of one of its outlines (sketch/outline's
  // cornerAt, as the pen keeps one) lies on that corner's crease: the line along the view's
  // depth where two flat walls of its extrusion meet, every point of it developable. Smoothing
  // would round it into a doubly curved blend that no pattern lies flat on (a box drawn as
  // rectangles became a tub), so its vertices stay where the hull has them.
  bool onOutlineCorner(const Eigen::Vector3d& p) const {
    if (!outline_corners_) {
      outline_corners_.emplace();
      for (View view : kAllViews)
        for (const Outline& outline : silhouetteOutlines(sketch_, view))
          for (size_t k = 0; k < outline.points.size(); ++k)
            if (cornerAt(outline.points, k)) outline_corners_->push_back({view, outline.points[k]});
    }
    const double tol = 1e-9 * std::max(1.0, p.cwiseAbs().maxCoeff());
    return std::any_of(outline_corners_->begin(), outline_corners_->end(), [&](const auto& corner) {
      return (ViewFrame::of(corner.first).toCanvas(p) - corner.second).norm() <= tol;
    });
  }

  void measureAngles(const ModelMesh& model, TessellationStats& stats) const {
    const TriMesh& m = model.mesh;
    stats.min_angle_deg = 180;
    auto constrainedEdge = [&](TriMesh::HalfedgeHandle h) {
      const auto e = m.edge_handle(h);
      return m.is_boundary(e) || model.feature(e).valid() || chain_edges_.count(key(m, e));
    };
    // A small angle is forced when the mesher could not refine the triangle: one of its edges is
    // a constraint (sheet boundary, crease or feature), which pass 2 keeps as given so that
    // neighbouring sheets conform, or the angle lies between two constraints.
    for (auto f : m.faces()) {
      bool small = false, forced = false;
      for (auto h : m.fh_range(f)) forced = forced || constrainedEdge(h);
      for (auto h : m.fh_range(f)) {
        // The angle at the target of h, between h and the next halfedge.
        const auto n = m.next_halfedge_handle(h);
        const Eigen::Vector3d a = toEigen(m.point(m.from_vertex_handle(h))), b = toEigen(m.point(m.to_vertex_handle(h))), c = toEigen(m.point(m.to_vertex_handle(n)));
        const double cosang = (a - b).normalized().dot((c - b).normalized());
        const double deg = std::acos(std::clamp(cosang, -1.0, 1.0)) * 180.0 / M_PI;
        stats.min_angle_deg = std::min(stats.min_angle_deg, deg);
        small = small || deg < 20.0;
      }
      stats.small_angle_triangles += small ? 1 : 0;
      stats.unforced_small_angles += small && !forced ? 1 : 0;
    }
  }

  // An output edge by the global points at its ends.
  std::pair<int, int> key(const TriMesh& m, TriMesh::EdgeHandle e) const {
    const auto h = m.halfedge_handle(e, 0);
    const int a = global_of_[m.from_vertex_handle(h).idx()], b = global_of_[m.to_vertex_handle(h).idx()];
    return {std::min(a, b), std::max(a, b)};
  }

  struct Chain {
    std::vector<int> ids;
    std::vector<int> face;  // per piece
  };
  struct BoundaryPiece {
    int edge;
    double t0, t1;  // along the hull edge's halfedge 0
  };

  const Sketch& sketch_;
  const ModelMesh& hull_;
  const TriMesh& m_;
  double h_;
  Diagnostics& diag_;
  HullSheets sheets_;
  std::vector<FeatureCurve> features_;
  PointTable table_;
  std::map<int, std::vector<std::pair<double, int>>> edge_points_;     // hull edge -> (t, id)
  std::map<int, std::vector<std::pair<double, int>>> boundary_chain_;  // hull edge -> chain
  std::vector<Chain> feature_chain_;
  std::map<int, PointFeatures> point_features_;
  struct SheetResult {
    std::vector<std::array<int, 3>> triangles;      // global point ids, oriented like the hull
    std::vector<int> segment;                       // per triangle: the stroke segment under its centroid
    std::vector<std::array<int, 3>> feature_edges;  // (a, b, feature curve)
  };
  std::vector<SheetResult> results_;  // per sheet, from its last meshing
  std::vector<int> global_of_;  // output vertex -> global point
  std::set<std::pair<int, int>> chain_edges_;  // sheet-boundary edges, by global points
  mutable std::optional<std::vector<std::pair<View, Eigen::Vector2d>>> outline_corners_;  // per view, canvas mm
  std::set<std::string> dropped_warned_;       // strokes already warned about
  std::map<int, std::vector<double>> boundary_splits_;   // hull edge -> t of points pass 1 added
  // (curve, piece) -> (fraction, global id or -1 for a new point) to insert
  std::map<std::pair<int, int>, std::vector<std::pair<double, int>>> feature_splits_;
};

}  // namespace

std::optional<Tessellation> tessellateHull(const Sketch& sketch, const ModelMesh& hull, double target_edge_mm,
                                           Diagnostics& diag) {
  // findSheets throws on a hull face without provenance (an inconsistent hull): this stage's
  // contract is an error, not an exception.
  try {
    return Builder(sketch, hull, target_edge_mm, diag).run();
  } catch (const std::runtime_error& e) {
    diag.error(Code::TessellationFailed, std::string("The visual hull could not be tessellated: ") + e.what() + ".");
    return std::nullopt;
  }
}

}  // namespace sf

// The sheets' triangles assembled into the tessellation: the mesh with its provenance, tags,
// panels and vertex constraints (tessellation_steps.h).
#include "tessellate/tessellation_steps.h"

#include "sketch/outline.h"
#include "sketch/view_frame.h"
#include "tessellate/border_tags.h"
#include "tessellate/mirror_halves.h"
#include "tessellate/panels.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace sf::tessellate {
namespace {

class Assembler {
 public:
  Assembler(const HullInput& in, const SharedPoints& points, const Chains& chains, const std::vector<SheetTriangles>& sheets,
            Diagnostics& diag)
      : in_(in), points_(points), chains_(chains), sheets_(sheets), diag_(diag) {
    // The constrained lines between sheets, by the global points at their ends (measureAngles).
    for (const auto& [edge, chain] : chains.boundary)
      for (size_t k = 0; k + 1 < chain.size(); ++k)
        chain_edges_.insert({std::min(chain[k].second, chain[k + 1].second), std::max(chain[k].second, chain[k + 1].second)});
  }

  bool run(Tessellation& t) {
    ModelMesh& model = t.mesh;
    std::vector<TriMesh::VertexHandle> vh(points_.position.size());
    auto vertex = [&](int id) {
      if (!vh[id].is_valid()) {
        const auto& p = points_.position[id];
        vh[id] = model.mesh.add_vertex({p.x(), p.y(), p.z()});
        global_of_.push_back(id);
      }
      return vh[id];
    };
    // Faces keep their provenance: the silhouette stroke of their sheet (H(S) for zippering).
    for (size_t s = 0; s < sheets_.size(); ++s) {
      const SheetTriangles& r = sheets_[s];
      const Sheet& sheet = in_.sheets.sheets[s];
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
    for (const SheetTriangles& r : sheets_)
      for (const auto& fe : r.feature_edges) {
        if (!vh[fe[0]].is_valid() || !vh[fe[1]].is_valid()) continue;
        const auto h = model.mesh.find_halfedge(vh[fe[0]], vh[fe[1]]);
        if (!h.is_valid()) continue;
        const FeatureCurve& c = in_.features[static_cast<size_t>(fe[2])];
        model.feature(model.mesh.edge_handle(h)) = FeatureTag{c.stroke, c.partner, c.type};
      }
    tagFeaturesAlongChains(model, vh);
    tagCreaseSeams(model, vh);
    tagBorderEdges(in_.sketch, model);
    // Vertex data.
    const size_t nv = model.mesh.n_vertices();
    t.hull_position.resize(nv);
    t.constraints.resize(nv);
    for (auto v : model.mesh.vertices()) {
      const int id = global_of_[v.idx()];
      t.hull_position[v.idx()] = points_.position[id];
      t.constraints[v.idx()] = constraintOf(model, v, id);
    }
    // The mirrored mesh replaces `model` with its own panels; a mesh kept whole is labelled here.
    const auto source = in_.sketch.symmetry == Symmetry::X ? mirrorPositiveHalf(in_.sketch, t, diag_) : std::nullopt;
    if (source) {
      std::vector<int> global_of(source->size());
      for (size_t i = 0; i < source->size(); ++i) global_of[i] = global_of_[static_cast<size_t>((*source)[i])];
      global_of_ = std::move(global_of);
    } else {
      labelPanels(model);
    }
    measureAngles(model, t.stats);
    return true;
  }

 private:
  // The creases seamed along an outline (crease_seams.h): the edges of their hull edges' chains.
  void tagCreaseSeams(ModelMesh& model, const std::vector<TriMesh::VertexHandle>& vh) const {
    for (const CreaseSeam& c : in_.creases)
      for (int e : c.hull_edges) {
        const auto& chain = chains_.boundary.at(e);
        for (size_t k = 0; k + 1 < chain.size(); ++k) {
          const auto a = vh[static_cast<size_t>(chain[k].second)], b = vh[static_cast<size_t>(chain[k + 1].second)];
          if (!a.is_valid() || !b.is_valid()) continue;
          if (const auto h = model.mesh.find_halfedge(a, b); h.is_valid())
            model.feature(model.mesh.edge_handle(h)) = FeatureTag{c.stroke, c.partner, StrokeType::Seam, c.side};
        }
      }
  }

  // Feature pieces along chain edges (Chains::Feature::along) went to no sheet's mesher: they
  // tag the chain edges they cover (both ends on the piece: onSegment).
  void tagFeaturesAlongChains(ModelMesh& model, const std::vector<TriMesh::VertexHandle>& vh) const {
    using Piece = std::pair<Eigen::Vector3d, Eigen::Vector3d>;
    auto onPiece = [&](const Piece& ab, const Eigen::Vector3d& p) { return onSegment(p, ab.first, ab.second); };
    for (size_t c = 0; c < chains_.feature.size(); ++c) {
      const auto& chain = chains_.feature[c];
      std::vector<Piece> pieces;
      for (size_t k = 0; k + 1 < chain.ids.size(); ++k)
        if (chain.along[k]) pieces.emplace_back(points_.position[static_cast<size_t>(chain.ids[k])], points_.position[static_cast<size_t>(chain.ids[k + 1])]);
      if (pieces.empty()) continue;
      const FeatureCurve& fc = in_.features[c];
      for (const auto& [edge, line] : chains_.boundary)
        for (size_t k = 0; k + 1 < line.size(); ++k) {
          const int a = line[k].second, b = line[k + 1].second;
          const Eigen::Vector3d &pa = points_.position[static_cast<size_t>(a)], &pb = points_.position[static_cast<size_t>(b)];
          if (!vh[static_cast<size_t>(a)].is_valid() || !vh[static_cast<size_t>(b)].is_valid() ||
              std::none_of(pieces.begin(), pieces.end(), [&](const Piece& ab) { return onPiece(ab, pa) && onPiece(ab, pb); }))
            continue;
          const auto h = model.mesh.find_halfedge(vh[static_cast<size_t>(a)], vh[static_cast<size_t>(b)]);
          if (h.is_valid() && !model.feature(model.mesh.edge_handle(h)).valid())
            model.feature(model.mesh.edge_handle(h)) = FeatureTag{fc.stroke, fc.partner, fc.type};
        }
    }
  }

  VertexConstraint constraintOf(const ModelMesh& model, TriMesh::VertexHandle v, int id) const {
    VertexConstraint c;
    c.target = points_.position[id];
    // Views constraining the vertex's canvas coordinates; a paired feature fixes all three.
    std::vector<View> views;
    bool fixed = false;
    auto consider = [&](const FeatureTag& tag) {
      if (!tag.valid()) return;
      // A paired feature's point is on its 3D curve; a crease's on the walls of two views.
      if (tag.partner.valid() || tag.crease != CreaseSide::None) fixed = true;
      if (std::find(views.begin(), views.end(), tag.stroke.view) == views.end()) views.push_back(tag.stroke.view);
    };
    if (auto it = points_.features.find(id); it != points_.features.end())
      for (int curve : it->second.curves) {
        const FeatureCurve& fc = in_.features[static_cast<size_t>(curve)];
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
    if (fixed || views.size() > 1 || (on_boundary && views.empty()) || onOutlineCorner(points_.position[id])) {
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
        for (const Outline& outline : silhouetteOutlines(in_.sketch, view))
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

  const HullInput& in_;
  const SharedPoints& points_;
  const Chains& chains_;
  const std::vector<SheetTriangles>& sheets_;
  Diagnostics& diag_;
  std::vector<int> global_of_;                 // output vertex -> global point
  std::set<std::pair<int, int>> chain_edges_;  // sheet-boundary edges, by global points
  mutable std::optional<std::vector<std::pair<View, Eigen::Vector2d>>> outline_corners_;  // per view, canvas mm
};

}  // namespace

bool assembleTessellation(const HullInput& in, const SharedPoints& points, const Chains& chains,
                          const std::vector<SheetTriangles>& sheets, Tessellation& t, Diagnostics& diag) {
  return Assembler(in, points, chains, sheets, diag).run(t);
}

}  // namespace sf::tessellate

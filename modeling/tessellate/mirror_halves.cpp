#include "tessellate/mirror_halves.h"

#include "hull/symmetry_plane.h"
#include "mesh/mirror_symmetry.h"
#include "sketch/symmetry.h"
#include "tessellate/panels.h"

#include <map>

namespace sf {
namespace {

// The mirror image of an outline segment. A side-view segment is its own (the side view looks
// along x); a front or top outline is exactly symmetric (symmetry.h), so the reflections of
// segment k's ends are the ends of another segment, in reverse order.
class SegmentMirror {
 public:
  explicit SegmentMirror(const Sketch& sketch) : sketch_(sketch) {}

  // An invalid ref when the outline has no such segment.
  SegmentRef operator()(const SegmentRef& s) {
    if (s.view == View::Side) return s;
    auto [it, fresh] = images_.try_emplace({s.view, s.stroke});
    if (fresh) it->second = imagesOf(strokeAt(sketch_, {s.view, s.stroke}));
    return {s.view, s.stroke, it->second[static_cast<size_t>(s.segment)]};
  }

 private:
  static std::vector<int> imagesOf(const Stroke& st) {
    constexpr double kSame_mm = 1e-9;
    std::vector<int> image(static_cast<size_t>(st.segmentCount()), -1);
    for (int k = 0; k < st.segmentCount(); ++k)
      for (int j = 0; j < st.segmentCount() && image[static_cast<size_t>(k)] < 0; ++j)
        if ((st.segmentStart(j) - mirrored(st.segmentEnd(k))).norm() <= kSame_mm &&
            (st.segmentEnd(j) - mirrored(st.segmentStart(k))).norm() <= kSame_mm)
          image[static_cast<size_t>(k)] = j;
    return image;
  }

  const Sketch& sketch_;
  std::map<std::pair<View, int>, std::vector<int>> images_;
};

}  // namespace

std::optional<std::vector<int>> mirrorPositiveHalf(const Sketch& sketch, Tessellation& t, Diagnostics& diag) {
  const ModelMesh& in = t.mesh;
  const TriMesh& m = in.mesh;
  auto refuse = [&](const std::string& why) -> std::optional<std::vector<int>> {
    diag.warning(Code::NotSymmetric, "The model is not exactly symmetric: " + why + ", so its two sides were meshed apart.");
    return std::nullopt;
  };
  std::vector<int> side(m.n_vertices());
  for (auto v : m.vertices()) side[static_cast<size_t>(v.idx())] = hull::sideOfSymmetryPlane(toEigen(m.point(v)));
  for (auto f : m.faces()) {
    int lo = 1, hi = -1;
    for (auto v : m.fv_range(f)) lo = std::min(lo, side[static_cast<size_t>(v.idx())]), hi = std::max(hi, side[static_cast<size_t>(v.idx())]);
    if (lo < 0 && hi > 0) return refuse("a triangle crosses the plane x = 0");
    if (lo == 0 && hi == 0) return refuse("a triangle lies in the plane x = 0");
  }

  // Vertices: those at x >= 0 in their order, then the reflections of those at x > 0.
  ModelMesh out;
  std::vector<int> source, kept(m.n_vertices(), -1), reflection(m.n_vertices(), -1);
  std::vector<char> reflected;
  auto add = [&](int v, bool reflect) {
    Eigen::Vector3d p = toEigen(m.point(TriMesh::VertexHandle(v)));
    p = reflect ? reflectedInX(p) : p;
    if (side[static_cast<size_t>(v)] == 0) p.x() = 0;
    source.push_back(v);
    reflected.push_back(reflect);
    return out.mesh.add_vertex({p.x(), p.y(), p.z()}).idx();
  };
  for (int v = 0; v < static_cast<int>(m.n_vertices()); ++v)
    if (side[static_cast<size_t>(v)] >= 0) kept[static_cast<size_t>(v)] = add(v, false);
  for (int v = 0; v < static_cast<int>(m.n_vertices()); ++v)
    if (side[static_cast<size_t>(v)] > 0) reflection[static_cast<size_t>(v)] = add(v, true);
  auto image = [&](int v) { return side[static_cast<size_t>(v)] == 0 ? kept[static_cast<size_t>(v)] : reflection[static_cast<size_t>(v)]; };

  // Faces on the x > 0 side and their reflections (the order of corners reversed, so they face out).
  SegmentMirror mirror_segment(sketch);
  for (auto f : m.faces()) {
    if (hull::sideOfSymmetryPlane(m, f) < 0) continue;
    std::array<int, 3> c{};
    int k = 0;
    for (auto v : m.fv_range(f)) c[static_cast<size_t>(k++)] = v.idx();
    const auto g = out.mesh.add_face(TriMesh::VertexHandle(kept[static_cast<size_t>(c[0])]), TriMesh::VertexHandle(kept[static_cast<size_t>(c[1])]),
                                     TriMesh::VertexHandle(kept[static_cast<size_t>(c[2])]));
    const auto r = out.mesh.add_face(TriMesh::VertexHandle(image(c[2])), TriMesh::VertexHandle(image(c[1])), TriMesh::VertexHandle(image(c[0])));
    if (!g.is_valid() || !r.is_valid()) return refuse("its halves do not join along the plane x = 0");
    out.hullSource(g) = in.hullSource(f);
    const HullSource& s = in.hullSource(f);
    for (int i = 0; i < s.count; ++i) {
      const SegmentRef seg = mirror_segment(s.segments[static_cast<size_t>(i)]);
      if (!seg.valid()) return refuse("the " + std::string(viewName(seg.view)) + " outline '" + strokeAt(sketch, {seg.view, seg.stroke}).id + "' is not its own mirror image");
      out.hullSource(r).add(seg);
    }
  }
  out.mesh.update_normals();

  // Feature edges: those at x >= 0 as they were, their reflections tagged with the mirror strokes.
  for (auto e : m.edges()) {
    const FeatureTag& tag = in.feature(e);
    if (!tag.valid()) continue;
    const auto h = m.halfedge_handle(e, 0);
    const int a = m.from_vertex_handle(h).idx(), b = m.to_vertex_handle(h).idx();
    if (side[static_cast<size_t>(a)] < 0 || side[static_cast<size_t>(b)] < 0) continue;
    const auto kh = out.mesh.find_halfedge(TriMesh::VertexHandle(kept[static_cast<size_t>(a)]), TriMesh::VertexHandle(kept[static_cast<size_t>(b)]));
    const auto rh = out.mesh.find_halfedge(TriMesh::VertexHandle(image(a)), TriMesh::VertexHandle(image(b)));
    if (kh.is_valid()) out.feature(out.mesh.edge_handle(kh)) = tag;
    if (rh.is_valid() && rh != kh) {
      // The side view looks along x: the mirror image of a crease on its near side is its far one.
      CreaseSide crease = tag.crease;
      if (tag.stroke.view == View::Side && crease != CreaseSide::None) crease = crease == CreaseSide::Near ? CreaseSide::Far : CreaseSide::Near;
      out.feature(out.mesh.edge_handle(rh)) = FeatureTag{mirrorStroke(sketch, tag.stroke), mirrorStroke(sketch, tag.partner), tag.type, crease};
    }
  }
  labelPanels(out);

  // Vertex data, and each vertex's mirror image.
  std::vector<Eigen::Vector3d> hull_position(source.size());
  std::vector<VertexConstraint> constraints(source.size());
  t.mirror.assign(source.size(), -1);
  for (size_t i = 0; i < source.size(); ++i) {
    const size_t v = static_cast<size_t>(source[i]);
    VertexConstraint c = t.constraints[v];
    Eigen::Vector3d p = t.hull_position[v];
    if (reflected[i]) p = reflectedInX(p), c.target = reflectedInX(c.target);
    if (side[v] == 0) p.x() = 0, c.target.x() = 0;
    hull_position[i] = p;
    constraints[i] = c;
    t.mirror[i] = reflected[i] ? kept[v] : image(static_cast<int>(v));
  }
  t.mesh = std::move(out);
  t.hull_position = std::move(hull_position);
  t.constraints = std::move(constraints);
  return source;
}

}  // namespace sf

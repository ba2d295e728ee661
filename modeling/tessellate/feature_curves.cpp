// Over 450 lines: laying a stroke on the hull is one walk (ray casting, breakpoints where the
// stroke crosses a crease or a sheet boundary, bridges over what its view cannot see, level
// pairs as sections) whose pieces share the Layer's projectors and the hull's section graph.
#include "tessellate/feature_curves.h"

#include "sketch/outline.h"
#include "sketch/outline_seams.h"
#include "sketch/view_frame.h"
#include "tessellate/curve_reconstruction.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>

#include <algorithm>
#include <map>
#include <optional>

namespace sf {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<TriMesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

struct Hit {
  Eigen::Vector3d point;
  int face;
};

// Casts rays from a view's viewer onto the hull.
class Projector {
 public:
  Projector(const TriMesh& mesh, View view) : mesh_(mesh), tree_(faces(mesh).first, faces(mesh).second, mesh), frame_(ViewFrame::of(view)) {
    tree_.accelerate_distance_queries();
    double lo = 1e300, hi = -1e300;
    for (auto v : mesh.vertices()) lo = std::min(lo, mesh.point(v)[frame_.depth_axis]), hi = std::max(hi, mesh.point(v)[frame_.depth_axis]);
    const Eigen::Vector3d toward = frame_.towardViewer();
    start_depth_ = toward[frame_.depth_axis] > 0 ? hi + 1 + (hi - lo) : lo - 1 - (hi - lo);
    scale_ = std::max(1.0, hi - lo);
    lo_ = lo, hi_ = hi;
  }

  // The hull point under canvas point q, with q's canvas coordinates kept exactly: the one the
  // viewer sees or, given `near_depth`, the one nearest that depth. A paired feature's 3D curve
  // says which surface behind q it lies on (a box's back corner, hidden behind its front one).
  std::optional<Hit> cast(const Eigen::Vector2d& q, std::optional<double> near_depth = std::nullopt) const {
    const Eigen::Vector3d o = frame_.toWorld(q, start_depth_);
    const Eigen::Vector3d d = -frame_.towardViewer();
    const K::Ray_3 ray(K::Point_3(o.x(), o.y(), o.z()), K::Vector_3(d.x(), d.y(), d.z()));
    // The point of one intersection that counts: a segment (the ray in the plane of a face) gives
    // its end nearer the viewer, or its point nearest `near_depth`. A ray along the faces it
    // grazes (onto a cap's crown, in the planes of the faces either side of the apex) can come
    // back as a segment reaching out to its origin: no surface there.
    auto inRange = [&](double depth) { return depth >= lo_ - 1e-6 * scale_ && depth <= hi_ + 1e-6 * scale_; };
    auto pointOf = [&](const auto& object) -> std::optional<double> {
      if (const K::Point_3* pt = boost::get<K::Point_3>(&object)) return (*pt)[frame_.depth_axis];
      const K::Segment_3* s = boost::get<K::Segment_3>(&object);
      if (!s) return std::nullopt;
      const double d0 = s->source()[frame_.depth_axis], d1 = s->target()[frame_.depth_axis];
      if (near_depth) {
        if (!inRange(d0) || !inRange(d1)) return std::nullopt;
        return std::clamp(*near_depth, std::min(d0, d1), std::max(d0, d1));
      }
      return CGAL::squared_distance(s->source(), ray.source()) < CGAL::squared_distance(s->target(), ray.source()) ? d0 : d1;
    };
    std::optional<double> depth;
    int face = -1;
    if (near_depth) {
      std::vector<Tree::Intersection_and_primitive_id<K::Ray_3>::Type> hits;
      tree_.all_intersections(ray, std::back_inserter(hits));
      for (const auto& hit : hits)
        if (const auto dh = pointOf(hit.first); dh && (!depth || std::abs(*dh - *near_depth) < std::abs(*depth - *near_depth)))
          depth = dh, face = static_cast<int>(hit.second.idx());
    } else if (const auto hit = tree_.first_intersection(ray)) {
      depth = pointOf(hit->first);
      face = static_cast<int>(hit->second.idx());
    }
    if (!depth || !inRange(*depth)) return std::nullopt;
    return Hit{frame_.toWorld(q, *depth), face};
  }

  double scale() const { return scale_; }

 private:
  const TriMesh& mesh_;
  Tree tree_;
  ViewFrame frame_;
  double start_depth_ = 0, scale_ = 1, lo_ = 0, hi_ = 0;  // lo_, hi_: the mesh's depth range
};

// A candidate point along a stroke segment: sigma in [0, 1] along the segment.
struct Breakpoint {
  double sigma;
  FeaturePoint point;
  bool hit;
  size_t segment = 0;  // the stroke segment it lies on
};

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The point on the reconstructed curve that projects (in `frame`) onto canvas point q.
Eigen::Vector3d onCurve(const std::vector<Eigen::Vector3d>& curve, const ViewFrame& frame, const Eigen::Vector2d& q) {
  double best = 1e300;
  Eigen::Vector3d out = curve.front();
  for (size_t k = 0; k + 1 < curve.size(); ++k) {
    const Eigen::Vector2d a = frame.toCanvas(curve[k]), b = frame.toCanvas(curve[k + 1]);
    const double len2 = (b - a).squaredNorm();
    const double t = len2 > 0 ? std::clamp((q - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + t * (b - a) - q).norm();
    if (d < best) best = d, out = curve[k] + t * (curve[k + 1] - curve[k]);
  }
  return out;
}

// The key of a point on the hull in a section's graph (below): its hull vertex (id) or hull
// edge (n_vertices + id), or -1 (a ray hit inside a face).
int sectionKey(const TriMesh& m, const FeaturePoint& p) {
  if (p.hull_vertex >= 0) return p.hull_vertex;
  if (p.hull_edge >= 0) return static_cast<int>(m.n_vertices()) + p.hull_edge;
  return -1;
}

// The hull's section by a plane, as a graph: crossing points keyed by sectionKey, and per face
// the segment joining its two crossings. `height`
// is the signed distance to the plane, affine in the point; a hull vertex at height 0 counts
// as above, so the section runs along hull edges lying in the plane rather than through both
// of their faces. Only segments whose two ends `keep` are made.
struct Section {
  struct Segment {
    int a, b, face;
  };
  std::map<int, FeaturePoint> points;
  std::vector<Segment> segments;
  std::map<int, std::vector<int>> at;  // key -> segments ending there
};

template <class Height, class Keep>
Section sectionOf(const TriMesh& m, Height height, Keep keep) {
  Section out;
  auto crossing = [&](TriMesh::HalfedgeHandle h) {
    const auto u = m.from_vertex_handle(h), w = m.to_vertex_handle(h);
    const double du = height(toEigen(m.point(u))), dw = height(toEigen(m.point(w)));
    if ((du >= 0) == (dw >= 0)) return -1;
    FeaturePoint fp;
    if (du == 0 || dw == 0) {
      const auto v = du == 0 ? u : w;
      fp.hull_vertex = v.idx(), fp.position = toEigen(m.point(v));
    } else {
      const auto e = m.edge_handle(h);
      const auto h0 = m.halfedge_handle(e, 0);
      const Eigen::Vector3d p0 = toEigen(m.point(m.from_vertex_handle(h0))), p1 = toEigen(m.point(m.to_vertex_handle(h0)));
      const double d0 = height(p0), d1 = height(p1);
      fp.hull_edge = e.idx(), fp.edge_t = d0 / (d0 - d1), fp.position = p0 + fp.edge_t * (p1 - p0);
    }
    fp.target = fp.position;
    const int key = sectionKey(m, fp);
    out.points.emplace(key, fp);
    return key;
  };
  for (auto f : m.faces()) {
    std::vector<int> keys;
    for (auto h : m.fh_range(f))
      if (const int k = crossing(h); k >= 0) keys.push_back(k);
    if (keys.size() != 2 || keys[0] == keys[1]) continue;
    if (!keep(out.points[keys[0]].position) || !keep(out.points[keys[1]].position)) continue;
    const int id = static_cast<int>(out.segments.size());
    out.segments.push_back({keys[0], keys[1], f.idx()});
    out.at[keys[0]].push_back(id), out.at[keys[1]].push_back(id);
  }
  return out;
}

// The way over the hull from laid point a to laid point b along its section by the plane
// through a with normal `normal`: the hidden part of a stroke, which its view sees edge-on (a
// seam drawn down a boot's front, over an instep that dips behind a bump). The shorter way
// round, if it is at most three times the straight distance plus 10 mm; its inner points go to
// `points` and the face of each of its segments to `faces`. False when there is none.
bool sectionPath(const TriMesh& m, const FeaturePoint& a, const FeaturePoint& b, const Eigen::Vector3d& normal,
                 std::vector<FeaturePoint>& points, std::vector<int>& faces) {
  const int from = sectionKey(m, a);
  if (from < 0 || sectionKey(m, b) < 0 || from == sectionKey(m, b)) return false;
  const Eigen::Vector3d origin = a.position;
  Section section = sectionOf(m, [&](const Eigen::Vector3d& p) { return normal.dot(p - origin); }, [](const Eigen::Vector3d&) { return true; });
  if (!section.points.count(from)) return false;
  // b lies in the plane only to rounding: its node is the section point at it (its edge's
  // crossing, or a vertex a hair off the plane that the section passes beside).
  int to = -1;
  for (const auto& [key, p] : section.points)
    if ((p.position - b.position).norm() <= 1e-9 * std::max(1.0, (b.position - a.position).norm()) && key != from) to = key;
  if (to < 0) return false;
  const double bound = 3 * (b.position - a.position).norm() + 10;
  bool found = false;
  double best = bound;
  for (int first : section.at[from]) {
    std::vector<FeaturePoint> way;
    std::vector<int> way_faces;
    double length = 0;
    int key = from, seg = first;
    while (seg >= 0 && length <= best) {
      const Section::Segment& s = section.segments[static_cast<size_t>(seg)];
      const int next = s.a == key ? s.b : s.a;
      length += (section.points[next].position - section.points[key].position).norm();
      way_faces.push_back(s.face);
      if (next == to) break;
      way.push_back(section.points[next]);
      const auto& here = section.at[next];
      key = next;
      seg = here.size() == 2 && next != from ? (here[0] == seg ? here[1] : here[0]) : -1;  // a branch, an end or round: no way on
    }
    if (seg < 0 || length > best) continue;
    found = true, best = length;
    points = std::move(way), faces = std::move(way_faces);
  }
  return found;
}

// Of the hull points a stroke's canvas point could mean, the higher this the likelier: the one
// nearer the viewer or, for a paired feature (the depth of its 3D curve there), nearer the curve.
double preference(const ViewFrame& frame, const Eigen::Vector3d& p, std::optional<double> curve_depth) {
  return curve_depth ? -std::abs(frame.depthOf(p) - *curve_depth) : p.dot(frame.towardViewer());
}

// The hull vertex most preferred (above) among those whose projection is canvas point q
// (within tol), or -1.
int vertexAt(const TriMesh& m, const ViewFrame& frame, const Eigen::Vector2d& q, double tol, std::optional<double> curve_depth) {
  int best = -1;
  double best_score = -1e300;
  for (auto v : m.vertices()) {
    const Eigen::Vector3d p = toEigen(m.point(v));
    if ((frame.toCanvas(p) - q).norm() > tol) continue;
    if (const double score = preference(frame, p, curve_depth); score > best_score) best_score = score, best = v.idx();
  }
  return best;
}

class Layer {
 public:
  Layer(const Sketch& sketch, const ModelMesh& hull, const HullSheets& sheets) : sketch_(sketch), hull_(hull), sheets_(sheets) {}

  // Lays the stroke `ref` along its view; `curve3d`, when given, supplies targets and breakpoints;
  // `part`, when given, is the open polyline (canvas mm) of the stroke to lay instead of all of it.
  std::vector<FeatureCurve> lay(StrokeRef ref, StrokeRef partner, const std::vector<Eigen::Vector3d>* curve3d,
                                const std::vector<Eigen::Vector2d>* part = nullptr) {
    const Stroke& stroke = strokeAt(sketch_, ref);
    const TriMesh& m = hull_.mesh;
    const ViewFrame frame = ViewFrame::of(ref.view);
    Projector& proj = projector(ref.view);
    const double tol = 1e-9 * proj.scale();
    // A paired feature lies on the hull where its 3D curve is, seen or not; a one-view one where
    // the viewer sees it.
    auto curveDepth = [&](const Eigen::Vector2d& q) -> std::optional<double> {
      if (!curve3d) return std::nullopt;
      return frame.depthOf(onCurve(*curve3d, frame, q));
    };

    // Break edges projected into the view.
    std::vector<std::pair<TriMesh::EdgeHandle, std::array<Eigen::Vector2d, 2>>> edges;
    for (auto e : m.edges()) {
      if (!sheets_.break_edge[e.idx()]) continue;
      const auto h = m.halfedge_handle(e, 0);
      edges.push_back({e, {frame.toCanvas(toEigen(m.point(m.from_vertex_handle(h)))), frame.toCanvas(toEigen(m.point(m.to_vertex_handle(h))))}});
    }

    std::vector<Breakpoint> all;
    std::vector<Eigen::Vector2d> pts = part ? *part : stroke.points;
    if (!part && stroke.closed) pts.push_back(pts.front());
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
      const Eigen::Vector2d a = pts[i], b = pts[i + 1], ab = b - a;
      std::vector<Breakpoint> seg;
      auto castAt = [&](double sigma) {
        const Eigen::Vector2d q = a + sigma * ab;
        const auto hit = proj.cast(q, curveDepth(q));
        Breakpoint bp{sigma, {}, hit.has_value()};
        if (hit) {
          bp.point.position = bp.point.target = hit->point;
        } else if (const int v = vertexAt(m, frame, q, tol, curveDepth(q)); v >= 0) {
          // A ray onto a hull vertex alone grazes it (a cap's crown, where a gore drawn to the
          // apex ends): the vertex is the point seen (nearest the curve, for a paired feature).
          bp.hit = true;
          bp.point.hull_vertex = v;
          bp.point.position = bp.point.target = toEigen(m.point(TriMesh::VertexHandle(v)));
        }
        seg.push_back(bp);
      };
      castAt(0.0);
      if (i + 2 == pts.size()) castAt(1.0);
      if (curve3d)
        for (const auto& c : *curve3d) {
          const Eigen::Vector2d q = frame.toCanvas(c);
          const double len2 = ab.squaredNorm();
          const double s = len2 > 0 ? (q - a).dot(ab) / len2 : 0;
          if (s > 0 && s < 1 && std::abs(cross2(ab, q - a)) <= 1e-9 * std::max(1.0, len2)) castAt(s);
        }
      for (const auto& [e, pq] : edges) {
        const Eigen::Vector2d& p = pq[0];
        const Eigen::Vector2d r = pq[1] - p;
        const double den = cross2(ab, r);
        if (std::abs(den) <= 1e-14 * std::max(1.0, ab.norm() * r.norm())) continue;  // parallel: seen edge-on or along
        const double sigma = cross2(p - a, r) / den, t = cross2(p - a, ab) / den;
        if (sigma < -1e-12 || sigma > 1 + 1e-12 || t < -1e-12 || t > 1 + 1e-12) continue;
        const auto h = m.halfedge_handle(e, 0);
        const Eigen::Vector3d p0 = toEigen(m.point(m.from_vertex_handle(h))), p1 = toEigen(m.point(m.to_vertex_handle(h)));
        FeaturePoint fp;
        fp.position = p0 + std::clamp(t, 0.0, 1.0) * (p1 - p0);
        // Keep it only where that edge is what the viewer sees: nothing of the hull nearer to
        // the viewer along the ray (a ray grazing the edge may pass it and hit a farther sheet);
        // for a paired feature, nothing nearer its curve.
        const Eigen::Vector2d q = a + std::clamp(sigma, 0.0, 1.0) * ab;
        const auto hit = proj.cast(q, curveDepth(q));
        const double nearer = hit ? (hit->point - fp.position).dot(frame.towardViewer()) : 0;
        if ((curve3d ? std::abs(nearer) : nearer) > 1e-4 * proj.scale()) continue;
        if (t <= 1e-12) fp.hull_vertex = m.from_vertex_handle(h).idx();
        else if (t >= 1 - 1e-12) fp.hull_vertex = m.to_vertex_handle(h).idx();
        else fp.hull_edge = e.idx(), fp.edge_t = t;
        if (fp.hull_vertex >= 0) fp.position = toEigen(m.point(TriMesh::VertexHandle(fp.hull_vertex)));
        fp.target = fp.position;
        seg.push_back({std::clamp(sigma, 0.0, 1.0), fp, true});
      }
      std::stable_sort(seg.begin(), seg.end(), [](const Breakpoint& x, const Breakpoint& y) { return x.sigma < y.sigma; });
      // A ray that misses where a hull edge crossing was found grazes the hull's boundary (a
      // seam ending exactly on a sole that is level in both views): the crossing stands, or the
      // miss would end the run one breakpoint early and leave the seam short of the boundary.
      std::vector<Breakpoint> kept;
      for (const Breakpoint& bp : seg)
        if (bp.hit || std::none_of(seg.begin(), seg.end(), [&](const Breakpoint& o) { return o.hit && std::abs(o.sigma - bp.sigma) <= 1e-12; }))
          kept.push_back(bp);
      seg = std::move(kept);
      // Merge coincident breakpoints, preferring points on hull edges/vertices over ray hits.
      // Points at the same place along the stroke but different depths (a ray grazing a rim sees
      // through an opening): the viewer sees the nearest; a paired feature takes the one nearest
      // its curve (preference).
      for (Breakpoint bp : seg) {
        bp.segment = i;
        if (!all.empty() && all.back().hit && bp.hit && (all.back().point.position - bp.point.position).norm() <= tol) {
          if (all.back().point.hull_vertex < 0 && all.back().point.hull_edge < 0) all.back() = bp;
          continue;
        }
        if (!all.empty() && all.back().hit && bp.hit && std::abs(all.back().sigma - bp.sigma) <= 1e-12 && all.back().segment == i) {
          const auto depth = curveDepth(a + bp.sigma * ab);
          if (preference(frame, bp.point.position, depth) > preference(frame, all.back().point.position, depth)) all.back() = bp;
          continue;
        }
        all.push_back(bp);
      }
    }

    // Runs of hits whose segments lie on one planar hull face region.
    std::vector<FeatureCurve> runs;
    FeatureCurve run;
    auto flush = [&]() {
      if (run.points.size() >= 2) runs.push_back(run);
      run = FeatureCurve{};
    };
    for (size_t k = 0; k < all.size(); ++k) {
      if (!all[k].hit) {
        flush();
        continue;
      }
      if (!run.points.empty()) {
        const FeaturePoint& prev = run.points.back();
        const Eigen::Vector3d mid3 = 0.5 * (prev.position + all[k].point.position);
        const auto mid = proj.cast(frame.toCanvas(mid3), curveDepth(frame.toCanvas(mid3)));
        bool ok = mid.has_value();
        if (ok) {
          const auto f = TriMesh::FaceHandle(mid->face);
          const auto n = m.normal(f);
          const auto p0 = m.point(*m.cfv_iter(f));
          const Eigen::Vector3d nn(n[0], n[1], n[2]), o = toEigen(p0);
          ok = std::abs(nn.dot(prev.position - o)) <= 1e-6 * proj.scale() && std::abs(nn.dot(all[k].point.position - o)) <= 1e-6 * proj.scale();
        }
        if (ok) {
          run.segment_face.push_back(mid->face);
        } else if (!bridgeHidden(all[k - 1], all[k], curve3d != nullptr, pts, run)) {
          flush();
        }
      }
      if (run.points.empty()) {
        run.stroke = ref;
        run.partner = partner;
        run.type = stroke.type;
      }
      run.points.push_back(all[k].point);
    }
    flush();
    if (curve3d)
      for (auto& r : runs)
        for (auto& p : r.points) p.target = onCurve(*curve3d, frame, frame.toCanvas(p.position));
    return runs;
  }

 private:
  // Between two consecutive breakpoints of one stroke segment that are not on one planar hull
  // region, the part of the surface the view does not see (a dip behind a bump; the view sees
  // the stroke jump in depth there): the run goes on over it along the hull's section by the
  // plane through the segment and the view direction, when that way exists and projects onto
  // the stroke. Else the run ends there. A paired stroke's curve is not its own to route.
  // pts: the stroke's points (a closed one's first again at the end).
  bool bridgeHidden(const Breakpoint& a, const Breakpoint& b, bool paired, const std::vector<Eigen::Vector2d>& pts, FeatureCurve& run) {
    if (paired || a.segment != b.segment) return false;
    const ViewFrame frame = ViewFrame::of(run.stroke.view);
    const Eigen::Vector3d along = frame.toWorld(pts[a.segment + 1], 0) - frame.toWorld(pts[a.segment], 0);
    const Eigen::Vector3d normal = along.cross(frame.towardViewer());
    if (!(normal.norm() > 0)) return false;
    std::vector<FeaturePoint> way;
    std::vector<int> faces;
    if (!sectionPath(hull_.mesh, a.point, b.point, normal.normalized(), way, faces)) return false;
    const double tol = 1e-9 * projector(run.stroke.view).scale();
    for (const FeaturePoint& p : way)
      if (distanceToPolyline(pts, false, frame.toCanvas(p.position)) > tol) return false;
    run.points.insert(run.points.end(), way.begin(), way.end());
    run.segment_face.insert(run.segment_face.end(), faces.begin(), faces.end());
    return true;
  }

  Projector& projector(View v) {
    auto& slot = projectors_[static_cast<size_t>(v)];
    if (!slot) slot.emplace(hull_.mesh, v);
    return *slot;
  }
  const Sketch& sketch_;
  const ModelMesh& hull_;
  const HullSheets& sheets_;
  std::array<std::optional<Projector>, 3> projectors_;
};

// The height (on the views' shared axis) at which both strokes of a pair are drawn, when every
// point of both is there: a level pair, as conditioning leaves one drawn level.
std::optional<double> levelOf(const Stroke& a, View va, const Stroke& b, View vb) {
  const int axis = sharedAxis(va, vb);
  const int ca = ViewFrame::of(va).canvasCoordinate(axis), cb = ViewFrame::of(vb).canvasCoordinate(axis);
  const double level = a.points.front()[ca];
  for (const Eigen::Vector2d& p : a.points)
    if (p[ca] != level) return std::nullopt;
  for (const Eigen::Vector2d& p : b.points)
    if (p[cb] != level) return std::nullopt;
  return level;
}

// A level pair says where a curve runs around the model, not which point of one stroke is which
// of the other's (the minimal-length mapping of two level strokes is arbitrary), and its curve
// goes round behind as well as in front (a bag's bottom seam): it is the hull's section at that
// height, where it lies within both strokes' extents (sectionOf). One curve per connected
// piece; a closed one ends on its first point.
std::vector<FeatureCurve> laySection(const TriMesh& m, StrokeRef ref, StrokeRef partner, const Sketch& sketch, double level) {
  const int axis = sharedAxis(ref.view, partner.view);
  // Per stroke, the extent of the canvas coordinate that is not the height.
  struct Extent {
    ViewFrame frame;
    int c;
    double lo = 1e300, hi = -1e300;
  };
  std::vector<Extent> extents;
  for (StrokeRef r : {ref, partner}) {
    Extent x{ViewFrame::of(r.view), 1 - ViewFrame::of(r.view).canvasCoordinate(axis)};
    for (const Eigen::Vector2d& q : strokeAt(sketch, r).points) x.lo = std::min(x.lo, q[x.c]), x.hi = std::max(x.hi, q[x.c]);
    extents.push_back(x);
  }
  auto within = [&](const Eigen::Vector3d& p) {
    for (const Extent& x : extents) {
      const double u = x.frame.toCanvas(p)[x.c], tol = 1e-9 * std::max(1.0, x.hi - x.lo);
      if (u < x.lo - tol || u > x.hi + tol) return false;
    }
    return true;
  };
  Section section = sectionOf(m, [&](const Eigen::Vector3d& p) { return p[axis] - level; }, within);
  auto& points = section.points;
  auto& segments = section.segments;
  auto& at = section.at;
  std::vector<char> used(segments.size(), 0);
  std::vector<FeatureCurve> out;
  auto walk = [&](int key) {
    FeatureCurve curve{ref, partner, strokeAt(sketch, ref).type, {points[key]}, {}};
    for (;;) {
      const auto& here = at[key];
      int next = -1;
      if (here.size() <= 2)
        for (int s : here)
          if (!used[static_cast<size_t>(s)]) next = s;
      if (next < 0) break;
      used[static_cast<size_t>(next)] = 1;
      const Section::Segment& seg = segments[static_cast<size_t>(next)];
      key = seg.a == key ? seg.b : seg.a;
      curve.points.push_back(points[key]);
      curve.segment_face.push_back(seg.face);
    }
    if (curve.points.size() >= 2) out.push_back(std::move(curve));
  };
  for (const auto& [key, list] : at)
    if (list.size() != 2) walk(key);  // open pieces from their ends (or where pieces meet)
  for (size_t s = 0; s < segments.size(); ++s)
    if (!used[s]) walk(segments[s].a);  // then the closed ones
  return out;
}

// A stroke's points beyond the hull on the side away from its view's viewer (world mm).
std::vector<Eigen::Vector3d> farCurve(const Stroke& s, View v, const TriMesh& hull) {
  const ViewFrame frame = ViewFrame::of(v);
  const bool toward_is_up = frame.towardViewer()[frame.depth_axis] > 0;
  double far = toward_is_up ? 1e300 : -1e300;
  for (auto vh : hull.vertices()) {
    const double d = hull.point(vh)[frame.depth_axis];
    far = toward_is_up ? std::min(far, d) : std::max(far, d);
  }
  far += toward_is_up ? -10.0 : 10.0;
  std::vector<Eigen::Vector3d> curve;
  for (const Eigen::Vector2d& p : s.points) curve.push_back(frame.toWorld(p, far));
  if (s.closed && !s.points.empty()) curve.push_back(frame.toWorld(s.points.front(), far));
  return curve;
}

}  // namespace

std::vector<FeatureCurve> layFeatureCurves(const Sketch& sketch, const ModelMesh& hull, const HullSheets& sheets,
                                           Diagnostics& diag) {
  Layer layer(sketch, hull, sheets);
  std::vector<FeatureCurve> out;
  for (View v : kAllViews) {
    const auto& strokes = sketch.view(v).strokes;
    for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
      const Stroke& s = strokes[i];
      if (s.type != StrokeType::Seam && s.type != StrokeType::Fold) continue;
      const StrokeRef ref{v, i};
      std::optional<StrokeRef> partner = s.pair.empty() ? std::nullopt : findStroke(sketch, s.pair);
      // Along an outline the seam is a crease of the hull (crease_seams.h), and so is its
      // partner; only its parts off the outline are laid, as seams of its own view.
      if (const SeamAlongOutlines along = seamAlongOutlines(sketch, v, s); along.alongOutline()) {
        for (const auto& piece : along.off) {
          const auto laid = layer.lay(ref, {}, nullptr, &piece);
          out.insert(out.end(), laid.begin(), laid.end());
        }
        continue;
      }
      if (partner && isOutlineSeam(sketch, partner->view, strokeAt(sketch, *partner))) continue;
      if (partner && static_cast<int>(partner->view) < static_cast<int>(v)) continue;  // laid with its partner
      std::vector<FeatureCurve> runs;
      const std::optional<double> level = partner ? levelOf(s, v, strokeAt(sketch, *partner), partner->view) : std::nullopt;
      if (level) {
        runs = laySection(hull.mesh, ref, *partner, sketch, *level);
      } else if (partner) {
        const Stroke& p = strokeAt(sketch, *partner);
        auto curve = reconstructPairedCurve({v, partner->view, s.points, p.points});
        if (curve) {
          runs = layer.lay(ref, *partner, &curve->points);
        } else {
          diag.warning(Code::PairNoOverlap,
                       "The paired strokes '" + s.id + "' and '" + s.pair +
                           "' do not overlap on their shared axis, so no 3D curve joins them; '" + s.id +
                           "' is used alone.",
                       s.id);
          runs = layer.lay(ref, {}, nullptr);
        }
      } else if (s.far_side) {
        // The far side's copy of a symmetric design's feature (sketch/symmetry.h): laid where
        // its points meet the hull farthest from the viewer, as if its curve ran beyond the back.
        const auto far = farCurve(s, v, hull.mesh);
        runs = layer.lay(ref, {}, &far);
      } else {
        runs = layer.lay(ref, {}, nullptr);
      }
      if (runs.empty())
        diag.warning(Code::FeatureMissesModel,
                     std::string("The ") + strokeTypeName(s.type) + " '" + s.id + "' does not meet the model as seen in the " +
                         viewName(v) + " view; it is left out.",
                     s.id);
      out.insert(out.end(), runs.begin(), runs.end());
    }
  }
  return out;
}

}  // namespace sf

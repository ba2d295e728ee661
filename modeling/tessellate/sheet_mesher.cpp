#include "tessellate/sheet_mesher.h"

#include "diagnostics/expects.h"

#include <Eigen/Geometry>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Delaunay_mesher_no_edge_refinement_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/assertions_behaviour.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <queue>
#include <set>

namespace sf {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct Index {
  int value = -1;  // the input point, or -1 for a point the mesher or an intersection added
};
// Handles compared by insertion order instead of address: CGAL's mesher keeps its clusters in
// maps keyed by vertex handle (and markDomain keys faces by handle), so with addresses the order
// it visits them in, and with it the mesh, could change with the heap's layout.
template <class Base>
class TimeStamped : public Base {
 public:
  using Has_timestamp = CGAL::Tag_true;
  template <class Tds2>
  struct Rebind_TDS {
    using Other = TimeStamped<typename Base::template Rebind_TDS<Tds2>::Other>;
  };
  using Base::Base;
  std::size_t time_stamp() const { return time_stamp_; }
  void set_time_stamp(std::size_t stamp) { time_stamp_ = stamp; }

 private:
  std::size_t time_stamp_ = std::size_t(-1);
};
using Vb = TimeStamped<CGAL::Triangulation_vertex_base_with_info_2<Index, K>>;
using Fb = TimeStamped<CGAL::Delaunay_mesh_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// CGAL's size and shape criteria, except that a triangle whose circumradius is below a floor is
// not refined for its shape: refinement would split it at its circumcentre, closer than the floor
// to its corners. Where a feature crosses a hull crease at a small angle, the shape bound cannot
// hold at the crossing, and Ruppert refinement cascades toward it: the boot's fold crosses its
// instep creases at 11-20 degrees, and left clusters of triangles with 0.005 mm edges, hundreds of
// vertices whose 1-rings were too small to reach the report's threshold. A sliver (an angle below
// about 0.6 degrees: lines too close to separate) is still refined, and the mesher stops there.
constexpr double kSliverShapeBound = 1e-4;  // the squared sine of the smallest angle
class Criteria : public CGAL::Delaunay_mesh_size_criteria_2<CDT> {
  using Base = CGAL::Delaunay_mesh_size_criteria_2<CDT>;

 public:
  Criteria(double shape_bound, double size_bound, double floor) : Base(shape_bound, size_bound), floor_(floor) {}

  class Is_bad : public Base::Is_bad {
   public:
    Is_bad(const Base::Is_bad& base, double floor) : Base::Is_bad(base), squared_floor_(floor * floor) {}
    using Base::Is_bad::operator();
    CGAL::Mesh_2::Face_badness operator()(const CDT::Face_handle& f, Quality& q) const {
      const CGAL::Mesh_2::Face_badness badness = Base::Is_bad::operator()(f, q);
      if (badness != CGAL::Mesh_2::BAD || q.sine() < kSliverShapeBound) return badness;
      const K::Point_2 &a = f->vertex(0)->point(), &b = f->vertex(1)->point(), &c = f->vertex(2)->point();
      const double area = CGAL::area(a, b, c);  // R^2 = |ab|^2 |bc|^2 |ca|^2 / (16 area^2)
      if (CGAL::squared_distance(a, b) * CGAL::squared_distance(b, c) * CGAL::squared_distance(c, a) >= 16 * area * area * squared_floor_)
        return badness;
      q.first = this->B;  // its stored quality must say the same (CGAL reads it back)
      return CGAL::Mesh_2::NOT_BAD;
    }

   private:
    double squared_floor_;
  };
  Is_bad is_bad_object() const { return Is_bad(Base::is_bad_object(), floor_); }

 private:
  double floor_;
};
using FixedEdgeMesher = CGAL::Delaunay_mesher_no_edge_refinement_2<CDT, Criteria>;
using SplittingMesher = CGAL::Delaunay_mesher_2<CDT, Criteria>;

// CGAL's size criterion bounds each triangle's longest edge; with the angle bound the meshes
// come out with a mean edge of about 0.6 of that bound (measured on the examples), so the bound
// is set for a mean edge of target_edge_mm.
constexpr double kMeanToLongestEdge = 0.6;

// The shape bound of CGAL's criteria, the squared sine of the smallest angle: 0.125 asks for
// about 20.7 degrees, the most for which Ruppert refinement is known to end; the relaxed bound
// asks for about 5.7. (A bound of 0, size only, made CGAL's mesher segfault on a fuzz input.)
constexpr double kQualityShapeBound = 0.125;
constexpr double kRelaxedShapeBound = 0.01;

// The circumradius, as a share of the target edge, below which a triangle is not refined for its
// shape (Criteria).
constexpr double kShapeFloor = 0.5;

enum class Refinement { Done, Cascaded, Failed, NoArea };

// Refines until the criteria hold, or gives up past `max_vertices` or as many steps (Cascaded:
// where input points or lines lie closer together than the mesher can separate, the shape
// criterion cascades), or when one of CGAL's assertions fails (Failed).
template <class Mesher>
Refinement refine(CDT& cdt, double h, double shape_bound, size_t max_vertices) {
  // A step normally inserts a point; CGAL's mesher can also cycle without inserting any (a
  // pipeline fuzz input: two triangular silhouettes, 185 vertices, steps without end), so the
  // steps are bounded too. Its assertions stay on in this file (CMakeLists.txt): one that fails
  // ends the refinement here.
  try {
    Mesher mesher(cdt, Criteria(shape_bound, h / kMeanToLongestEdge, kShapeFloor * h));
    mesher.init(true);
    const size_t max_steps = 4 * max_vertices + 10000;
    for (size_t steps = 0; !mesher.is_refinement_done(); ++steps) {
      if (cdt.number_of_vertices() > max_vertices || steps > max_steps) return Refinement::Cascaded;
      mesher.step_by_step_refine_mesh();
    }
  } catch (const CGAL::Failure_exception&) {
    return Refinement::Failed;
  }
  return Refinement::Done;
}

// A few times the vertices a mesh of the input's bounding box at edge h would have. A mesh
// refined past it is cascading (a crowded replayed doctor bag reached 190,000 vertices for
// about 12,000, and the later stages then took minutes).
size_t vertexLimit(const SheetMeshInput& in) {
  Eigen::AlignedBox2d box;
  for (const auto& p : in.points) box.extend(p);
  const double h = std::max(1e-6, in.target_edge_mm);
  const double cells = box.isEmpty() ? 0 : box.volume() / (0.43 * h * h);
  return static_cast<size_t>(std::min(1e8, 4 * cells)) + 4 * in.points.size() + 1000;
}

std::pair<int, int> key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// Marks the faces inside the sheet: crossing a boundary edge flips inside/outside, crossing a
// feature edge does not.
void markDomain(CDT& cdt, const std::set<std::pair<int, int>>& boundary) {
  for (auto f : cdt.all_face_handles()) f->set_in_domain(false);
  std::map<CDT::Face_handle, bool> seen;
  std::queue<std::pair<CDT::Face_handle, bool>> queue;
  queue.push({cdt.infinite_face(), false});
  seen[cdt.infinite_face()] = true;
  while (!queue.empty()) {
    auto [f, inside] = queue.front();
    queue.pop();
    f->set_in_domain(inside && !cdt.is_infinite(f));
    for (int i = 0; i < 3; ++i) {
      const auto nb = f->neighbor(i);
      if (seen.count(nb)) continue;
      const int a = f->vertex(CDT::cw(i))->info().value, b = f->vertex(CDT::ccw(i))->info().value;
      const bool crosses = f->is_constrained(i) && a >= 0 && b >= 0 && boundary.count(key(a, b));
      seen[nb] = true;
      queue.push({nb, crosses ? !inside : inside});
    }
  }
}

// The input segment a new point lies on, and where.
void addSplit(const SheetMeshInput& in, const K::Point_2& p, std::vector<SheetMeshOutput::Split>& splits) {
  auto test = [&](const std::array<int, 2>& seg, bool boundary, int tag) {
    const Eigen::Vector2d a = in.points[seg[0]], b = in.points[seg[1]];
    const K::Segment_2 s(K::Point_2(a.x(), a.y()), K::Point_2(b.x(), b.y()));
    const double len = std::sqrt(s.squared_length());
    if (len == 0 || std::sqrt(CGAL::squared_distance(s, p)) > 1e-9 * (1 + len)) return false;
    splits.push_back({boundary, tag, (Eigen::Vector2d(p.x(), p.y()) - a).norm() / len});
    return true;
  };
  for (size_t k = 0; k < in.boundary.size(); ++k)
    if (test(in.boundary[k], true, in.boundary_tag[k])) return;
  for (size_t k = 0; k < in.features.size(); ++k)
    if (test(in.features[k], false, in.feature_tag[k])) return;
}

// True when the interiors of segments pq and rs cross at a single point. CGAL would construct
// that point inexactly, and its mesher can then fail inside the refinement. Touching at an end
// point and collinear overlaps need no construction and are fine.
bool crosses(const K::Point_2& p, const K::Point_2& q, const K::Point_2& r, const K::Point_2& s) {
  const auto o1 = CGAL::orientation(p, q, r), o2 = CGAL::orientation(p, q, s);
  const auto o3 = CGAL::orientation(r, s, p), o4 = CGAL::orientation(r, s, q);
  return o1 != CGAL::COLLINEAR && o2 != CGAL::COLLINEAR && o1 != o2 && o3 != CGAL::COLLINEAR && o4 != CGAL::COLLINEAR && o3 != o4;
}

// The constrained triangulation of the input, its domain marked. Feature segments that would
// cross a constraint where no point was given are left out (`usable`, their tags in `dropped`).
struct Triangulation {
  CDT cdt;
  std::vector<CDT::Vertex_handle> vh;
  std::vector<char> usable;
  std::vector<int> dropped;
  std::map<std::pair<int, int>, int> feature_of;
};

// False when the input has no area (its points all on one line): there is no domain to mark.
bool triangulate(const SheetMeshInput& in, Triangulation& t) {
  CDT& cdt = t.cdt;
  std::vector<CDT::Vertex_handle>& vh = t.vh;
  vh.resize(in.points.size());
  for (size_t i = 0; i < in.points.size(); ++i) {
    vh[i] = cdt.insert(K::Point_2(in.points[i].x(), in.points[i].y()));
    vh[i]->info().value = static_cast<int>(i);
  }
  std::set<std::pair<int, int>> boundary;
  for (size_t k = 0; k < in.boundary.size(); ++k) {
    const auto& e = in.boundary[k];
    if (vh[e[0]] == vh[e[1]]) continue;
    cdt.insert_constraint(vh[e[0]], vh[e[1]]);
    if (!in.boundary_inside[k]) boundary.insert(key(vh[e[0]]->info().value, vh[e[1]]->info().value));
  }
  // (Feature crossings are split before meshing, so this only catches rounding misses.)
  std::vector<char>& usable = t.usable;
  usable.assign(in.features.size(), 1);
  std::vector<std::array<int, 2>> others = in.boundary;
  for (size_t k = 0; k < in.features.size(); ++k) {
    const auto& e = in.features[k];
    const K::Point_2 &p = vh[e[0]]->point(), &q = vh[e[1]]->point();
    const auto box = K::Segment_2(p, q).bbox();
    auto clash = [&](const std::array<int, 2>& o) {
      const K::Point_2 &r = vh[o[0]]->point(), &u = vh[o[1]]->point();
      return CGAL::do_overlap(box, K::Segment_2(r, u).bbox()) && crosses(p, q, r, u);
    };
    bool bad = std::any_of(others.begin(), others.end(), clash);
    for (size_t j = 0; j < k && !bad; ++j) bad = usable[j] && clash(in.features[j]);
    if (bad) {
      usable[k] = 0;
      t.dropped.push_back(in.feature_tag[k]);
    }
  }
  std::map<std::pair<int, int>, int>& feature_of = t.feature_of;
  for (size_t k = 0; k < in.features.size(); ++k) {
    const auto& e = in.features[k];
    if (vh[e[0]] == vh[e[1]] || !usable[k]) continue;
    cdt.insert_constraint(vh[e[0]], vh[e[1]]);
    feature_of[key(vh[e[0]]->info().value, vh[e[1]]->info().value)] = in.feature_tag[k];
  }
  if (cdt.dimension() < 2) return false;  // a sheet with no area: its points all on one line
  markDomain(cdt, boundary);
  return true;
}

}  // namespace

SheetMeshOutput meshSheet(const SheetMeshInput& in) {
  SF_EXPECTS(in.boundary_tag.size() == in.boundary.size() && in.boundary_inside.size() == in.boundary.size());
  SF_EXPECTS(in.feature_tag.size() == in.features.size());
  SheetMeshOutput out;
  const size_t limit = vertexLimit(in);
  std::unique_ptr<Triangulation> t;
  auto refineWith = [&](double shape_bound) {  // from scratch each time
    t = std::make_unique<Triangulation>();
    try {  // CGAL's assertions stay on in this file: one failing while inserting the input ends here too
      if (!triangulate(in, *t)) return Refinement::NoArea;
    } catch (const CGAL::Failure_exception&) {
      return Refinement::Failed;
    }
    return in.split_constraints ? refine<SplittingMesher>(t->cdt, in.target_edge_mm, shape_bound, limit)
                                : refine<FixedEdgeMesher>(t->cdt, in.target_edge_mm, shape_bound, limit);
  };
  // Where the shape criterion cascades, the mesh is made again with the relaxed bound: thin
  // triangles near the crowded lines (the report counts them), but a mesh.
  if (refineWith(kQualityShapeBound) != Refinement::Done) {
    out.shape_relaxed = true;
    if (const Refinement r = refineWith(kRelaxedShapeBound); r != Refinement::Done) {
      out.refinement_stopped = true;
      out.mesher_failed = r == Refinement::Failed;
      out.no_area = r == Refinement::NoArea;
      return out;
    }
  }
  CDT& cdt = t->cdt;
  const auto& vh = t->vh;
  const auto& usable = t->usable;
  const auto& feature_of = t->feature_of;
  out.dropped_feature_tags = t->dropped;
  out.points = in.points;
  for (auto v : cdt.finite_vertex_handles()) {
    if (v->info().value >= 0) continue;
    v->info().value = static_cast<int>(out.points.size());
    out.points.emplace_back(v->point().x(), v->point().y());
    if (in.split_constraints && cdt.are_there_incident_constraints(v)) addSplit(in, v->point(), out.splits);
  }
  for (auto f : cdt.finite_face_handles()) {
    if (!f->is_in_domain()) continue;
    out.triangles.push_back({f->vertex(0)->info().value, f->vertex(1)->info().value, f->vertex(2)->info().value});
  }
  // Feature edges: the input segments, and the pieces of those split by another constraint (two
  // features crossing, a feature along a kept hull line), found through a grid of the features.
  const double cell = std::max(1e-6, in.target_edge_mm);
  auto cellOf = [&](double x) { return static_cast<long>(std::floor(x / cell)); };
  std::map<std::pair<long, long>, std::vector<int>> grid;
  for (size_t k = 0; k < in.features.size(); ++k) {
    if (!usable[k]) continue;
    const Eigen::Vector2d a = in.points[in.features[k][0]], b = in.points[in.features[k][1]];
    for (long x = cellOf(std::min(a.x(), b.x())); x <= cellOf(std::max(a.x(), b.x())); ++x)
      for (long y = cellOf(std::min(a.y(), b.y())); y <= cellOf(std::max(a.y(), b.y())); ++y) grid[{x, y}].push_back(static_cast<int>(k));
  }
  for (auto e : cdt.finite_edges()) {
    if (!cdt.is_constrained(e)) continue;
    const auto va = e.first->vertex(CDT::cw(e.second)), vb = e.first->vertex(CDT::ccw(e.second));
    const int a = va->info().value, b = vb->info().value;
    if (auto it = feature_of.find(key(a, b)); it != feature_of.end()) {
      out.feature_edges.push_back({a, b, it->second});
      continue;
    }
    const K::Point_2 mid = CGAL::midpoint(va->point(), vb->point());
    auto cellIt = grid.find({cellOf(mid.x()), cellOf(mid.y())});
    if (cellIt == grid.end()) continue;
    for (int k : cellIt->second) {
      const K::Segment_2 s(vh[in.features[k][0]]->point(), vh[in.features[k][1]]->point());
      const double tol = 1e-9 * (1 + std::sqrt(s.squared_length()));
      if (std::sqrt(CGAL::squared_distance(s, va->point())) <= tol && std::sqrt(CGAL::squared_distance(s, vb->point())) <= tol) {
        out.feature_edges.push_back({a, b, in.feature_tag[k]});
        break;
      }
    }
  }
  return out;
}

}  // namespace sf

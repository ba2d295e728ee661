#include "silhouette/silhouette_matching.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "diagnostics/expects.h"
#include "sketch/outline.h"
#include "sketch/view_frame.h"

namespace sf {

FixedCoordinates featureCoordinates(const std::vector<VertexConstraint>& constraints) {
  FixedCoordinates fixed(constraints.size());
  for (size_t v = 0; v < constraints.size(); ++v) {
    const VertexConstraint& c = constraints[v];
    if (c.kind == VertexConstraint::Kind::Fixed) {
      for (int k = 0; k < 3; ++k) fixed.fix(static_cast<int>(v), k, c.target[k]);
    } else if (c.kind == VertexConstraint::Kind::SlideAlongDepth) {
      const ViewFrame f = ViewFrame::of(c.view);
      fixed.fix(static_cast<int>(v), f.u_axis, c.target[f.u_axis]);
      fixed.fix(static_cast<int>(v), f.v_axis, c.target[f.v_axis]);
    }
  }
  return fixed;
}

void fixGauge(FixedCoordinates& fixed, const TriMesh& current) {
  SF_EXPECTS(fixed.fixed.size() == current.n_vertices());
  // Per piece of the system (vertices joined by the triangles the solver uses): a piece with no
  // held coordinate, e.g. an island of the hull or one hanging on slivers, would be singular.
  std::vector<int> parent(current.n_vertices());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[static_cast<size_t>(v)] != v) v = parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
    return v;
  };
  for (auto f : current.faces()) {
    std::array<int, 3> v{};
    std::array<Eigen::Vector3d, 3> p;
    int k = 0;
    for (auto w : current.fv_range(f)) v[static_cast<size_t>(k)] = w.idx(), p[static_cast<size_t>(k++)] = toEigen(current.point(w));
    if (!usableTriangle(p[0], p[1], p[2])) continue;
    parent[static_cast<size_t>(find(v[0]))] = find(v[1]);
    parent[static_cast<size_t>(find(v[1]))] = find(v[2]);
  }
  std::map<int, std::array<bool, 3>> held;  // per piece: is each coordinate held somewhere
  for (auto v : current.vertices()) {
    auto& h = held[find(v.idx())];
    for (int k = 0; k < 3; ++k) h[static_cast<size_t>(k)] = h[static_cast<size_t>(k)] || fixed.fixed[static_cast<size_t>(v.idx())][static_cast<size_t>(k)];
  }
  for (auto v : current.vertices()) {
    auto& h = held[find(v.idx())];
    for (int k = 0; k < 3; ++k)
      if (!h[static_cast<size_t>(k)]) fixed.fix(v.idx(), k, current.point(v)[k]), h[static_cast<size_t>(k)] = true;
  }
}

void holdSilhouetteEdges(const std::vector<StrokeSelection>& selection, const TriMesh& H, FixedCoordinates& fixed,
                         const FixedCoordinates& features) {
  SF_EXPECTS(fixed.fixed.size() == H.n_vertices() && features.fixed.size() == H.n_vertices());
  for (const StrokeSelection& s : selection) {
    const ViewFrame f = ViewFrame::of(s.stroke.view);
    for (const SilhouetteEdge& e : s.edges)
      for (int v : {e.a, e.b}) {
        const auto& p = H.point(TriMesh::VertexHandle(v));
        for (int axis : {f.u_axis, f.v_axis})
          if (!features.fixed[static_cast<size_t>(v)][static_cast<size_t>(axis)]) fixed.fix(v, axis, p[axis]);
      }
  }
}

std::optional<std::vector<Eigen::Vector3d>> matchSilhouettes(As2DAsPossibleSolver& solver, const TriMesh& M,
                                                             const TriMesh& H, const std::vector<StrokeSelection>& selection,
                                                             const std::vector<VertexConstraint>& constraints, Diagnostics& diag) {
  SF_EXPECTS(M.n_vertices() == H.n_vertices() && M.n_faces() == H.n_faces() && constraints.size() == M.n_vertices());
  const FixedCoordinates features = featureCoordinates(constraints);
  FixedCoordinates fixed = features;
  holdSilhouetteEdges(selection, H, fixed, features);
  fixGauge(fixed, M);
  return solver.solve(M, std::vector<Eigen::Matrix3d>(M.n_faces(), Eigen::Matrix3d::Identity()), fixed, diag);
}

namespace {

// How much farther than the nearest outline point a vertex may slide to keep a pulled coordinate.
constexpr double kSlideReach = 3;

// A triangle under this share of the mesh's median area is a sliver (mm² per mm²).
constexpr double kSliverShare = 1e-3;

double medianArea(const TriMesh& M) {
  std::vector<double> area;
  area.reserve(M.n_faces());
  for (auto f : M.faces()) area.push_back(M.calc_face_area(f));
  if (area.empty()) return 0;
  std::nth_element(area.begin(), area.begin() + static_cast<std::ptrdiff_t>(area.size() / 2), area.end());
  return area[area.size() / 2];
}

// The outline point with the same canvas coordinate `c` as q, nearest to q along the other one.
std::optional<Eigen::Vector2d> alongAxisOnto(const std::vector<Outline>& outlines, const Eigen::Vector2d& q, int c) {
  std::optional<Eigen::Vector2d> best;
  for (const Outline& o : outlines)
    for (int k = 0; k < o.size(); ++k) {
      const Eigen::Vector2d a = o.point(k), b = o.next(k);
      if ((a[c] - q[c]) * (b[c] - q[c]) > 0 || a[c] == b[c]) continue;
      const Eigen::Vector2d x = a + (b - a) * ((q[c] - a[c]) / (b[c] - a[c]));
      if (!best || (x - q).norm() < (*best - q).norm()) best = x;
    }
  return best;
}

// The nearer of the two along-axis outline points.
std::optional<Eigen::Vector2d> nearestAlongAnAxis(const std::vector<Outline>& outlines, const Eigen::Vector2d& q) {
  std::optional<Eigen::Vector2d> best;
  for (int c : {0, 1})
    if (auto onto = alongAxisOnto(outlines, q, c); onto && (!best || (*onto - q).norm() < (*best - q).norm())) best = onto;
  return best;
}

// A vertex pulled with the mesh around it: by `move`, or (toward_hull) to its hull position.
struct Carrier {
  int vertex;
  Eigen::Vector3d move;
  bool toward_hull;
};

// Spreads each carrier's move over the vertices around it, so that it is not a point handle: a
// vertex at distance d from the carrier (through the mesh) moves by (1 - d/r) times the move m,
// with r = 2|m|. That map's Jacobian I + m (grad of the weight)^T has determinant at least 1/2,
// so no triangle of the carried disk turns over. Toward the hull, each vertex of the disk moves
// that share of the way to its own hull position H instead: the disk blends from the hull's
// triangles, which fit the s-edges held at their hull positions, into the current ones.
// Coordinates a feature or an s-edge holds, and vertices pulled themselves, keep theirs; a
// vertex in two disks takes the larger move. Holds the carried coordinates in `round` and
// returns, per vertex, the carrier it moved with (or -1).
std::vector<int> carryAlong(const TriMesh& M, const TriMesh& H, const std::vector<Carrier>& carriers, const FixedCoordinates& hard,
                            const std::vector<char>& pulled, FixedCoordinates& round) {
  std::vector<int> by(M.n_vertices(), -1);
  std::vector<double> weight(M.n_vertices(), 0);
  std::vector<Eigen::Vector3d> move(M.n_vertices(), Eigen::Vector3d::Zero());
  for (const Carrier& c : carriers) {
    const double r = 2 * c.move.norm();
    const Eigen::Vector3d pc = toEigen(M.point(TriMesh::VertexHandle(c.vertex)));
    // Dijkstra would be exact; a breadth-first walk with straight-line distances is the same
    // disk wherever the surface does not fold back within 2|m|.
    std::vector<int> stack{c.vertex};
    std::set<int> seen{c.vertex};
    while (!stack.empty()) {
      const auto v = TriMesh::VertexHandle(stack.back());
      stack.pop_back();
      for (auto w : M.vv_range(v)) {
        if (!seen.insert(w.idx()).second) continue;
        const Eigen::Vector3d pw = toEigen(M.point(w));
        const double d = (pw - pc).norm();
        if (d >= r) continue;
        stack.push_back(w.idx());
        const double t = 1 - d / r;
        const Eigen::Vector3d m = c.toward_hull ? Eigen::Vector3d(t * (toEigen(H.point(w)) - pw)) : Eigen::Vector3d(t * c.move);
        if (pulled[static_cast<size_t>(w.idx())] || m.norm() <= weight[static_cast<size_t>(w.idx())]) continue;
        weight[static_cast<size_t>(w.idx())] = m.norm();
        move[static_cast<size_t>(w.idx())] = m;
        by[static_cast<size_t>(w.idx())] = c.vertex;
      }
    }
  }
  for (auto v : M.vertices()) {
    if (by[static_cast<size_t>(v.idx())] < 0) continue;
    for (int axis = 0; axis < 3; ++axis)
      if (move[static_cast<size_t>(v.idx())][axis] != 0 && !hard.fixed[static_cast<size_t>(v.idx())][static_cast<size_t>(axis)])
        round.fix(v.idx(), axis, M.point(v)[axis] + move[static_cast<size_t>(v.idx())][axis]);
  }
  return by;
}

}  // namespace

int pullBackProtrusions(As2DAsPossibleSolver& solver, TriMesh& M, const TriMesh& H, const Sketch& sketch,
                        const std::vector<StrokeSelection>& selection, const std::vector<VertexConstraint>& constraints,
                        double tolerance_mm, int rounds) {
  SF_EXPECTS(M.n_vertices() == H.n_vertices() && M.n_faces() == H.n_faces() && constraints.size() == M.n_vertices());
  const FixedCoordinates features = featureCoordinates(constraints);
  FixedCoordinates base = features;
  holdSilhouetteEdges(selection, H, base, features);
  FixedCoordinates held = base;
  // How a vertex is pulled: to the nearest outline point; along one canvas axis (it collapsed a
  // triangle when pulled to the nearest point: near an outline corner the nearest point is the
  // corner itself for all its neighbours, an along-axis pull keeps them apart); not at all (that
  // collapsed one too) until a round without collapse has moved the others. A vertex still
  // outside after that is stuck: the others moving did not bring it in. It is pulled to the
  // nearest point carrying the mesh around it along (a single held vertex is a point handle, and
  // the solver bends the triangles next to it most, so a fan of small ones turns over however
  // the vertex is pulled); then to its hull position, inside every outline, with the mesh around
  // it blended toward the hull's (a triangle with an s-edge vertex, held at its hull position,
  // turned over against a vertex pulled onto the outline next to it); then not at all. Only the
  // stuck move the mesh around them: where leaving a vertex free lets the others bring it in,
  // that disturbs the surface least (a drawn tote carried along unfolded with 302 triangles
  // turned).
  enum Pull : char { Nearest, AlongAxis, Carried, TowardHull, Left };
  std::vector<char> pull(M.n_vertices(), Nearest), stuck(M.n_vertices(), 0);
  struct ViewOutlines {
    ViewFrame frame;
    std::vector<Outline> outlines;
  };
  std::vector<ViewOutlines> views;
  for (View view : kAllViews)
    if (auto outlines = silhouetteOutlines(sketch, view); !outlines.empty()) views.push_back({ViewFrame::of(view), std::move(outlines)});
  // Where vertex v, now at p, is to be held: projected onto each view's silhouettes in turn, in
  // the coordinates the features and s-edges leave free, until it is inside them all. A coordinate
  // an earlier view or round pulled is kept where it can be (the vertex slides along it, as it
  // does along a held one), but not at any price: above a flat front top and beside the side
  // view's rounded one, sliding at the front's height would send a whole row of vertices to the
  // side view's apex, so the vertex goes to the nearest point and the shared height moves.
  auto projectInside = [&](int v, Eigen::Vector3d p, std::array<bool, 3>& moved) {
    const auto& hard = base.fixed[static_cast<size_t>(v)];
    const auto& earlier = held.fixed[static_cast<size_t>(v)];
    for (int pass = 0; pass < 3; ++pass) {
      bool outside = false;
      for (const ViewOutlines& w : views) {
        const Eigen::Vector2d q = w.frame.toCanvas(p);
        if (insideOutlines(w.outlines, q)) continue;
        const PolylinePoint on = nearestOnOutlines(w.outlines, q).at;
        if (on.distance <= tolerance_mm) continue;
        const bool hu = hard[static_cast<size_t>(w.frame.u_axis)], hv = hard[static_cast<size_t>(w.frame.v_axis)];
        if (hu && hv) continue;
        const char how = pull[static_cast<size_t>(v)];
        auto pulledAlready = [&](int axis) { return earlier[static_cast<size_t>(axis)] || moved[static_cast<size_t>(axis)]; };
        const bool pu = pulledAlready(w.frame.u_axis), pv = pulledAlready(w.frame.v_axis);
        std::optional<Eigen::Vector2d> target;
        if (hu != hv) {
          target = alongAxisOnto(w.outlines, q, hu ? 0 : 1);  // one coordinate is held: slide along the other
        } else {
          // One coordinate pulled already: slide along the other if that is not far (after a
          // collapse, at any distance).
          if (pu != pv)
            if (auto onto = alongAxisOnto(w.outlines, q, pu ? 0 : 1); onto && (how == AlongAxis || (*onto - q).norm() <= kSlideReach * on.distance))
              target = onto;
          if (!target) target = how == AlongAxis ? nearestAlongAnAxis(w.outlines, q) : on.point;
        }
        if (!target) continue;
        outside = true;
        for (int k = 0; k < 2; ++k) {
          const int axis = k == 0 ? w.frame.u_axis : w.frame.v_axis;
          if (!hard[static_cast<size_t>(axis)]) p[axis] = (*target)[k], moved[static_cast<size_t>(axis)] = true;
        }
      }
      if (!outside) break;
    }
    return p;
  };
  const double sliver_doubled = 2 * kSliverShare * medianArea(M);
  int done = 0;
  for (; done < rounds; ++done) {
    bool outside_any = false;
    FixedCoordinates round = held;
    std::vector<int> pulled;
    std::vector<char> pulled_now(M.n_vertices(), 0);
    std::vector<Carrier> carriers;
    for (auto v : M.vertices()) {
      const char how = pull[static_cast<size_t>(v.idx())];
      if (how == Left) continue;
      std::array<bool, 3> moved{false, false, false};
      const Eigen::Vector3d p = toEigen(M.point(v));
      Eigen::Vector3d target = projectInside(v.idx(), p, moved);
      if (!moved[0] && !moved[1] && !moved[2]) continue;
      outside_any = true;
      if (how == TowardHull)
        for (int axis = 0; axis < 3; ++axis)
          if (!base.fixed[static_cast<size_t>(v.idx())][static_cast<size_t>(axis)])
            target[axis] = H.point(v)[axis], moved[static_cast<size_t>(axis)] = true;
      for (int axis = 0; axis < 3; ++axis)
        if (moved[static_cast<size_t>(axis)]) round.fix(v.idx(), axis, target[axis]);
      pulled.push_back(v.idx());
      pulled_now[static_cast<size_t>(v.idx())] = 1;
      if (how == Carried || how == TowardHull) carriers.push_back({v.idx(), target - p, how == TowardHull});
    }
    if (!outside_any) break;
    const std::vector<int> carried_by = carryAlong(M, H, carriers, base, pulled_now, round);
    FixedCoordinates fixed = round;
    fixGauge(fixed, M);
    Diagnostics unsolved;  // a round that cannot be solved ends the pulling; the rounds before it stand
    const auto out = solver.solve(M, std::vector<Eigen::Matrix3d>(M.n_faces(), Eigen::Matrix3d::Identity()), fixed, unsolved);
    if (!out) break;
    // A triangle whose area collapses (to under a hundredth) or whose normal turns over moves
    // the vertices this round pulled to the next way of pulling, and the round is tried again.
    // (At a tenth the boot's rim gave up on vertices 0.7 mm outside whose triangles only shrank.)
    // A sliver (under kSliverShare of the median area) does not count: it turns over at a
    // hundredth of a millimetre, and on a traced bag a thousand of them used every round up,
    // leaving thousands of vertices outside.
    // A vertex carried along answers for the vertex that carried it.
    std::vector<char> demote(M.n_vertices(), 0);
    bool collapsed = false;
    for (auto face : M.faces()) {
      Eigen::Vector3d p[3], q[3];
      int k = 0;
      for (auto v : M.fv_range(face)) p[k] = toEigen(M.point(v)), q[k++] = (*out)[v.idx()];
      const Eigen::Vector3d n0 = (p[1] - p[0]).cross(p[2] - p[0]), n1 = (q[1] - q[0]).cross(q[2] - q[0]);
      if (n1.dot(n0) > 0.01 * n0.squaredNorm() || n0.norm() < sliver_doubled) continue;
      for (auto v : M.fv_range(face)) {
        if (pulled_now[static_cast<size_t>(v.idx())]) demote[static_cast<size_t>(v.idx())] = 1, collapsed = true;
        if (const int by = carried_by[static_cast<size_t>(v.idx())]; by >= 0) demote[static_cast<size_t>(by)] = 1, collapsed = true;
      }
    }
    if (collapsed) {
      for (size_t v = 0; v < demote.size(); ++v)
        if (demote[v]) pull[v] = pull[v] == AlongAxis ? Left : static_cast<char>(pull[v] + 1);
      continue;
    }
    // The others moved: every vertex may be pulled again, the nearest way unless it is stuck.
    for (size_t v = 0; v < pull.size(); ++v) {
      stuck[v] = stuck[v] || pull[v] == Left;
      pull[v] = stuck[v] ? Carried : Nearest;
    }
    held = round;
    for (auto v : M.vertices()) M.set_point(v, {(*out)[v.idx()].x(), (*out)[v.idx()].y(), (*out)[v.idx()].z()});
  }
  M.update_normals();
  return done;
}

}  // namespace sf

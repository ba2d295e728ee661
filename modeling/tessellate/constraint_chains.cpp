// The chains of shared points the sheets are meshed on (tessellation_steps.h).
#include "tessellate/tessellation_steps.h"

#include "sketch/view_frame.h"

#include <algorithm>
#include <cmath>

namespace sf::tessellate {

int SharedPoints::add(const Eigen::Vector3d& p) {
  position.push_back(p);
  return static_cast<int>(position.size()) - 1;
}

int SharedPoints::edgePoint(int edge, double t, const Eigen::Vector3d& p) {
  auto& list = on_edge[edge];
  for (const auto& [tt, id] : list)
    if (std::abs(tt - t) <= 1e-12) return id;
  const int id = add(p);
  list.push_back({t, id});
  return id;
}

void SharedPoints::noteFeature(int id, int curve, const Eigen::Vector3d& target) {
  auto& pf = features[id];
  if (std::find(pf.curves.begin(), pf.curves.end(), curve) == pf.curves.end()) pf.curves.push_back(curve);
  pf.target = target;
}

Eigen::Vector3d SharedPoints::targetOf(int id) const {
  auto it = features.find(id);
  return it == features.end() ? position[static_cast<size_t>(id)] : it->second.target;
}

bool onSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double t = std::clamp((p - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * (b - a) - p).norm() <= kOnLine_mm;
}

namespace {

int pieces(double length, double h) { return std::max(1, static_cast<int>(std::ceil(length / h - 1e-9))); }

// The hull edge a feature segment runs along (both its ends on it), or -1. Points put on such a
// segment are points of that edge, shared with the edge's boundary chain when it has one (a
// seam drawn along an inside line), so the mesher never sees two points at one place.
int hullEdgeAlong(const TriMesh& m, const FeaturePoint& a, const FeaturePoint& b) {
  auto edgesOf = [&](const FeaturePoint& p) {
    std::vector<int> edges;
    if (p.hull_edge >= 0) edges.push_back(p.hull_edge);
    if (p.hull_vertex >= 0)
      for (auto e : m.ve_range(TriMesh::VertexHandle(p.hull_vertex))) edges.push_back(e.idx());
    return edges;
  };
  const auto ea = edgesOf(a), eb = edgesOf(b);
  for (int e : ea)
    if (std::find(eb.begin(), eb.end(), e) != eb.end()) return e;
  return -1;
}

double edgeParameter(const TriMesh& m, int edge, const Eigen::Vector3d& p) {
  const auto h = m.halfedge_handle(TriMesh::EdgeHandle(edge), 0);
  const Eigen::Vector3d p0 = toEigen(m.point(m.from_vertex_handle(h))), p1 = toEigen(m.point(m.to_vertex_handle(h)));
  return (p - p0).dot(p1 - p0) / (p1 - p0).squaredNorm();
}

// The hull edges that have chains (sheet boundaries and inside lines), to find the one a point
// lies on (onSegment).
class ChainLines {
 public:
  explicit ChainLines(const HullInput& in) : m_(in.hull.mesh) {
    for (auto e : m_.edges())
      if (in.sheets.sheet_boundary[e.idx()] || in.sheets.inside_line[e.idx()]) edges_.push_back(e.idx());
  }
  // A chain edge p lies on (its ends included), or -1.
  int holding(const Eigen::Vector3d& p) const {
    for (int e : edges_) {
      const auto [a, b] = ends(e);
      if (onSegment(p, a, b)) return e;
    }
    return -1;
  }
  // Whether the segment a-b runs along chain edges: its ends and its middle each on one, the
  // middle's parallel to it.
  bool along(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    if ((b - a).norm() <= kOnLine_mm || holding(a) < 0 || holding(b) < 0) return false;
    const int e = holding(0.5 * (a + b));
    if (e < 0) return false;
    const auto [p, q] = ends(e);
    return (q - p).normalized().cross((b - a).normalized()).norm() <= 1e-9;
  }
  // The global point for p on chain edge e: its end vertex, or a point of the edge.
  int pointOn(int e, const Eigen::Vector3d& p, SharedPoints& points) const {
    const auto h = m_.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const auto [a, b] = ends(e);
    if ((p - a).norm() <= kOnLine_mm) return m_.from_vertex_handle(h).idx();
    if ((p - b).norm() <= kOnLine_mm) return m_.to_vertex_handle(h).idx();
    return points.edgePoint(e, edgeParameter(m_, e, p), p);
  }

 private:
  std::pair<Eigen::Vector3d, Eigen::Vector3d> ends(int e) const {
    const auto h = m_.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    return {toEigen(m_.point(m_.from_vertex_handle(h))), toEigen(m_.point(m_.to_vertex_handle(h)))};
  }
  const TriMesh& m_;
  std::vector<int> edges_;
};

// Feature points become global points (hull vertices and edge points shared, also where the
// layer found a point on a chain edge by its ray), and feature segments are split to the target
// length.
void registerFeatures(const HullInput& in, SharedPoints& points, Chains& chains) {
  const TriMesh& m = in.hull.mesh;
  const ChainLines lines(in);
  chains.feature.resize(in.features.size());
  for (size_t c = 0; c < in.features.size(); ++c) {
    const FeatureCurve& fc = in.features[c];
    std::vector<int> ids;
    for (const FeaturePoint& p : fc.points) {
      int id;
      if (p.hull_vertex >= 0) id = p.hull_vertex;
      else if (p.hull_edge >= 0) id = points.edgePoint(p.hull_edge, p.edge_t, p.position);
      else if (const int e = lines.holding(p.position); e >= 0) id = lines.pointOn(e, p.position, points);
      else id = points.add(p.position);
      ids.push_back(id);
      points.noteFeature(id, static_cast<int>(c), p.target);
    }
    // Split each segment; remember, per piece, the face of its segment and whether it runs along
    // chain edges.
    auto& chain = chains.feature[c];
    chain.ids.push_back(ids[0]);
    for (size_t k = 0; k + 1 < ids.size(); ++k) {
      const auto &a = fc.points[k], &b = fc.points[k + 1];
      const int n = pieces((b.position - a.position).norm(), in.h);
      // Where it runs along chain edges, every point it is split at lies on one.
      std::vector<int> holder(static_cast<size_t>(n), -1);
      bool on_lines = lines.along(a.position, b.position);
      for (int j = 1; j < n && on_lines; ++j) {
        holder[static_cast<size_t>(j)] = lines.holding(a.position + (static_cast<double>(j) / n) * (b.position - a.position));
        on_lines = holder[static_cast<size_t>(j)] >= 0;
      }
      const int along = on_lines ? -1 : hullEdgeAlong(m, a, b);
      for (int j = 1; j <= n; ++j) {
        const double t = static_cast<double>(j) / n;
        const Eigen::Vector3d p = a.position + t * (b.position - a.position);
        int id = ids[k + 1];
        if (j < n)
          id = on_lines    ? lines.pointOn(holder[static_cast<size_t>(j)], p, points)
               : along >= 0 ? points.edgePoint(along, edgeParameter(m, along, p), p)
                            : points.add(p);
        if (j < n) points.noteFeature(id, static_cast<int>(c), a.target + t * (b.target - a.target));
        chain.ids.push_back(id);
        chain.face.push_back(fc.segment_face[k]);
        chain.along.push_back(on_lines ? 1 : 0);
      }
    }
  }
}

void insertFeatureSplits(Chains& chains, SharedPoints& points) {
  for (size_t c = 0; c < chains.feature.size(); ++c) {
    Chains::Feature& chain = chains.feature[c];
    Chains::Feature out;
    out.ids.push_back(chain.ids[0]);
    for (size_t k = 0; k + 1 < chain.ids.size(); ++k) {
      auto fr = chains.feature_splits[{static_cast<int>(c), static_cast<int>(k)}];
      std::sort(fr.begin(), fr.end());
      const int a = chain.ids[k], b = chain.ids[k + 1];
      const Eigen::Vector3d ta = points.targetOf(a), tb = points.targetOf(b);
      double last = 0;
      for (const auto& [f, given] : fr) {
        if (f - last <= 1e-9 || f >= 1 - 1e-9) continue;
        const int id = given >= 0 ? given : points.add(points.position[static_cast<size_t>(a)] + f * (points.position[static_cast<size_t>(b)] - points.position[static_cast<size_t>(a)]));
        points.noteFeature(id, static_cast<int>(c), ta + f * (tb - ta));
        out.ids.push_back(id);
        out.face.push_back(chain.face[k]);
        out.along.push_back(chain.along[k]);
        last = f;
      }
      out.ids.push_back(b);
      out.face.push_back(chain.face[k]);
      out.along.push_back(chain.along[k]);
    }
    chain = std::move(out);
  }
  chains.feature_splits.clear();
}

// Where two feature curves cross on a sheet, both get the crossing point: the sheet mesher is
// never handed intersecting constraints (CGAL's mesher is fragile with constructed crossings).
void splitAtCrossings(const HullInput& in, SharedPoints& points, Chains& chains) {
  struct Piece {
    int curve, k;
    Eigen::Vector2d a, b;
  };
  std::map<int, std::vector<Piece>> by_sheet;
  for (size_t c = 0; c < chains.feature.size(); ++c) {
    const Chains::Feature& chain = chains.feature[c];
    for (size_t k = 0; k + 1 < chain.ids.size(); ++k) {
      if (chain.along[k]) continue;  // in the chains already, meshed by no sheet
      const int face = chain.face[k];
      const int sheet_index = in.sheets.sheet_of_face[static_cast<size_t>(face)];
      const Sheet& sheet = in.sheets.sheets[static_cast<size_t>(sheet_index)];
      const StrokeChart chart(in.sketch, sheet.view, sheet.stroke);
      const int seg = in.hull.hullSource(TriMesh::FaceHandle(face)).segments[0].segment;
      by_sheet[sheet_index].push_back({static_cast<int>(c), static_cast<int>(k), chart.toChart(points.position[static_cast<size_t>(chain.ids[k])], seg),
                                       chart.toChart(points.position[static_cast<size_t>(chain.ids[k + 1])], seg)});
    }
  }
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  for (auto& [sheet, on_sheet] : by_sheet)
    for (size_t i = 0; i < on_sheet.size(); ++i)
      for (size_t j = i + 1; j < on_sheet.size(); ++j) {
        const Piece &p = on_sheet[i], &q = on_sheet[j];
        if (p.curve == q.curve && std::abs(p.k - q.k) <= 1) continue;
        const Eigen::Vector2d r = p.b - p.a, s = q.b - q.a;
        const double den = cross(r, s);
        if (std::abs(den) <= 1e-12 * r.norm() * s.norm()) continue;
        const double t = cross(q.a - p.a, s) / den, u = cross(q.a - p.a, r) / den;
        if (t <= 1e-9 || t >= 1 - 1e-9 || u <= 1e-9 || u >= 1 - 1e-9) continue;
        const auto& pc = chains.feature[static_cast<size_t>(p.curve)];
        const Eigen::Vector3d pa = points.position[static_cast<size_t>(pc.ids[static_cast<size_t>(p.k)])];
        const Eigen::Vector3d pb = points.position[static_cast<size_t>(pc.ids[static_cast<size_t>(p.k + 1)])];
        const int id = points.add(pa + t * (pb - pa));
        chains.feature_splits[{p.curve, p.k}].push_back({t, id});
        chains.feature_splits[{q.curve, q.k}].push_back({u, id});
      }
  if (!chains.feature_splits.empty()) insertFeatureSplits(chains, points);
}

// Every sheet-boundary hull edge becomes a chain of points at most h apart, the feature points
// on it included; both sheets along the edge use this one chain.
void splitSheetBoundaries(const HullInput& in, SharedPoints& points, Chains& chains) {
  const TriMesh& m = in.hull.mesh;
  for (auto e : m.edges()) {
    if (!in.sheets.sheet_boundary[e.idx()] && !in.sheets.inside_line[e.idx()]) continue;
    const auto h = m.halfedge_handle(e, 0);
    const int a = m.from_vertex_handle(h).idx(), b = m.to_vertex_handle(h).idx();
    std::vector<std::pair<double, int>> stops{{0.0, a}};
    auto extra = points.on_edge[e.idx()];
    std::sort(extra.begin(), extra.end());
    stops.insert(stops.end(), extra.begin(), extra.end());
    stops.push_back({1.0, b});
    const Eigen::Vector3d pa = points.position[static_cast<size_t>(a)], pb = points.position[static_cast<size_t>(b)];
    std::vector<std::pair<double, int>> chain{stops[0]};
    for (size_t k = 0; k + 1 < stops.size(); ++k) {
      const double t0 = stops[k].first, t1 = stops[k + 1].first;
      const int n = pieces((t1 - t0) * (pb - pa).norm(), in.h);
      for (int j = 1; j < n; ++j) {
        const double t = t0 + (t1 - t0) * j / n;
        chain.push_back({t, points.add(pa + t * (pb - pa))});
      }
      chain.push_back(stops[k + 1]);
    }
    chains.boundary[e.idx()] = chain;
  }
}

}  // namespace

Chains layChains(const HullInput& in, SharedPoints& points) {
  Chains chains;
  for (auto v : in.hull.mesh.vertices()) points.add(toEigen(in.hull.mesh.point(v)));
  registerFeatures(in, points, chains);
  splitAtCrossings(in, points, chains);
  splitSheetBoundaries(in, points, chains);
  return chains;
}

void insertSplits(Chains& chains, SharedPoints& points) {
  for (auto& [e, fractions] : chains.boundary_splits) {
    auto& chain = chains.boundary.at(e);
    const Eigen::Vector3d pa = points.position[static_cast<size_t>(chain.front().second)];
    const Eigen::Vector3d pb = points.position[static_cast<size_t>(chain.back().second)];
    for (double t : fractions) {
      const bool present = std::any_of(chain.begin(), chain.end(), [&](const auto& c) { return std::abs(c.first - t) <= 1e-9; });
      if (!present) chain.push_back({t, points.add(pa + t * (pb - pa))});
    }
    std::sort(chain.begin(), chain.end());
  }
  chains.boundary_splits.clear();
  insertFeatureSplits(chains, points);
}

}  // namespace sf::tessellate

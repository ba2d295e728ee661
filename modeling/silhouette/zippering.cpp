#include "silhouette/zippering.h"

#include "sketch/outline.h"
#include "sketch/view_frame.h"
#include "tessellate/hull_sheets.h"

#include <algorithm>
#include <set>

namespace sf {
namespace {

// The stroke segments a canvas point lies on (within tol), each with the point's arclength.
std::vector<std::pair<int, double>> onSegments(const Stroke& s, const StrokeChart& chart, const Eigen::Vector2d& q, double tol) {
  std::vector<std::pair<int, double>> out;
  for (int k = 0; k < s.segmentCount(); ++k) {
    const Eigen::Vector2d a = s.segmentStart(k), b = s.segmentEnd(k);
    const double len2 = (b - a).squaredNorm();
    if (len2 == 0) continue;
    const double t = std::clamp((q - a).dot(b - a) / len2, 0.0, 1.0);
    if ((a + t * (b - a) - q).norm() <= tol) out.push_back({k, chart.segmentStartArclength(k) + t * std::sqrt(len2)});
  }
  return out;
}

}  // namespace

SilhouetteCandidates::SilhouetteCandidates(const Sketch& sketch, const TriMesh& H) : edge_count_(H.n_edges()) {
  double scale = 1;
  for (auto v : H.vertices()) scale = std::max(scale, toEigen(H.point(v)).cwiseAbs().maxCoeff());
  const double on_tol = 1e-9 * scale;
  for (View view : kAllViews) {
    const ViewFrame frame = ViewFrame::of(view);
    const auto& strokes = sketch.view(view).strokes;
    for (int si = 0; si < static_cast<int>(strokes.size()); ++si) {
      const Stroke& stroke = strokes[si];
      if (stroke.type != StrokeType::Silhouette) continue;
      const StrokeChart chart(sketch, view, si);  // the chart the sheets were meshed in
      PerStroke per{{view, si}, chart.length(), Outline::fromStroke(stroke).points, {}};
      // Candidates: edges whose ends lie on one segment's wall, so that the edge projects onto
      // the stroke itself (an edge across a corner of the stroke would cut it short).
      std::vector<std::vector<std::pair<int, double>>> on(H.n_vertices());
      for (auto v : H.vertices()) on[v.idx()] = onSegments(stroke, chart, frame.toCanvas(toEigen(H.point(v))), on_tol);
      for (auto e : H.edges()) {
        const auto h = H.halfedge_handle(e, 0);
        const int a = H.from_vertex_handle(h).idx(), b = H.to_vertex_handle(h).idx();
        for (const auto& [ka, sa] : on[static_cast<size_t>(a)])
          for (const auto& [kb, sb] : on[static_cast<size_t>(b)])
            if (ka == kb)
              per.candidates.push_back({std::min(sa, sb), std::max(sa, sb), e.idx(), a, b,
                                        0.5 * (toEigen(H.point(TriMesh::VertexHandle(a))) + toEigen(H.point(TriMesh::VertexHandle(b))))});
      }
      std::sort(per.candidates.begin(), per.candidates.end(), [](const Candidate& x, const Candidate& y) { return x.s0 < y.s0; });
      strokes_.push_back(std::move(per));
    }
  }
}

std::vector<StrokeSelection> SilhouetteCandidates::select(const std::vector<Eigen::Vector3d>& M) const {
  std::vector<StrokeSelection> out;
  for (const PerStroke& per : strokes_) {
    const ViewFrame frame = ViewFrame::of(per.stroke.view);
    const std::vector<Candidate>& cands = per.candidates;
    auto protrusion = [&](const Candidate& c) {
      const Eigen::Vector3d mm = 0.5 * (M[static_cast<size_t>(c.a)] + M[static_cast<size_t>(c.b)]);
      const bool outside = locate(per.outline, frame.toCanvas(mm)) == Side::Outside;
      return (outside ? 1.0 : -1.0) * (mm - c.hull_mid).norm();
    };
    // March along the arclength. Candidates before `first` all end behind the marching line.
    StrokeSelection sel;
    sel.stroke = per.stroke;
    const double L = per.length;
    const double eps = 1e-9 * std::max(1.0, L);
    double p = 0;
    size_t first = 0;
    std::vector<char> taken(edge_count_, 0);
    while (p < L - eps) {
      while (first < cands.size() && cands[first].s1 <= p + eps) ++first;
      int best = -1;
      double best_value = -1e300;
      for (size_t k = first; k < cands.size(); ++k) {
        const Candidate& c = cands[k];
        if (c.s0 > p + eps) break;
        if (c.s1 <= p + eps) continue;  // does not reach past the marching line
        const double value = protrusion(c);
        if (value > best_value) best_value = value, best = static_cast<int>(k);
      }
      if (best < 0) {  // nothing spans p: a gap up to the next candidate
        auto next = std::find_if(cands.begin() + static_cast<std::ptrdiff_t>(first), cands.end(), [&](const Candidate& c) { return c.s0 > p + eps; });
        const double to = next == cands.end() ? L : next->s0;
        sel.uncovered_mm += to - p;
        p = to;
        continue;
      }
      const Candidate& c = cands[static_cast<size_t>(best)];
      if (!taken[static_cast<size_t>(c.edge)]) {
        taken[static_cast<size_t>(c.edge)] = 1;
        sel.edges.push_back({c.a, c.b});
      }
      p = c.s1;
    }
    out.push_back(std::move(sel));
  }
  return out;
}

void addMirrorImages(std::vector<StrokeSelection>& selection, const std::vector<int>& mirror) {
  if (mirror.empty()) return;
  for (StrokeSelection& s : selection) {
    std::set<std::pair<int, int>> have;
    for (const SilhouetteEdge& e : s.edges) have.insert(std::minmax(e.a, e.b));
    const size_t n = s.edges.size();
    for (size_t i = 0; i < n; ++i) {
      const SilhouetteEdge image{mirror[static_cast<size_t>(s.edges[i].a)], mirror[static_cast<size_t>(s.edges[i].b)]};
      if (have.insert(std::minmax(image.a, image.b)).second) s.edges.push_back(image);
    }
  }
}

}  // namespace sf

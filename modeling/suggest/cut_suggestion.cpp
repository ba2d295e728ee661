#include "suggest/cut_suggestion.h"

#include "sketch/freehand.h"
#include "sketch/view_frame.h"
#include "suggest/outline_seam_cuts.h"
#include "tessellate/curve_reconstruction.h"
#include "tessellate/panels.h"
#include "timing/seconds_since.h"
#include "unfold/distortion_hint.h"
#include "unfold/panel_paths.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <set>
#include <tuple>

namespace sf {
namespace {

// How far a pattern is out of tolerance: 1 at the tolerance, 0 for an exact piece.
double excess(const PatternFigures& f) {
  return std::max(std::abs(f.area_error) / kAreaErrorTolerance, f.edge_error_p95 / kEdgeErrorP95Tolerance);
}

// The model's total excess over tolerance, summed over its pieces.
double totalExcess(const UnfoldResult& u) {
  double sum = 0;
  for (const Pattern& p : u.patterns) sum += std::max(0.0, excess(p.figures) - 1);
  return sum;
}

// A view sees surface at a fair angle where its normal points at the viewer by at least this
// (the sine of 14.5 deg out of the view plane).
constexpr double kFairAngle = 0.25;

// The shortest way from `start` to the panel's boundary over its edges (panel vertex ids,
// boundary end first). An edge costs its length, up to four times more where the surface is
// seen edge-on or from behind in the cut's view (not at a fair angle), so the cut stays on
// surface its view sees and its stroke lays back there; any surface seen at a fair angle costs
// the same, so a cut runs straight along a crease. `normal`: per panel vertex.
std::vector<int> pathToBoundary(const PanelMesh& panel, int start, const Eigen::Vector3d& toward_viewer,
                                const std::vector<Eigen::Vector3d>& normal) {
  auto seen = [&](int v) { return std::clamp(normal[static_cast<size_t>(v)].normalized().dot(toward_viewer) / kFairAngle, 0.0, 1.0); };
  std::vector<int> boundary;
  for (const auto& loop : panel.boundary_loops) boundary.insert(boundary.end(), loop.begin(), loop.end());
  const PanelPaths paths = panelShortestPaths(panel, boundary, [&](int v, int w) {
    return (panel.V.row(v) - panel.V.row(w)).norm() * (1 + 3 * (1 - 0.5 * (seen(v) + seen(w))));
  });
  if (!std::isfinite(paths.distance[static_cast<size_t>(start)])) return {};
  std::vector<int> path = pathToSource(paths, start);
  std::reverse(path.begin(), path.end());
  return path;  // boundary end first, `start` last; empty if the boundary cannot be reached
}

// A suggested seam along an outline adds at most this many pieces (a U gusset: the gusset and
// the back cut from the front).
constexpr size_t kMaxPiecesPerOutlineSeam = 2;

// How far a seam stroke is drawn on past the panel's edge, so that the laid seam reaches it.
constexpr double kOvershoot_mm = 3.0;

// The path's projection into `view`, simplified within 1.5 mm (a cut along mesh edges zigzags;
// a pattern maker draws it straight, and the run with it meshes the surface anew anyway).
std::vector<Eigen::Vector2d> projected(const std::vector<Eigen::Vector3d>& path, View view) {
  const ViewFrame f = ViewFrame::of(view);
  std::vector<Eigen::Vector2d> canvas;
  for (const Eigen::Vector3d& p : path) {
    const Eigen::Vector2d q = f.toCanvas(p);
    if (canvas.empty() || (q - canvas.back()).norm() > 1e-3) canvas.push_back(q);
  }
  return canvas.size() < 2 ? canvas : simplifyPolyline(canvas, 1.5);
}

// The stroke that lays the cut back in `view`, its edge end drawn on past the panel's edge.
std::vector<Eigen::Vector2d> strokeOf(const std::vector<Eigen::Vector3d>& path, View view) {
  std::vector<Eigen::Vector2d> out = projected(path, view);
  if (out.size() < 2) return out;
  const Eigen::Vector2d outward = (out[0] - out[1]).normalized();
  out.insert(out.begin(), out[0] + kOvershoot_mm * outward);
  return out;
}

// The two views to draw a cut in, when `view` sees it at a fair angle along less than half its
// path (a box's back corner): the pair of drawn views whose shared axis the cut runs along
// most, since a pair's 3D curve is found along that axis, if it runs along it for at least half
// its length; a pair with `view` in it first, among equals. `normal`: per panel vertex.
std::optional<std::pair<View, View>> pairedViews(const std::vector<int>& panel_path, const std::vector<Eigen::Vector3d>& path,
                                                 const std::vector<Eigen::Vector3d>& normal, View view, const Sketch& sketch) {
  const Eigen::Vector3d toward = ViewFrame::of(view).towardViewer();
  int seen = 0;
  for (int v : panel_path) seen += normal[static_cast<size_t>(v)].normalized().dot(toward) >= kFairAngle ? 1 : 0;
  if (2 * seen >= static_cast<int>(panel_path.size())) return std::nullopt;
  double length = 0;
  for (size_t k = 0; k + 1 < path.size(); ++k) length += (path[k + 1] - path[k]).norm();
  const std::vector<View> views = drawnViews(&sketch);
  auto drawn = [&](View v) { return std::find(views.begin(), views.end(), v) != views.end(); };
  // The two pairs with `view` (it first) before the third: a later pair must run farther.
  std::vector<std::pair<View, View>> pairs;
  for (View other : kAllViews)
    if (other != view) pairs.push_back({view, other});
  pairs.push_back({pairs[0].second, pairs[1].second});
  std::optional<std::pair<View, View>> best;
  double best_run = 0.5 * length;
  for (const auto& [a, b] : pairs) {
    if (!drawn(a) || !drawn(b)) continue;
    const int axis = sharedAxis(a, b);
    double lo = path[0][axis], hi = lo;
    for (const Eigen::Vector3d& p : path) lo = std::min(lo, p[axis]), hi = std::max(hi, p[axis]);
    if (hi - lo > best_run + 1e-9) best_run = hi - lo, best = std::pair{a, b};
  }
  return best;
}

std::string nextId(const Sketch& sketch, int& counter) {
  for (;;) {
    const std::string id = "auto-seam-" + std::to_string(++counter);
    bool used = false;
    for (View v : kAllViews)
      for (const Stroke& s : sketch.view(v).strokes) used = used || s.id == id;
    if (!used) return id;
  }
}

std::string percent(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100 * x);
  return text;
}

// How far a pair's 3D curve may stray from the cut it draws: the strokes' simplification.
constexpr double kPairFidelity_mm = 1.5;

// Whether the 3D curve of a paired cut's strokes stays within kPairFidelity_mm of its path
// (world mm, as drawn: from past the edge inward), and the path within it of the curve.
bool pairRetraces(const SuggestedCut& cut, const std::vector<Eigen::Vector3d>& path) {
  const auto curve = reconstructPairedCurve({cut.view, cut.partner->view, cut.points, cut.partner->points});
  if (!curve || curve->points.size() < 2) return false;
  auto within = [](const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to) {
    for (const Eigen::Vector3d& p : from) {
      double best = 1e300;
      for (size_t k = 0; k + 1 < to.size(); ++k) {
        const Eigen::Vector3d d = to[k + 1] - to[k];
        const double t = d.squaredNorm() > 0 ? std::clamp((p - to[k]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
        best = std::min(best, (to[k] + t * d - p).norm());
      }
      if (best > kPairFidelity_mm) return false;
    }
    return true;
  };
  return within(curve->points, path) && within(path, curve->points);
}

// The model edges along a path of model vertices.
std::vector<int> edgesAlong(const TriMesh& m, const std::vector<int>& path) {
  std::vector<int> edges;
  for (size_t k = 0; k + 1 < path.size(); ++k)
    if (const auto h = m.find_halfedge(TriMesh::VertexHandle(path[k]), TriMesh::VertexHandle(path[k + 1])); h.is_valid())
      edges.push_back(m.edge_handle(h).idx());
  return edges;
}

// Tags the model's `edges` with the new seam stroke and labels the panels again.
void cutAlong(ModelMesh& model, const std::vector<int>& edges, StrokeRef ref, StrokeRef partner) {
  for (int e : edges) {
    const TriMesh::EdgeHandle eh(e);
    if (!separatesPanels(model, eh)) model.feature(eh) = FeatureTag{ref, partner, StrokeType::Seam};
  }
  labelPanels(model);
}

// A cut tried on the model: the sketch with its strokes, the model cut, and its pieces.
struct Tried {
  Sketch sketch;
  ModelMesh model;
  UnfoldResult pieces;
};

// A tried cut kept: its kind (a seam when it splits a piece), its reason (`what` it does, then
// the worst figures before and after), and the sketch, model and pieces it gives.
void keep(CutSuggestions& s, SuggestedCut cut, Tried t, const std::string& what) {
  cut.kind = t.pieces.patterns.size() > s.pieces.patterns.size() ? SuggestedCut::Kind::Seam : SuggestedCut::Kind::Dart;
  cut.reason = what + "; worst area error " + percent(s.pieces.worst_area_error) + " -> " + percent(t.pieces.worst_area_error) +
               ", worst edge p95 " + percent(s.pieces.worst_edge_error_p95) + " -> " + percent(t.pieces.worst_edge_error_p95);
  s.sketch = std::move(t.sketch);
  s.model = std::move(t.model);
  s.pieces = std::move(t.pieces);
  s.cuts.push_back(std::move(cut));
}

Tried tryCut(const ModelMesh& model, const Sketch& sketch, const SuggestedCut& cut, const std::vector<double>& defect) {
  Tried t{withSuggestedSeams(sketch, {cut}), model, {}};
  auto lastIn = [&](View v) { return StrokeRef{v, static_cast<int>(t.sketch.view(v).strokes.size()) - 1}; };
  cutAlong(t.model, cut.edges, lastIn(cut.view), cut.partner ? lastIn(cut.partner->view) : StrokeRef{});
  t.pieces = unfoldModel(t.model, defect, &t.sketch);
  return t;
}

}  // namespace

const char* cutKindName(SuggestedCut::Kind kind) { return kind == SuggestedCut::Kind::Dart ? "dart" : "seam"; }

std::vector<std::pair<View, Stroke>> seamStrokes(const SuggestedCut& cut) {
  if (!cut.partner) return {{cut.view, {cut.id, StrokeType::Seam, cut.closed, cut.points, {}, Bulge::Out}}};
  return {{cut.view, {cut.id, StrokeType::Seam, false, cut.points, cut.partner->id, Bulge::Out}},
          {cut.partner->view, {cut.partner->id, StrokeType::Seam, false, cut.partner->points, cut.id, Bulge::Out}}};
}

Sketch withSuggestedSeams(Sketch sketch, const std::vector<SuggestedCut>& cuts) {
  for (const SuggestedCut& c : cuts)
    for (auto& [view, stroke] : seamStrokes(c)) {
      sketch.view(view).present = true;
      sketch.view(view).strokes.push_back(std::move(stroke));
    }
  return sketch;
}

CutSuggestions suggestCuts(const ModelMesh& model, const UnfoldResult& unfolding, const Sketch& sketch,
                           const std::vector<double>& defect, const SuggestionOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  CutSuggestions s{true, {}, sketch, model, unfolding, 0};
  std::set<int> tried;  // model vertices a cut was tried to
  std::set<std::tuple<int, int, int, size_t>> tried_runs;  // outline runs tried: view, outline, first segment, segments
  int counter = 0;
  for (int attempt = 0; static_cast<int>(s.cuts.size()) < options.max_cuts && attempt < 3 * options.max_cuts; ++attempt) {
    if (options.cancelled && options.cancelled()) break;
    // The worst piece that still has a place to cut to.
    const Pattern* worst = nullptr;
    CurvatureSpot spot;
    for (const Pattern& p : s.pieces.patterns) {
      if (!patternDistorted(p.figures) || (worst && excess(p.figures) <= excess(worst->figures))) continue;
      for (const CurvatureSpot& c : curvatureSpots(p.panel, &s.sketch, 24, 0.0))
        if (!tried.count(p.panel.model_vertex[static_cast<size_t>(c.vertex)])) {
          worst = &p, spot = c;
          break;
        }
    }
    if (!worst) break;
    // A seam along an outline first: the candidate of the worst piece that helps most.
    {
      std::optional<std::pair<SuggestedCut, Tried>> best;
      for (const OutlineSeamCut& c : outlineSeamCuts(s.model, s.sketch, worst->panel.panel)) {
        if (!tried_runs.insert({static_cast<int>(c.view), c.outline, c.segments.front(), c.segments.size()}).second) continue;
        SuggestedCut cut;
        cut.view = c.view;
        cut.points = c.points;
        cut.closed = c.closed;
        cut.edges = c.edges;
        cut.panel = worst->panel.panel;
        cut.id = nextId(s.sketch, counter);
        --counter;  // taken only when kept
        Tried t = tryCut(s.model, s.sketch, cut, defect);
        // A gusset, a bottom or an end panel adds a piece or two; a run whose wall the other
        // walls cut into patches (a top view's outline under a rounded rim) would scatter it.
        const bool few = t.pieces.patterns.size() <= s.pieces.patterns.size() + kMaxPiecesPerOutlineSeam;
        if (few && t.pieces.diag.ok() && totalExcess(t.pieces) < 0.99 * (best ? totalExcess(best->second.pieces) : totalExcess(s.pieces)))
          best.emplace(std::move(cut), std::move(t));
      }
      if (best) {
        ++counter;
        const std::string what = "cuts the " + std::string(viewName(best->first.view)) +
                                 " outline's wall from the other views' walls along the creases where they meet";
        keep(s, std::move(best->first), std::move(best->second), what);
        continue;
      }
    }
    const int peak = worst->panel.model_vertex[static_cast<size_t>(spot.vertex)];
    tried.insert(peak);
    const std::vector<Eigen::Vector3d> normal = areaWeightedNormals(worst->panel);
    const std::vector<int> panel_path = pathToBoundary(worst->panel, spot.vertex, ViewFrame::of(spot.view).towardViewer(), normal);
    if (panel_path.size() < 2) continue;
    SuggestedCut cut;
    std::vector<Eigen::Vector3d> points;
    for (int v : panel_path) {
      cut.path.push_back(worst->panel.model_vertex[static_cast<size_t>(v)]);
      points.push_back(worst->panel.V.row(v));
    }
    if (const auto views = pairedViews(panel_path, points, normal, spot.view, s.sketch)) {
      // Both strokes start at one point past the edge, on the path's way out in 3D, so they
      // span the same stretch of the axis they share.
      std::vector<Eigen::Vector3d> drawn = points;
      drawn.insert(drawn.begin(), points[0] + kOvershoot_mm * (points[0] - points[1]).normalized());
      cut.view = views->first;
      cut.points = projected(drawn, views->first);
      cut.partner = SuggestedCut::Partner{"", views->second, projected(drawn, views->second)};
      // The strokes' 3D curve (tessellate/curve_reconstruction, as the run with them finds it)
      // must be this cut: a path that turns back along the views' shared axis is not, and is
      // drawn in its own view alone, as any other.
      if (cut.partner->points.size() < 2 || cut.points.size() < 2 || !pairRetraces(cut, drawn)) cut.partner.reset();
    }
    if (!cut.partner) {
      cut.view = spot.view;
      cut.points = strokeOf(points, spot.view);
    }
    if (cut.points.size() < 2) continue;
    cut.panel = worst->panel.panel;
    cut.id = nextId(s.sketch, counter);
    if (cut.partner) cut.partner->id = nextId(s.sketch, counter);
    // Try it: cut the model there and unfold it again; kept if the pieces get closer to tolerance.
    cut.edges = edgesAlong(s.model.mesh, cut.path);
    Tried t = tryCut(s.model, s.sketch, cut, defect);
    if (!t.pieces.diag.ok() || totalExcess(t.pieces) >= 0.99 * totalExcess(s.pieces)) {
      counter -= cut.partner ? 2 : 1;  // its ids are free again
      continue;
    }
    char where[160];
    std::snprintf(where, sizeof where, "releases %.0f deg of curvature at (%.0f, %.0f) mm in the %s view", spot.curvature_deg, spot.canvas.x(),
                  spot.canvas.y(), viewName(spot.view));
    keep(s, std::move(cut), std::move(t), where);
  }
  s.seconds = secondsSince(t0);
  return s;
}

}  // namespace sf

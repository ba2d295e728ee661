#include "cutting/cutting_pattern.h"

#include "cutting/allowance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

namespace sf {
namespace {

constexpr double kPieceGap_mm = 15;      // between pieces' cut lines on the sheet
constexpr double kSheetMargin_mm = 20;   // around them, and below for the scale bar
constexpr double kFooter_mm = 30;        // the scale bar's strip under the pieces
constexpr double kMinNotchGap_mm = 10;   // an interior notch nearer a seam's end notch than this is left out

Eigen::Vector2d uvOf(const Pattern& p, int v) { return p.uv.row(v).transpose(); }

Eigen::Vector2d outwardNormal(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = (b - a).normalized();
  return {d.y(), -d.x()};
}

// One outline edge of a piece, loop[k] -> loop[k + 1].
struct OutlineEdge {
  const PatternLine* line = nullptr;  // its Cut or Sew line (null: none drawn)
  double allowance = 0;
  double length_3d = 0;
  int model_edge = -1;
};

// A paired feature is one edge drawn in two views: its mesh edges are tagged with either
// stroke, so what one of the two says (an allowance, a finish) holds for both.
double strokeAllowance(const Sketch& sketch, const PatternLine& line, bool own_piece) {
  const Stroke& s = strokeAt(sketch, line.stroke);
  const auto pair = s.pair.empty() ? std::nullopt : findStroke(sketch, s.pair);
  const Stroke* partner = pair ? &strokeAt(sketch, *pair) : nullptr;
  if (s.allowance_mm) return *s.allowance_mm;
  if (partner && partner->allowance_mm) return *partner->allowance_mm;
  if (s.type == StrokeType::Seam) return own_piece ? 0 : sketch.material.seam_allowance_mm;
  if (s.type != StrokeType::Border) return 0;
  const EdgeFinish finish = s.edge != EdgeFinish::Raw || !partner ? s.edge : partner->edge;
  switch (finish) {
    case EdgeFinish::Raw: return 0;
    case EdgeFinish::Folded: return sketch.material.folded_allowance_mm;
    case EdgeFinish::Lasting: return sketch.material.lasting_allowance_mm;
  }
  return 0;
}

double edgeAllowance(const PatternLine* line, const Sketch* sketch, const std::set<std::string>& own_seams) {
  if (!line) return 0;
  const bool sewn = line->kind == PatternLine::Kind::Sew;
  const bool own_piece = sewn && own_seams.count(line->seam) > 0;
  if (sketch && line->stroke.valid()) return strokeAllowance(*sketch, *line, own_piece);
  if (!sewn || own_piece) return 0;
  return sketch ? sketch->material.seam_allowance_mm : Material{}.seam_allowance_mm;
}

// The piece's outline loop, counter-clockwise on the sheet.
std::vector<int> outlineLoop(const Pattern& p) {
  std::vector<int> loop = p.panel.boundary_loops.front();
  std::vector<Eigen::Vector2d> points;
  for (int v : loop) points.push_back(uvOf(p, v));
  if (twiceSignedArea(points) < 0) std::reverse(loop.begin(), loop.end());
  return loop;
}

// Runs of consecutive outline edges on one seam, each along its model edges once (a dart's two
// sides, which meet at its tip, are two runs). Edge indices into the loop.
std::vector<std::vector<size_t>> seamRuns(const std::vector<OutlineEdge>& edges) {
  const size_t n = edges.size();
  auto seamOf = [&](size_t k) -> const std::string* {
    const PatternLine* l = edges[k].line;
    return l && l->kind == PatternLine::Kind::Sew ? &l->seam : nullptr;
  };
  // Start where a run starts, so none wraps round the loop's first vertex.
  size_t start = 0;
  for (size_t k = 0; k < n; ++k) {
    const std::string *a = seamOf((k + n - 1) % n), *b = seamOf(k);
    if (!a || !b || *a != *b) {
      start = k;
      break;
    }
  }
  std::vector<std::vector<size_t>> runs;
  std::set<int> in_run;
  for (size_t i = 0; i < n; ++i) {
    const size_t k = (start + i) % n;
    const std::string* seam = seamOf(k);
    if (!seam) continue;
    const bool continues = !runs.empty() && runs.back().back() == (k + n - 1) % n && *seamOf(runs.back().back()) == *seam &&
                           !in_run.count(edges[k].model_edge);
    if (!continues) runs.emplace_back(), in_run.clear();
    runs.back().push_back(k);
    in_run.insert(edges[k].model_edge);
  }
  return runs;
}

// Notches along one run: at both ends and every `spacing` of 3D arclength from the run's end at
// the lower model vertex id (the same end on both sides of the seam).
void notchRun(const Pattern& p, const std::vector<int>& loop, const std::vector<OutlineEdge>& edges, const std::vector<size_t>& run,
              const CuttingOptions& options, std::vector<Notch>& notches) {
  const size_t n = loop.size();
  const int first_model = p.panel.model_vertex[static_cast<size_t>(loop[run.front()])];
  const int last_model = p.panel.model_vertex[static_cast<size_t>(loop[(run.back() + 1) % n])];
  std::vector<size_t> order = run;
  const bool reversed = last_model < first_model;
  if (reversed) std::reverse(order.begin(), order.end());
  double total = 0;
  for (size_t k : order) total += edges[k].length_3d;
  std::vector<double> marks{0};
  for (double s = options.notch_spacing_mm; s < total - kMinNotchGap_mm; s += options.notch_spacing_mm) marks.push_back(s);
  if (total > 0) marks.push_back(total);
  double walked_3d = 0, walked_2d = 0;
  size_t mark = 0;
  for (size_t idx = 0; idx < order.size(); ++idx) {
    const size_t k = order[idx];
    const bool last = idx + 1 == order.size();  // takes whatever marks rounding left
    // The edge from `from` to `to` in the run's direction.
    Eigen::Vector2d from = uvOf(p, loop[k]), to = uvOf(p, loop[(k + 1) % n]);
    if (reversed) std::swap(from, to);
    const double l3 = edges[k].length_3d, l2 = (to - from).norm();
    const Eigen::Vector2d normal = outwardNormal(uvOf(p, loop[k]), uvOf(p, loop[(k + 1) % n]));
    for (; mark < marks.size() && (last || marks[mark] <= walked_3d + l3); ++mark) {
      const double t = l3 > 0 ? std::clamp((marks[mark] - walked_3d) / l3, 0.0, 1.0) : 0.0;
      const Eigen::Vector2d on_sew = from + t * (to - from);
      notches.push_back({on_sew + normal * edges[k].allowance, -normal, edges[k].line->seam, marks[mark], walked_2d + t * l2});
    }
    walked_3d += l3;
    walked_2d += l2;
  }
}

// Fold segments chained into polylines (pattern vertex ids).
std::vector<std::vector<int>> foldPolylines(const Pattern& p) {
  std::vector<std::array<int, 2>> segments;
  for (const PatternLine& l : p.lines)
    if (l.kind == PatternLine::Kind::Fold) segments.push_back({l.a, l.b});
  std::map<int, std::vector<size_t>> at;
  for (size_t i = 0; i < segments.size(); ++i) at[segments[i][0]].push_back(i), at[segments[i][1]].push_back(i);
  std::vector<char> used(segments.size(), 0);
  std::vector<std::vector<int>> chains;
  auto extend = [&](std::vector<int>& chain) {
    for (;;) {
      const int end = chain.back();
      size_t found = segments.size();
      for (size_t i : at[end])
        if (!used[i]) found = i;
      if (found == segments.size()) return;
      used[found] = 1;
      chain.push_back(segments[found][0] == end ? segments[found][1] : segments[found][0]);
    }
  };
  // Chains start at ends (a vertex of one segment) first, then whatever loops are left.
  for (int pass = 0; pass < 2; ++pass)
    for (size_t i = 0; i < segments.size(); ++i) {
      if (used[i] || (pass == 0 && at[segments[i][0]].size() != 1)) continue;
      used[i] = 1;
      std::vector<int> chain{segments[i][0], segments[i][1]};
      extend(chain);
      chains.push_back(std::move(chain));
    }
  return chains;
}

std::string quantityText(const PieceName& n) {
  if (n.mirrored) return "Cut " + std::to_string(n.quantity) + " (" + std::to_string(n.quantity / 2) + (n.quantity / 2 == 1 ? " pair)" : " pairs)");
  return "Cut " + std::to_string(n.quantity);
}

CuttingPiece buildPiece(const ModelMesh& model, const UnfoldResult& u, size_t pi, const Sketch* sketch, const PieceName& name,
                        const std::set<std::string>& own_seams, const CuttingOptions& options) {
  const Pattern& p = u.patterns[pi];
  const TriMesh& m = model.mesh;
  CuttingPiece piece;
  piece.pattern = static_cast<int>(pi);
  piece.panel = p.panel.panel;
  piece.name = name.name;
  piece.quantity = name.quantity;
  piece.mirrored = name.mirrored;
  const std::vector<int> loop = outlineLoop(p);
  const size_t n = loop.size();
  std::map<std::pair<int, int>, const PatternLine*> line_of;
  for (const PatternLine& l : p.lines)
    if (l.kind != PatternLine::Kind::Fold) line_of[{std::min(l.a, l.b), std::max(l.a, l.b)}] = &l;
  std::vector<OutlineEdge> edges(n);
  for (size_t k = 0; k < n; ++k) {
    const int a = loop[k], b = loop[(k + 1) % n];
    OutlineEdge& e = edges[k];
    auto it = line_of.find({std::min(a, b), std::max(a, b)});
    e.line = it == line_of.end() ? nullptr : it->second;
    e.allowance = edgeAllowance(e.line, sketch, own_seams);
    e.length_3d = (p.panel.V.row(a) - p.panel.V.row(b)).norm();
    const auto h = m.find_halfedge(TriMesh::VertexHandle(p.panel.model_vertex[static_cast<size_t>(a)]),
                                   TriMesh::VertexHandle(p.panel.model_vertex[static_cast<size_t>(b)]));
    e.model_edge = h.is_valid() ? m.edge_handle(h).idx() : -1;
    piece.sew_line.push_back(uvOf(p, a));
    piece.allowance_mm.push_back(e.allowance);
  }
  piece.cut_line = cutOutline(piece.sew_line, piece.allowance_mm);
  // The sew line where the cut line is not on it.
  for (size_t k = 0; k < n; ++k) {
    if (edges[k].allowance <= 0) continue;
    if (piece.sewn.empty() || edges[(k + n - 1) % n].allowance <= 0 || k == 0) piece.sewn.push_back({uvOf(p, loop[k])});
    piece.sewn.back().push_back(uvOf(p, loop[(k + 1) % n]));
  }
  if (piece.sewn.size() > 1 && edges[0].allowance > 0 && edges[n - 1].allowance > 0) {  // a run across the loop's start
    piece.sewn.back().insert(piece.sewn.back().end(), piece.sewn.front().begin() + 1, piece.sewn.front().end());
    piece.sewn.erase(piece.sewn.begin());
  }
  for (const auto& run : seamRuns(edges)) notchRun(p, loop, edges, run, options, piece.notches);
  // Folds, and a notch where one meets the outline.
  std::map<int, size_t> position;
  for (size_t k = 0; k < n; ++k) position[loop[k]] = k;
  for (const auto& chain : foldPolylines(p)) {
    std::vector<Eigen::Vector2d> line;
    for (int v : chain) line.push_back(uvOf(p, v));
    piece.folds.push_back(line);
    for (int end : {chain.front(), chain.back()}) {
      auto it = position.find(end);
      if (it == position.end()) continue;
      const size_t k = it->second, prev = (k + n - 1) % n;
      const Eigen::Vector2d normal = (outwardNormal(uvOf(p, loop[prev]), uvOf(p, end)) + outwardNormal(uvOf(p, end), uvOf(p, loop[(k + 1) % n]))).normalized();
      const double w = std::min(edges[prev].allowance, edges[k].allowance);
      piece.notches.push_back({uvOf(p, end) + normal * w, -normal, "fold", 0, 0});
    }
  }
  piece.grainline = grainline(p.uv);
  piece.label.push_back(name.name);
  if (sketch && !sketch->size.empty()) piece.label.push_back("Size: " + sketch->size);
  if (sketch && !sketch->material.name.empty()) piece.label.push_back("Material: " + sketch->material.name);
  piece.label.push_back(quantityText(name));
  const Eigen::Vector2d lo = p.uv.colwise().minCoeff().transpose(), hi = p.uv.colwise().maxCoeff().transpose();
  piece.label_at = {0.5 * (lo.x() + hi.x()) + 4, 0.5 * (lo.y() + hi.y()) + 12};
  return piece;
}

void shift(CuttingPiece& piece, const Eigen::Vector2d& by) {
  for (auto* line : {&piece.sew_line, &piece.cut_line})
    for (auto& q : *line) q += by;
  for (auto* lines : {&piece.sewn, &piece.folds})
    for (auto& line : *lines)
      for (auto& q : line) q += by;
  for (Notch& notch : piece.notches) notch.at += by;
  for (auto& q : piece.grainline) q += by;
  piece.label_at += by;
}

// Rows of pieces by their cut lines' extents, tallest first, no row wider than the widest of
// the diagnostic sheet and the widest piece.
void layOut(CuttingSheet& sheet, double row_width_mm) {
  std::vector<size_t> order(sheet.pieces.size());
  std::vector<Eigen::Vector2d> lo(order.size()), hi(order.size());
  for (size_t i = 0; i < order.size(); ++i) {
    order[i] = i;
    lo[i] = hi[i] = sheet.pieces[i].cut_line.front();
    for (const auto& q : sheet.pieces[i].cut_line) lo[i] = lo[i].cwiseMin(q), hi[i] = hi[i].cwiseMax(q);
    row_width_mm = std::max(row_width_mm, hi[i].x() - lo[i].x());
  }
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return hi[a].y() - lo[a].y() > hi[b].y() - lo[b].y(); });
  double x = 0, y = 0, row_height = 0, width = 0;
  for (size_t i : order) {
    const Eigen::Vector2d size = hi[i] - lo[i];
    if (x > 0 && x + size.x() > row_width_mm) x = 0, y += row_height + kPieceGap_mm, row_height = 0;
    shift(sheet.pieces[i], Eigen::Vector2d(kSheetMargin_mm + x, kSheetMargin_mm + kFooter_mm + y) - lo[i]);
    x += size.x() + kPieceGap_mm;
    row_height = std::max(row_height, size.y());
    width = std::max(width, x - kPieceGap_mm);
  }
  sheet.width_mm = std::max(width + 2 * kSheetMargin_mm, 160.0);  // room for the scale bar
  sheet.height_mm = y + row_height + 2 * kSheetMargin_mm + kFooter_mm;
}

}  // namespace

std::array<Eigen::Vector2d, 2> grainline(const Eigen::MatrixX2d& uv) {
  const Eigen::Vector2d lo = uv.colwise().minCoeff().transpose(), hi = uv.colwise().maxCoeff().transpose();
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  const double half = 0.3 * (hi.y() - lo.y());
  return {Eigen::Vector2d(mid.x(), mid.y() - half), Eigen::Vector2d(mid.x(), mid.y() + half)};
}

std::vector<Eigen::Vector2d> notchShape(const Notch& notch, const CuttingOptions& options) {
  const Eigen::Vector2d tip = notch.at + notch.inward * options.notch_depth_mm;
  if (options.slit_notches) return {notch.at, tip};
  const Eigen::Vector2d half_mouth = Eigen::Vector2d(-notch.inward.y(), notch.inward.x()) * (0.5 * options.notch_depth_mm);
  return {notch.at + half_mouth, tip, notch.at - half_mouth};
}

CuttingSheet buildCuttingSheet(const ModelMesh& model, const UnfoldResult& u, const Sketch* sketch, const std::vector<PieceName>& names,
                               const CuttingOptions& options) {
  CuttingSheet sheet;
  sheet.options = options;
  if (sketch) sheet.size = sketch->size, sheet.material = sketch->material.name;
  std::set<std::string> own_seams;  // sewn to the piece they are on: darts and slits
  for (const SeamFigures& s : u.seams)
    if (s.panel_a == s.panel_b) own_seams.insert(s.id);
  for (size_t pi = 0; pi < u.patterns.size(); ++pi) {
    if (u.patterns[pi].panel.boundary_loops.empty()) continue;
    const size_t label = static_cast<size_t>(u.patterns[pi].panel.panel);
    const PieceName name = label < names.size() ? names[label] : PieceName{u.patterns[pi].name, 1, false};
    if (name.quantity == 0) continue;  // cut from its mirror image's pattern
    sheet.pieces.push_back(buildPiece(model, u, pi, sketch, name, own_seams, options));
  }
  layOut(sheet, std::max(u.sheet_width_mm, 600.0));
  return sheet;
}

}  // namespace sf

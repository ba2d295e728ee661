#include "cutting/piece_names.h"

#include "sketch/view_frame.h"

#include <cstdio>
#include <limits>
#include <algorithm>
#include <map>

namespace sf {

int panelSeenAt(const ModelMesh& model, View view, const Eigen::Vector2d& point) {
  const ViewFrame frame = ViewFrame::of(view);
  const Eigen::Vector3d toward = frame.towardViewer();
  const TriMesh& m = model.mesh;
  int panel = -1;
  double nearest = -std::numeric_limits<double>::infinity();
  for (auto f : m.faces()) {
    const auto q = faceCorners(m, f);
    const Eigen::Vector2d a = frame.toCanvas(q[0]), b = frame.toCanvas(q[1]), c = frame.toCanvas(q[2]);
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(area) < 1e-12) continue;  // seen edge-on
    const double l1 = ((b - point).x() * (c - point).y() - (b - point).y() * (c - point).x()) / area;
    const double l2 = ((c - point).x() * (a - point).y() - (c - point).y() * (a - point).x()) / area;
    const double l3 = 1 - l1 - l2;
    if (l1 < 0 || l2 < 0 || l3 < 0) continue;
    const double height = (l1 * q[0] + l2 * q[1] + l3 * q[2]).dot(toward);
    if (height > nearest) nearest = height, panel = model.panel(f);
  }
  return panel;
}

std::optional<std::pair<View, Eigen::Vector2d>> pieceAnchor(const ModelMesh& model, int panel) {
  const TriMesh& m = model.mesh;
  // Candidates, best first: each face of the panel in each view, by its area seen from there.
  struct Candidate {
    double seen_area;
    View view;
    Eigen::Vector2d point;
  };
  std::vector<Candidate> candidates;
  for (auto f : m.faces()) {
    if (model.panel(f) != panel) continue;
    const auto q = faceCorners(m, f);
    const Eigen::Vector3d area = 0.5 * (q[1] - q[0]).cross(q[2] - q[0]);
    for (View v : kAllViews) {
      const ViewFrame frame = ViewFrame::of(v);
      const double seen = area.dot(frame.towardViewer());
      if (seen > 0) candidates.push_back({seen, v, frame.toCanvas((q[0] + q[1] + q[2]) / 3)});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.seen_area > b.seen_area; });
  for (size_t k = 0; k < candidates.size() && k < 64; ++k)
    if (panelSeenAt(model, candidates[k].view, candidates[k].point) == panel) return std::make_pair(candidates[k].view, candidates[k].point);
  return std::nullopt;
}

std::vector<PieceName> namePanels(const ModelMesh& model, const Sketch& sketch, Diagnostics& diag) {
  int panels = 0;
  for (auto f : model.mesh.faces()) panels = std::max(panels, model.panel(f) + 1);
  std::vector<PieceName> names;
  for (int p = 0; p < panels; ++p) names.push_back({"panel " + std::to_string(p), 1, false});
  std::map<int, std::string> named_by;
  for (size_t k = 0; k < sketch.pieces.size(); ++k) {
    const PieceLabel& piece = sketch.pieces[k];
    const std::string path = "/pieces/" + std::to_string(k);
    char where[96];
    std::snprintf(where, sizeof where, "(%.1f, %.1f) mm in the %s view", piece.point.x(), piece.point.y(), viewName(piece.view));
    const int panel = panelSeenAt(model, piece.view, piece.point);
    if (panel < 0) {
      diag.error(Code::PieceOffModel, "Piece '" + piece.name + "': its point " + where + " is on no panel of the model; put it inside the piece it names.", {}, path);
      continue;
    }
    if (auto it = named_by.find(panel); it != named_by.end()) {
      diag.error(Code::PiecesShareAPanel,
                 "Piece '" + piece.name + "': its point " + where + " is on the panel piece '" + it->second +
                     "' already names; each piece needs a point on a panel of its own.",
                 {}, path);
      continue;
    }
    named_by[panel] = piece.name;
    names[static_cast<size_t>(panel)] = {piece.name, piece.quantity, false};
  }
  return names;
}

void pairMirrorImages(const ModelMesh& model, const Sketch& sketch, std::vector<PieceName>& names) {
  if (sketch.symmetry != Symmetry::X) return;
  const size_t panels = names.size();
  std::vector<Eigen::Vector3d> centroid(panels, Eigen::Vector3d::Zero());
  std::vector<double> area(panels, 0);
  for (auto f : model.mesh.faces()) {
    const size_t p = static_cast<size_t>(model.panel(f));
    if (p >= panels) continue;
    const auto q = faceCorners(model.mesh, f);
    const double a = 0.5 * (q[1] - q[0]).cross(q[2] - q[0]).norm();
    centroid[p] += a * (q[0] + q[1] + q[2]) / 3;
    area[p] += a;
  }
  for (size_t p = 0; p < panels; ++p)
    if (area[p] > 0) centroid[p] /= area[p];
  auto mirrorOf = [&](size_t p) {
    const Eigen::Vector3d m(-centroid[p].x(), centroid[p].y(), centroid[p].z());
    size_t best = p;
    for (size_t q = 0; q < panels; ++q)
      if (area[q] > 0 && (centroid[q] - m).norm() < (centroid[best] - m).norm()) best = q;
    return best;
  };
  for (size_t p = 0; p < panels; ++p) {
    const size_t q = mirrorOf(p);
    if (q == p || mirrorOf(q) != p || std::abs(area[p] - area[q]) > 0.02 * std::max(area[p], area[q]) || names[p].mirrored) continue;
    // Keep the named one, else the one on +x.
    const bool p_named = names[p].name != "panel " + std::to_string(p), q_named = names[q].name != "panel " + std::to_string(q);
    const bool keep_p = p_named != q_named ? p_named : centroid[p].x() >= centroid[q].x();
    PieceName& kept = names[keep_p ? p : q];
    PieceName& other = names[keep_p ? q : p];
    kept.quantity *= 2;
    kept.mirrored = true;
    other = {kept.name, 0, true};
  }
}

std::vector<std::string> panelNames(const std::vector<PieceName>& names) {
  std::vector<std::string> out;
  for (const PieceName& n : names) out.push_back(n.name);
  return out;
}

}  // namespace sf

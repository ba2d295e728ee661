#include "unfold/seam_suggestion.h"

#include "unfold/panel_paths.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace sf {
namespace {

std::string point(const Eigen::Vector3d& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.1f, %.1f, %.1f) mm", p.x(), p.y(), p.z());
  return text;
}

std::string point(const PanelMesh& panel, int v) { return point(Eigen::Vector3d(panel.V.row(v).transpose())); }

// The strokes (id, type) whose model edges make up a boundary loop of the panel, in loop order.
std::vector<std::pair<std::string, StrokeType>> strokesAlong(const ModelMesh& model, const PanelMesh& panel, const std::vector<int>& loop,
                                                             const Sketch* sketch) {
  const TriMesh& m = model.mesh;
  std::vector<std::pair<std::string, StrokeType>> ids;
  for (size_t k = 0; k < loop.size() && sketch; ++k) {
    const auto h = m.find_halfedge(TriMesh::VertexHandle(panel.model_vertex[static_cast<size_t>(loop[k])]),
                                   TriMesh::VertexHandle(panel.model_vertex[static_cast<size_t>(loop[(k + 1) % loop.size()])]));
    if (!h.is_valid()) continue;
    const FeatureTag& tag = model.feature(m.edge_handle(h));
    if (!tag.valid()) continue;
    const std::pair<std::string, StrokeType> id{strokeAt(*sketch, tag.stroke).id, tag.type};
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  }
  return ids;
}

}  // namespace

std::string describeNonDiskPanel(const ModelMesh& model, const PanelMesh& panel, const std::vector<double>& defect,
                                 const std::string& name, const Sketch* sketch, std::string& stroke) {
  const size_t loops = panel.boundary_loops.size();
  stroke.clear();
  // "the edge along 'a' and 'b'" for a boundary loop, or `fallback` when no stroke runs along it.
  auto edgeAlong = [&](size_t loop, const std::string& fallback) {
    const auto along = strokesAlong(model, panel, panel.boundary_loops[loop], sketch);
    if (along.empty()) return fallback;
    std::string text = "the edge along";
    for (size_t k = 0; k < along.size(); ++k) text += (k ? " and '" : " '") + along[k].first + "'";
    if (stroke.empty()) stroke = along.front().first;
    return text;
  };
  std::string text = name + " is not a topological disk (" + std::to_string(loops) + " boundary loop(s), " +
                     std::to_string(panel.handles()) + " handle(s)) and cannot be flattened without a cut";
  if (panel.V.rows() == 0) return text;
  int worst = 0;
  for (Eigen::Index v = 0; v < panel.V.rows(); ++v)
    if (defect[static_cast<size_t>(panel.model_vertex[static_cast<size_t>(v)])] >
        defect[static_cast<size_t>(panel.model_vertex[static_cast<size_t>(worst)])])
      worst = static_cast<int>(v);
  const PanelPaths from_worst = panelShortestPaths(panel, {worst});
  if (loops >= 2) {
    // Nearest points of two boundary loops, each joined to the worst point.
    int ends[2];
    for (int l = 0; l < 2; ++l) {
      const PanelPaths to_loop = panelShortestPaths(panel, panel.boundary_loops[static_cast<size_t>(l)]);
      ends[l] = pathToSource(to_loop, worst).back();
    }
    const std::string first = edgeAlong(0, "one boundary"), second = edgeAlong(1, "the other");  // in order: `stroke` is the first's
    return text + ": add a seam from " + point(panel, ends[0]) + " on " + first + " to " + point(panel, ends[1]) + " on " + second +
           ", along the shortest path through the highest-error point " + point(panel, worst) + ".";
  }
  if (loops == 0) {
    int far = worst;
    for (Eigen::Index v = 0; v < panel.V.rows(); ++v)
      if (from_worst.distance[static_cast<size_t>(v)] > from_worst.distance[static_cast<size_t>(far)] &&
          std::isfinite(from_worst.distance[static_cast<size_t>(v)]))
        far = static_cast<int>(v);
    std::string borders;
    for (View v : kAllViews) {
      if (!sketch) break;
      for (const Stroke& s : sketch->view(v).strokes)
        if (s.type == StrokeType::Border) {
          borders += (borders.empty() ? "'" : ", '") + s.id + "'";
          if (stroke.empty()) stroke = s.id;
        }
    }
    const std::string opening = borders.empty() ? "no border opens it: draw one where the model opens, or "
                                                : "none of the sketch's borders (" + borders + ") opens it: draw one onto the "
                                                  "outline where the model opens (or across it from edge to edge), or ";
    return text + ": it is closed, and " + opening + "add a seam from its highest-error point " + point(panel, worst) + " to " +
           point(panel, far) + ", along the shortest path between them.";
  }
  return text + ": add a seam across each handle, from " + edgeAlong(0, "its edge") + " through the highest-error point " +
         point(panel, worst) + ".";
}

std::optional<FragmentedOpening> fragmentedOpening(const ModelMesh& model, const PanelMesh& panel, const Sketch* sketch) {
  std::map<std::string, int> holes;  // per border: the loops along borders only that it runs along
  for (const auto& loop : panel.boundary_loops) {
    const auto along = strokesAlong(model, panel, loop, sketch);
    if (along.empty() || std::any_of(along.begin(), along.end(), [](const auto& s) { return s.second != StrokeType::Border; })) continue;
    for (const auto& s : along) ++holes[s.first];
  }
  std::optional<FragmentedOpening> worst;
  for (const auto& [border, count] : holes)
    if (count >= 2 && (!worst || count > worst->holes)) worst = FragmentedOpening{border, count};
  return worst;
}

std::string describeFragmentedOpening(const FragmentedOpening& fragments, const std::string& name) {
  return name + " is not a topological disk: the opening along border '" + fragments.border + "' comes out as " +
         std::to_string(fragments.holes) +
         " separate holes (the surface is trimmed in patches along it, where the outline it runs along crosses another "
         "view's), so it cannot be flattened as drawn; draw the border, and the outline under it, straighter.";
}

std::string describeDiskCut(const ModelMesh& model, const PanelMesh& panel, const DiskCut& cut, const std::string& name,
                            const Sketch* sketch, std::string& stroke) {
  std::vector<std::string> ids;  // along every loop, seams (which stop short) first
  for (bool seams : {true, false})
    for (const auto& loop : panel.boundary_loops)
      for (const auto& [id, type] : strokesAlong(model, panel, loop, sketch))
        if ((type == StrokeType::Seam) == seams && std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  stroke = ids.empty() ? std::string() : ids.front();
  std::string named;
  for (size_t i = 0; i < ids.size(); ++i) named += (i == 0 ? "'" : i + 1 == ids.size() ? "' and '" : "', '") + ids[i];
  std::string text = name + " is not a topological disk: its edge is " + std::to_string(panel.boundary_loops.size()) +
                     " separate loops" + (ids.empty() ? std::string() : " (along " + named + "')") +
                     ", as where a seam stops short of the edge or closes on itself. So that it flattens, it is cut on";
  for (size_t i = 0; i < cut.paths.size(); ++i) {
    char length[32];
    std::snprintf(length, sizeof length, " (%.1f mm)", cut.paths[i].length_mm);
    text += std::string(i == 0 ? "" : ",") + " from " + point(cut.paths[i].from) + " to " + point(cut.paths[i].to) + length;
  }
  return text + ", and the cut is sewn as a seam; draw a seam there to place the cut yourself.";
}

}  // namespace sf

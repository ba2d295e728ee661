#include "io/write_report.h"

#include "cutting/allowance.h"

#include "io/atomic_file.h"

#include <set>

namespace sf::io {
namespace {

using Json = nlohmann::ordered_json;

Json diagnosticsJson(const std::vector<Diagnostic>& list) {
  Json a = Json::array();
  for (const Diagnostic& d : list) {
    Json e = {{"code", codeName(d.code)}, {"message", d.message}};
    if (!d.stroke.empty()) e["stroke"] = d.stroke;
    if (!d.path.empty()) e["path"] = d.path;
    if (d.panel >= 0) e["panel"] = d.panel;
    a.push_back(e);
  }
  return a;
}

Json meshJson(const ModelMesh& model) {
  std::set<int> panels;
  for (auto f : model.mesh.faces()) panels.insert(model.panel(f));
  return {{"vertices", model.mesh.n_vertices()}, {"faces", model.mesh.n_faces()}, {"panels", panels.size()}};
}

// status, errors and warnings: every report starts so.
Json reportHead(const Diagnostics& diag, bool produced) {
  Json r = Json::object();
  r["status"] = diag.ok() && produced ? "ok" : "error";
  r["errors"] = diagnosticsJson(diag.errors);
  r["warnings"] = diagnosticsJson(diag.warnings);
  return r;
}

Json polishJson(const PolishResult& p) {
  return {{"ran", p.ran},
          {"iterations", p.iterations},
          {"initial_cost", p.initial_cost},
          {"final_cost", p.final_cost},
          {"rounds", p.rounds},
          {"activated_vertices", p.activated},
          {"held_vertices", p.held},
          {"kept", p.kept}};
}

Json developabilityJson(const DevelopabilityFigures& d, double threshold) {
  return {{"percent_developable", d.percent_developable},
          {"threshold_deg_per_m2", threshold},
          {"mean_defect_deg", d.mean_defect_deg},
          {"max_defect_deg", d.max_defect_deg}};
}

Json suggestionsJson(const CutSuggestions& s) {
  Json cuts = Json::array();
  for (const SuggestedCut& c : s.cuts)
    for (const auto& [view, stroke] : seamStrokes(c)) {
      Json points = Json::array();
      for (const Eigen::Vector2d& p : stroke.points) points.push_back({p.x(), p.y()});
      Json cut = {{"id", stroke.id},
                  {"view", viewName(view)},
                  {"points", points},
                  {"kind", cutKindName(c.kind)},
                  {"panel", c.panel},
                  {"reason", c.reason}};
      if (!stroke.pair.empty()) cut["pair"] = stroke.pair;  // drawn in two views (docs/format.md `pair`)
      cuts.push_back(std::move(cut));
    }
  return cuts;
}

}  // namespace

void addUnfoldingJson(const UnfoldResult& u, const CuttingSheet& cutting, Json& r) {
  r["stretch"] = {{"l2", u.l2_stretch}, {"linf", u.linf_stretch}};
  r["angle_error_deg"] = {{"mean", u.angle_error_mean_deg}, {"max", u.angle_error_max_deg}};
  Json patterns = Json::array();
  std::vector<const CuttingPiece*> piece_of(u.patterns.size(), nullptr);
  for (const CuttingPiece& piece : cutting.pieces) piece_of[static_cast<size_t>(piece.pattern)] = &piece;
  for (size_t i = 0; i < u.patterns.size(); ++i) {
    const Pattern& p = u.patterns[i];
    const CuttingPiece* piece = piece_of[i];
    const PatternFigures& f = p.figures;
    patterns.push_back({{"panel", p.panel.panel},
                        {"name", p.name},
                        {"method", p.method},
                        {"newton_iterations", p.newton_iterations},
                        {"flatten_s", p.abf_seconds},
                        {"outline_truing", {{"sewn_edges", p.truing.edges},
                                            {"kept", p.truing.kept},
                                            {"iterations", p.truing.iterations},
                                            {"length_error_before", p.truing.length_error_before},
                                            {"length_error_after", p.truing.length_error_after}}},
                        {"faces", p.panel.F.rows()},
                        {"quantity", piece ? piece->quantity : 0},  // none: cut from its mirror image's pattern
                        {"mirrored", piece ? piece->mirrored : true},
                        {"cut_area_mm2", piece ? std::abs(twiceSignedArea(piece->cut_line)) / 2 : f.area_2d_mm2},
                        {"notches", piece ? piece->notches.size() : 0},
                        {"area_3d_mm2", f.area_3d_mm2},
                        {"area_2d_mm2", f.area_2d_mm2},
                        {"area_error", f.area_error},
                        {"edge_length_error", {{"mean", f.edge_error_mean}, {"p95", f.edge_error_p95}, {"max", f.edge_error_max}}},
                        {"curvature_deg", f.curvature_deg},
                        {"l2_stretch", f.l2_stretch},
                        {"linf_stretch", f.linf_stretch},
                        {"angle_error_deg", {{"mean", f.angle_error_mean_deg}, {"max", f.angle_error_max_deg}}},
                        {"flipped_triangles", f.flipped_triangles},
                        {"self_overlap", f.self_overlap}});
  }
  r["patterns"] = patterns;
  r["fidelity"] = {{"worst_area_error", u.worst_area_error}, {"worst_edge_length_error_p95", u.worst_edge_error_p95}};
  Json seams = Json::array();
  for (const SeamFigures& s : u.seams)
    seams.push_back({{"id", s.id},
                     {"panels", {s.panel_a, s.panel_b}},
                     {"length_3d_mm", s.length_3d_mm},
                     {"length_a_mm", s.length_a_mm},
                     {"length_b_mm", s.length_b_mm}});
  r["seams"] = seams;
  r["sheet_mm"] = {u.sheet_width_mm, u.sheet_height_mm};
  r["cutting_sheet_mm"] = {cutting.width_mm, cutting.height_mm};
}

namespace {

Json conditioningJson(const ConditioningReport& c) {
  Json a = Json::array();
  for (const StrokeConditioning& s : c.strokes) {
    Json changes = Json::array();
    if (s.smoothed) changes.push_back("smoothed");
    if (s.extent_snapped) changes.push_back("extent-snapped");
    if (s.vertices_snapped) changes.push_back("vertices-snapped");
    if (s.levelled) changes.push_back("levelled");
    if (s.onto_outline) changes.push_back("onto-outline");
    if (s.ends_snapped) changes.push_back("ends-snapped");
    if (s.loops_cut) changes.push_back("loops-cut");
    if (s.trimmed) changes.push_back("trimmed");
    if (s.apex_moved) changes.push_back("apex-moved");
    a.push_back({{"stroke", s.stroke}, {"changes", changes}, {"points_before", s.points_before}, {"points_after", s.points_after},
                 {"moved_mm", s.moved_mm}, {"clipped_mm", s.clipped_mm}});
  }
  return a;
}

}  // namespace

Json reportJson(const Diagnostics& diag, const PipelineResult* result, double threshold) {
  // A panel that is not a disk: outputs, but "error".
  Json r = reportHead(diag, result && result->ok);
  if (result) r["conditioning"] = conditioningJson(result->conditioning);
  if (!result || !result->ok) return r;
  const TriMesh& m = result->model.mesh;
  r["mesh"] = meshJson(result->model);
  r["hull"] = {{"vertices", result->hull.hull_vertices},
               {"faces", result->hull.hull_faces},
               {"area_mm2", result->hull.hull_area_mm2},
               {"volume_mm3", result->hull.hull_volume_mm3},
               {"trimmed_faces", result->hull.removed_faces},
               {"pass_through_vertices_removed", result->hull.removed_vertices},
               {"boundary_loops", boundaryLoopCount(m)}};
  const TessellationStats& ts = result->tessellation.stats;
  r["tessellation"] = {{"target_edge_mm", result->target_edge_mm},
                       {"sheets", ts.sheets},
                       {"feature_curves", ts.feature_runs},
                       {"mesh_rounds", ts.mesh_rounds},
                       {"min_angle_deg", ts.min_angle_deg},
                       {"triangles_below_20_deg", ts.small_angle_triangles},
                       {"triangles_below_20_deg_not_at_a_constraint", ts.unforced_small_angles}};
  r["iterations"] = result->loop.iterations;
  r["timing_s"] = {{"hull", result->times.hull_s},
                   {"tessellate", result->times.tessellate_s},
                   {"smooth", result->times.smooth_s},
                   {"initialize", result->times.initialize_s},
                   {"per_iteration", result->times.per_iteration_s},
                   {"polish", result->times.polish_s},
                   {"refine", result->times.refine_s},
                   {"unfold", result->times.unfold_s},
                   {"suggest", result->times.suggest_s},
                   {"total", result->times.total_s}};
  r["developability"] = developabilityJson(result->developability, threshold);
  r["developability"]["draft_percent_developable"] = result->draft_percent_developable;
  r["developability"]["before_polish_percent_developable"] = result->loop_percent_developable;
  r["developability"]["history"] = result->loop.history;
  r["polish"] = polishJson(result->polish);
  if (result->refinement.iterations > 0)
    r["refinement"] = {{"iterations", result->refinement.iterations},
                       {"kept_iteration", result->refinement.kept_iteration},
                       {"mean_edge_length_error", result->refinement.mean_edge_error}};
  const ConstraintFigures& c = result->constraints;
  r["constraints"] = {{"silhouette_max_dev_mm", c.silhouette_max_dev_mm},
                      {"silhouette_coverage", c.silhouette_coverage},
                      {"least_covered_silhouette", c.least_covered_stroke},
                      {"silhouette_max_protrusion_mm", c.silhouette_max_protrusion_mm},
                      {"feature_max_dev_mm", c.feature_max_dev_mm}};
  addUnfoldingJson(result->unfolding, result->cutting, r);
  if (result->suggestions.ran) addSuggestionsJson(result->suggestions, r);
  return r;
}

Json piecesFidelityJson(const UnfoldResult& u) {
  return {{"pieces", u.patterns.size()}, {"worst_area_error", u.worst_area_error}, {"worst_edge_length_error_p95", u.worst_edge_error_p95}};
}

void addSuggestionsJson(const CutSuggestions& s, Json& r) {
  r["suggested_seams"] = suggestionsJson(s);
  if (!s.cuts.empty()) r["suggested_fidelity"] = piecesFidelityJson(s.pieces);
}

Json flattenReportJson(const Diagnostics& diag, const ImportedModel* imported, const FlattenResult* result, double threshold) {
  Json r = reportHead(diag, result && result->ok);
  if (!imported || !result || !result->ok) return r;
  r["mesh"] = meshJson(result->model);
  const ImportRepairs& rep = imported->repairs;
  r["import"] = {{"panel_names", imported->panel_names},
                 {"welded_vertices", rep.welded_vertices},
                 {"triangulated_polygons", rep.triangulated_polygons},
                 {"degenerate_faces_removed", rep.degenerate_faces_removed},
                 {"duplicate_faces_removed", rep.duplicate_faces_removed},
                 {"flipped_faces", rep.flipped_faces},
                 {"split_vertices", rep.split_vertices},
                 {"split_panels", rep.split_panels},
                 {"cut_edges", rep.cut_edges},
                 {"refused_panels", rep.refused_panels}};
  r["iterations"] = result->loop.iterations;
  r["timing_s"] = {{"optimize", result->optimize_s}, {"unfold", result->unfold_s}, {"total", result->total_s}};
  r["developability"] = developabilityJson(result->developability, threshold);
  r["developability"]["imported_percent_developable"] = result->imported_percent_developable;
  r["developability"]["optimized"] = result->optimized;
  if (result->loop.iterations > 0) r["developability"]["history"] = result->loop.history;
  if (result->polish.ran) r["polish"] = polishJson(result->polish);
  addUnfoldingJson(result->unfolding, result->cutting, r);
  return r;
}

std::string reportText(const Json& report) {
  // Messages may quote bytes of a broken input file: invalid UTF-8 is replaced, not thrown on.
  return report.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

bool writeReport(const Json& report, const std::string& path, Diagnostics& diag) {
  return writeFileAtomically(path, reportText(report), diag);
}

}  // namespace sf::io

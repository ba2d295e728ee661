#include "unfold/unfolding.h"

#include "timing/seconds_since.h"
#include "unfold/abf_plus_plus.h"
#include "unfold/angles_to_positions.h"
#include "unfold/disk_cut.h"
#include "unfold/distortion_hint.h"
#include "unfold/lscm.h"
#include "unfold/outline_truing.h"
#include "unfold/pattern_layout.h"
#include "unfold/seam_suggestion.h"

#include <array>
#include <atomic>
#include <chrono>
#include <future>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

namespace sf {
namespace {

// Which kind of line a model edge draws on a pattern, and the key of the seam it belongs to.
struct EdgeRole {
  PatternLine::Kind kind = PatternLine::Kind::Cut;
  bool drawn = false;
  std::string seam;  // for sewn edges
};

// `disk_cuts`: the model edges panels were cut along to make them disks (diskCut), sewn to
// themselves.
EdgeRole roleOf(const ModelMesh& model, TriMesh::EdgeHandle e, const Sketch* sketch, const std::set<int>& disk_cuts) {
  const TriMesh& m = model.mesh;
  const FeatureTag& tag = model.feature(e);
  const auto f0 = m.face_handle(m.halfedge_handle(e, 0)), f1 = m.face_handle(m.halfedge_handle(e, 1));
  EdgeRole role;
  if (!f0.is_valid() || !f1.is_valid()) return {PatternLine::Kind::Cut, true, {}};
  const int p0 = model.panel(f0), p1 = model.panel(f1);
  if (disk_cuts.count(e.idx())) return {PatternLine::Kind::Sew, true, "panel-" + std::to_string(p0) + "-cut"};
  const bool sewn = p0 != p1 || (tag.valid() && tag.type == StrokeType::Seam);
  if (sewn) {
    role.kind = PatternLine::Kind::Sew;
    role.drawn = true;
    if (tag.valid() && sketch) role.seam = featureId(*sketch, tag);
    else role.seam = "panels-" + std::to_string(std::min(p0, p1)) + "-" + std::to_string(std::max(p0, p1));
  } else if (tag.valid() && tag.type == StrokeType::Fold) {
    role.kind = PatternLine::Kind::Fold;
    role.drawn = true;
  }
  return role;
}

// The pattern vertex of model vertex v in panel face `slot` (the corner copy on that side).
int patternVertex(const PanelMesh& panel, int slot, int model_vertex) {
  for (int k = 0; k < 3; ++k)
    if (panel.model_vertex[static_cast<size_t>(panel.F(slot, k))] == model_vertex) return panel.F(slot, k);
  return -1;
}

// The panel's outline edges that are sewn (to another panel or, for a slit, to itself).
std::vector<std::array<int, 2>> sewnOutlineEdges(const ModelMesh& model, const PanelMesh& panel, const Sketch* sketch,
                                                 const std::set<int>& disk_cuts) {
  const TriMesh& m = model.mesh;
  std::vector<std::array<int, 2>> sewn;
  for (const auto& loop : panel.boundary_loops)
    for (size_t k = 0; k < loop.size(); ++k) {
      const int i = loop[k], j = loop[(k + 1) % loop.size()];
      const auto h = m.find_halfedge(TriMesh::VertexHandle(panel.model_vertex[static_cast<size_t>(i)]),
                                     TriMesh::VertexHandle(panel.model_vertex[static_cast<size_t>(j)]));
      if (h.is_valid() && roleOf(model, m.edge_handle(h), sketch, disk_cuts).kind == PatternLine::Kind::Sew) sewn.push_back({i, j});
    }
  return sewn;
}

// The largest constraint residual (radians) at which ABF++'s angles are laid out although it
// has not reached its own tolerance: positions come from them by least squares, and an
// inconsistency this small moves a 1 m piece's points by a hundredth of a millimetre. ABF++
// can stop short of its tolerance where a sliver's angle heads for zero (a backpack stopped at
// 1.6e-7, its system singular), and CGAL's LSCM then turned 108 of its triangles over.
constexpr double kLayoutResidual = 1e-5;
// ABF++ is run to a tenth of that: its last Newton step, from about 1e-7 to 1e-9, moves no
// point of a pattern by a thousandth of a millimetre and costs a tenth of the unfolding.
constexpr double kAbfTolerance = 1e-6;

bool flatten(Pattern& pattern, const std::vector<std::array<int, 2>>& sewn, Diagnostics& diag) {
  const PanelMesh& p = pattern.panel;
  const auto t0 = std::chrono::steady_clock::now();
  AbfOptions abf_options;
  abf_options.tolerance = kAbfTolerance;
  const AbfResult abf = abfPlusPlus(p.V, p.F, abf_options);
  pattern.newton_iterations = abf.iterations;
  std::optional<Eigen::MatrixX2d> uv;
  const bool usable = abf.converged || abf.residual <= kLayoutResidual;
  if (usable) uv = positionsFromAngles(p.V, p.F, abf.angles);
  pattern.abf_seconds = secondsSince(t0);
  pattern.method = "abf++";
  if (!uv) {
    std::ostringstream why;
    why << pattern.name << ": ABF++ " << (usable ? "angles could not be laid out" : "did not converge")
        << " (constraint residual " << abf.residual << " after " << abf.iterations << " Newton steps); the pattern comes from CGAL's LSCM instead";
    diag.warning(Code::UnfoldFallback, why.str());
    uv = cgalLscm(p.V, p.F);
    pattern.method = "lscm";
  }
  if (!uv) {
    diag.error(Code::UnfoldFailed, pattern.name + ": neither ABF++ nor LSCM could flatten this panel");
    return false;
  }
  pattern.uv = *uv;
  pattern.truing = trueOutline(p.V, p.F, p.boundary_loops, sewn, pattern.uv);
  if (pattern.truing.edges > 0 && !pattern.truing.kept) {
    std::ostringstream why;
    why << pattern.name << ": the outline could not be trued to its 3D lengths without turning a triangle over or "
        << "closing the outline over itself; "
        << "its edges are off their 3D lengths by up to " << 100 * pattern.truing.length_error_before << " %";
    diag.warning(Code::OutlineNotTrued, why.str());
  }
  return true;
}

// A seam whose two sides would not sew edge to edge: its lengths, and the piece whose side is
// farther from the model's (where a dart or seam would let it lie flat at the seam's length).
// Both of its panels have patterns, with their figures measured.
std::string describeSeamSides(const SeamFigures& seam, const std::vector<Pattern>& patterns, const std::vector<int>& pattern_of_panel) {
  auto of = [&](int panel) -> const Pattern& { return patterns[static_cast<size_t>(pattern_of_panel[static_cast<size_t>(panel)])]; };
  const bool a_worse = std::abs(seam.length_a_mm - seam.length_3d_mm) >= std::abs(seam.length_b_mm - seam.length_3d_mm);
  const Pattern& worse = of(a_worse ? seam.panel_a : seam.panel_b);
  std::ostringstream text;
  text << std::fixed << std::setprecision(1) << "Seam '" << seam.id << "' is " << seam.length_a_mm << " mm long on "
       << of(seam.panel_a).name << " and " << seam.length_b_mm << " mm on " << of(seam.panel_b).name << " ("
       << seam.length_3d_mm << " mm on the model): the pieces cannot be sewn edge to edge. " << worse.name
       << " is off the model's length along it"
       << (patternDistorted(worse.figures) ? ": a dart or seam where its pattern-distorted warning says lets it lie flat at the seam's length."
                                           : ".");
  return text.str();
}

// A pattern that cannot be cut as one piece, however close its lengths are.
std::string describeOverlap(const std::string& name, const PatternFigures& f) {
  std::string text = name + " cannot be cut as one piece: ";
  if (f.self_overlap) text += "its outline crosses itself";
  if (f.self_overlap && f.flipped_triangles > 0) text += ", and ";
  if (f.flipped_triangles > 0) text += std::to_string(f.flipped_triangles) + " of its triangles are turned over";
  return text + ". Split it with a seam (where its curvature sits, if it is distorted) so each piece lies flat on its own.";
}

}  // namespace

UnfoldResult unfoldModel(const ModelMesh& model, const std::vector<double>& defect, const Sketch* sketch,
                         const std::vector<std::string>* panel_names) {
  const auto t0 = std::chrono::steady_clock::now();
  const TriMesh& m = model.mesh;
  UnfoldResult result;
  std::vector<int> pattern_of_panel;
  std::vector<std::map<int, int>> slot_of_face;  // per pattern: model face -> panel face
  // Each disk is flattened on its own; two workers share them (the machine's two cores), and
  // the results are gathered in panel order, so the patterns do not depend on the schedule.
  struct Job {
    Pattern pattern;
    std::vector<std::array<int, 2>> sewn;
    Diagnostics diag;
    bool flat = false;
  };
  std::vector<Job> jobs;
  std::set<int> disk_cuts;
  for (PanelMesh& panel : cutPanels(model)) {
    Job job;
    const bool named = panel_names && static_cast<size_t>(panel.panel) < panel_names->size();
    job.pattern.name = named ? (*panel_names)[static_cast<size_t>(panel.panel)] : "panel " + std::to_string(panel.panel);
    if (!panel.isDisk()) {
      const std::optional<FragmentedOpening> fragments = fragmentedOpening(model, panel, sketch);
      const DiskCut cut = fragments ? DiskCut{} : diskCut(model, panel);
      PanelMesh opened = cut.model_edges.empty() ? PanelMesh{} : cutPanel(model, panel.panel, cut.model_edges);
      if (fragments) {
        job.diag.error(Code::PanelNotDisk, describeFragmentedOpening(*fragments, job.pattern.name), fragments->border);
      } else if (opened.isDisk()) {
        std::string stroke;
        const std::string why = describeDiskCut(model, panel, cut, job.pattern.name, sketch, stroke);
        job.diag.warning(Code::PanelCut, why, stroke);
        job.diag.warnings.back().panel = panel.panel;
        disk_cuts.insert(cut.model_edges.begin(), cut.model_edges.end());
        panel = std::move(opened);
      } else {
        std::string stroke;
        const std::string why = describeNonDiskPanel(model, panel, defect, job.pattern.name, sketch, stroke);
        job.diag.error(Code::PanelNotDisk, why, stroke);
      }
    }
    if (panel.isDisk()) job.sewn = sewnOutlineEdges(model, panel, sketch, disk_cuts);
    job.pattern.panel = std::move(panel);
    jobs.push_back(std::move(job));
  }
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t j = next++; j < jobs.size(); j = next++)
      if (jobs[j].diag.ok()) jobs[j].flat = flatten(jobs[j].pattern, jobs[j].sewn, jobs[j].diag);
  };
  auto helper = std::async(std::launch::async, work);
  work();
  helper.get();
  for (Job& job : jobs) {
    result.diag.append(job.diag);
    if (!job.flat) {
      pattern_of_panel.push_back(-1);
      continue;
    }
    pattern_of_panel.push_back(static_cast<int>(result.patterns.size()));
    std::map<int, int> slots;
    for (size_t s = 0; s < job.pattern.panel.model_face.size(); ++s) slots[job.pattern.panel.model_face[s]] = static_cast<int>(s);
    slot_of_face.push_back(std::move(slots));
    result.patterns.push_back(std::move(job.pattern));
  }

  // Lines on the patterns and the seams' lengths, edge by edge, on each side.
  std::map<std::string, SeamFigures> seams;
  for (auto e : m.edges()) {
    const EdgeRole role = roleOf(model, e, sketch, disk_cuts);
    if (!role.drawn) continue;
    const double length3 = m.calc_edge_length(e);
    // Side a is the face in the lower-numbered panel (for a seam inside one panel: halfedge 0's).
    const auto f0 = m.face_handle(m.halfedge_handle(e, 0)), f1 = m.face_handle(m.halfedge_handle(e, 1));
    const int first = f0.is_valid() && f1.is_valid() && model.panel(f1) < model.panel(f0) ? 1 : 0;
    for (int side = 0; side < 2; ++side) {
      const auto h = m.halfedge_handle(e, side == 0 ? first : 1 - first);
      const auto f = m.face_handle(h);
      if (!f.is_valid()) continue;
      const int pi = pattern_of_panel[static_cast<size_t>(model.panel(f))];
      if (pi < 0) continue;
      Pattern& pattern = result.patterns[static_cast<size_t>(pi)];
      const int slot = slot_of_face[static_cast<size_t>(pi)].at(f.idx());
      const int a = patternVertex(pattern.panel, slot, m.from_vertex_handle(h).idx());
      const int b = patternVertex(pattern.panel, slot, m.to_vertex_handle(h).idx());
      // A fold is interior to its panel: draw it once, from the first side.
      if (role.kind != PatternLine::Kind::Fold || side == 0)
        pattern.lines.push_back({a, b, role.kind, role.seam, sketch ? model.feature(e).stroke : StrokeRef{}});
      if (role.kind != PatternLine::Kind::Sew) continue;
      SeamFigures& seam = seams[role.seam];
      seam.id = role.seam;
      if (sketch && model.feature(e).valid() && featureId(*sketch, model.feature(e)) == role.seam)
        seam.stroke = strokeAt(*sketch, model.feature(e).stroke).id;
      const double length2 = (pattern.uv.row(a) - pattern.uv.row(b)).norm();
      if (side == 0) {
        seam.panel_a = model.panel(f);
        seam.length_a_mm += length2;
        seam.length_3d_mm += length3;
      } else {
        seam.panel_b = model.panel(f);
        seam.length_b_mm += length2;
      }
    }
  }
  for (auto& [id, seam] : seams) result.seams.push_back(seam);

  // Figures, then the layout (rigid motions only, so the figures stay valid).
  double l2_weight = 0, area_weight = 0, angle_sum = 0;
  int corners = 0;
  result.linf_stretch = result.patterns.empty() ? 1.0 : 0.0;
  for (Pattern& pattern : result.patterns) {
    pattern.figures = measurePattern(pattern.panel.V, pattern.panel.F, pattern.uv, pattern.panel.boundary_loops);
    const PatternFigures& f = pattern.figures;
    l2_weight += f.l2_weight;
    area_weight += f.area_weight;
    angle_sum += f.angle_error_mean_deg * f.corner_count;
    corners += f.corner_count;
    result.linf_stretch = std::max(result.linf_stretch, f.linf_stretch);
    result.angle_error_max_deg = std::max(result.angle_error_max_deg, f.angle_error_max_deg);
    result.worst_area_error = std::max(result.worst_area_error, std::abs(f.area_error));
    result.worst_edge_error_p95 = std::max(result.worst_edge_error_p95, f.edge_error_p95);
    if (patternDistorted(f))
      result.diag.panelWarning(Code::PatternDistorted,
                               describeDistortedPattern(pattern.name, f, curvatureSpots(pattern.panel, sketch)), pattern.panel.panel);
    if (f.self_overlap || f.flipped_triangles > 0)
      result.diag.panelWarning(Code::PatternOverlaps, describeOverlap(pattern.name, f), pattern.panel.panel);
  }
  for (const SeamFigures& seam : result.seams)
    // Both sides flattened (a side on a refused panel has no pattern and no length).
    if (seam.length_a_mm > 0 && seam.length_b_mm > 0 && std::abs(seam.length_a_mm - seam.length_b_mm) > kSeamSidesTolerance_mm)
      result.diag.warning(Code::SeamSidesDiffer, describeSeamSides(seam, result.patterns, pattern_of_panel),
                          seam.stroke);
  result.l2_stretch = area_weight > 0 ? std::sqrt(l2_weight / area_weight) : 1.0;
  result.angle_error_mean_deg = corners > 0 ? angle_sum / corners : 0.0;
  const SheetExtent sheet = layOutPatterns(result.patterns);
  result.sheet_width_mm = sheet.width_mm;
  result.sheet_height_mm = sheet.height_mm;
  result.seconds = secondsSince(t0);
  return result;
}

}  // namespace sf

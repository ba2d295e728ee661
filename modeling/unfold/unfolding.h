// Pipeline stage 4: every panel of the final model (one with several boundary loops first cut on
// to a disk, with a warning: disk_cut) unfolded into a pattern (ABF++, CGAL's
// LSCM as a reported fallback), its outline trued to the 3D lengths, measured (a pattern out of
// the fidelity tolerances is warned about with where to cut), oriented as it sits in the front
// view, and laid out on one sheet. Pattern coordinates are millimetres of material, y up.
#pragma once

#include "diagnostics/diagnostic.h"
#include "mesh/model_mesh.h"
#include "sketch/sketch.h"
#include "unfold/outline_truing.h"
#include "unfold/panel_cut.h"
#include "unfold/pattern_figures.h"

#include <string>
#include <vector>

namespace sf {

// A line drawn on a pattern, between two of its vertices.
struct PatternLine {
  enum class Kind { Cut, Sew, Fold };  // outline not sewn; outline sewn to another panel; fold line
  int a = 0, b = 0;
  Kind kind = Kind::Cut;
  std::string seam;  // Sew: the seam's id (SeamFigures::id)
  StrokeRef stroke;  // the border, seam or fold stroke the edge lies on (invalid: none, or no sketch)
};

struct Pattern {
  std::string name;         // its panel_names entry, else "panel N"
  PanelMesh panel;          // the 3D panel (mm)
  Eigen::MatrixX2d uv;      // its pattern on the sheet (mm)
  std::string method;       // "abf++" or "lscm"
  int newton_iterations = 0;
  double abf_seconds = 0;
  OutlineTruing truing;     // the outline trued to its 3D lengths after the flattening
  PatternFigures figures;
  std::vector<PatternLine> lines;
};

// A sewn edge: the model edges of one seam (or border) stroke between two panels, or for an
// unlabelled model, those between one pair of panels.
struct SeamFigures {
  std::string id;
  std::string stroke;  // the seam stroke's id (empty for a cut the unfolding made): `id` but for a far crease's " (far)"
  int panel_a = 0, panel_b = 0;
  double length_3d_mm = 0, length_a_mm = 0, length_b_mm = 0;
};

struct UnfoldResult {
  std::vector<Pattern> patterns;   // the panels that could be flattened
  std::vector<SeamFigures> seams;
  double sheet_width_mm = 0, sheet_height_mm = 0;  // the layout's extent, patterns from (0, 0)
  double l2_stretch = 1, linf_stretch = 1, angle_error_mean_deg = 0, angle_error_max_deg = 0;
  double worst_area_error = 0, worst_edge_error_p95 = 0;  // largest |fraction| (the report's `fidelity`)
  // Errors: panel-not-disk (a panel with handles or closed, one the disk cut could not open, or one
  // whose opening came out in pieces) and unfold-failed (neither ABF++ nor LSCM flattened it);
  // such a panel has no pattern.
  // Warnings: panel-cut (cut to a disk), unfold-fallback (LSCM), outline-not-trued,
  // pattern-distorted, pattern-overlaps, seam-sides-differ.
  Diagnostics diag;
  double seconds = 0;
};

// model: the final mesh with panel labels; defect: per model vertex D(V) (deg/m^2), used to route
// the seam suggested for a panel that is not a disk; sketch: for stroke ids (may be null);
// panel_names: per panel label, the patterns' names (null: "panel 0", "panel 1", ...). A
// non-null sketch must be the one the model's tags index. Failures are errors in the result's
// diag (the other panels still get patterns); nothing throws on a well-formed model.
UnfoldResult unfoldModel(const ModelMesh& model, const std::vector<double>& defect, const Sketch* sketch,
                         const std::vector<std::string>* panel_names = nullptr);

}  // namespace sf

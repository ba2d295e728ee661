// Pipeline stage 5: the patterns as a workshop cuts them. Each piece gets its cut line (the sew
// line with its allowances, allowance.h), notches to line the pieces up when sewing, its fold
// lines, a grainline and a label; the pieces are laid out on one cutting sheet with room for
// their allowances. Sheet millimetres, y up, as the patterns' uv.
//
// Allowances per outline edge: a seam sewn to another piece takes Material::seam_allowance_mm;
// a seam sewn to its own piece (a dart, a slit) none, so the dart keeps its shape (it is butted);
// a border by its EdgeFinish (raw 0, folded, lasting); a stroke's allowance_mm overrides all of
// these, and either stroke of a pair speaks for both. Without a sketch (an imported model): sewn
// edges the default seam allowance, the rest 0.
//
// Notches: on every sewn seam at both ends and every CuttingOptions::notch_spacing_mm of 3D
// arclength, measured on both sides from the same end (the seam's end at the lower model
// vertex), so a notch pair marks one 3D point; and at each end of a fold line on the outline.
#pragma once

#include "mesh/model_mesh.h"
#include "sketch/sketch.h"
#include "unfold/unfolding.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace sf {

struct CuttingOptions {
  double notch_spacing_mm = 50;  // 3D arclength between a seam's notches
  double notch_depth_mm = 3;
  bool slit_notches = false;     // a cut into the piece instead of a V
};

struct Notch {
  Eigen::Vector2d at;      // on the cut line (sheet mm)
  Eigen::Vector2d inward;  // unit: the notch points this way, into the piece
  std::string seam;        // the seam or fold it marks
  double seam_mm = 0;      // 3D arclength (mm) from the seam's start: equal on both pieces (0 for a fold)
  double along_mm = 0;     // arclength (sheet mm) along this piece's sew line from the seam's start
};

struct CuttingPiece {
  int pattern = 0;  // index into UnfoldResult::patterns
  int panel = 0;    // its panel label
  std::string name;
  int quantity = 1;
  bool mirrored = false;  // one pattern cut as a left and right pair
  std::vector<Eigen::Vector2d> sew_line;  // the outline, closed, counter-clockwise
  std::vector<double> allowance_mm;       // per sew-line edge i -> i + 1
  std::vector<Eigen::Vector2d> cut_line;  // closed, counter-clockwise
  std::vector<std::vector<Eigen::Vector2d>> sewn;  // the sew line where it is not the cut line (allowance > 0)
  std::vector<std::vector<Eigen::Vector2d>> folds;  // fold lines
  std::vector<Notch> notches;
  std::array<Eigen::Vector2d, 2> grainline;  // from tail to head
  std::vector<std::string> label;            // name, size, material, quantity
  Eigen::Vector2d label_at = Eigen::Vector2d::Zero();  // the first line's baseline start
};

struct CuttingSheet {
  CuttingOptions options;
  std::vector<CuttingPiece> pieces;
  double width_mm = 0, height_mm = 0;  // pieces from (0, 0)
  std::string size, material;          // printed on the labels
};

// What a pattern is called and how many are cut: by the sketch's `pieces` (piece_names.h), else
// "panel N" and 1.
struct PieceName {
  std::string name;
  int quantity = 1;       // 0: cut from its mirror image's pattern (pairMirrorImages)
  bool mirrored = false;  // one of a left and right pair
};

// model: the final mesh (world mm); unfolding: its patterns (unfoldModel of that same mesh: the
// patterns' model vertices index it); sketch: for allowances and labels, the one the model's
// stroke references index (PipelineResult::sketch; may be null); names: per panel label
// (namePanels; a panel past its end keeps its pattern's name, 1). Cannot fail: a pattern with
// no outline loop, or named with quantity 0, is left off the sheet.
CuttingSheet buildCuttingSheet(const ModelMesh& model, const UnfoldResult& unfolding, const Sketch* sketch,
                               const std::vector<PieceName>& names, const CuttingOptions& options = {});

// A notch as drawn on the cut line: a V (three points, tip in the middle) or a slit (two).
std::vector<Eigen::Vector2d> notchShape(const Notch& notch, const CuttingOptions& options);

// A pattern's grainline (sheet mm, as its uv): vertical, the front view's up, through the middle
// of its extent and 60 % of its height long.
std::array<Eigen::Vector2d, 2> grainline(const Eigen::MatrixX2d& uv);

}  // namespace sf

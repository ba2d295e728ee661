// The designer's sketch: three orthographic views holding typed strokes (docs/format.md, version 1).
// All coordinates are view-canvas millimetres (u, v), v pointing up; see view_frame.h for the
// mapping to world space.
#pragma once

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace sf {

enum class View { Front = 0, Side = 1, Top = 2 };
inline constexpr std::array<View, 3> kAllViews{View::Front, View::Side, View::Top};

enum class StrokeType { Silhouette, Border, Seam, Fold };

// Which side of a fold contour bulges toward the viewer (docs/format.md, `fold.bulge`).
enum class Bulge { Out, In };

// How a border's edge is finished (docs/format.md, `edge`): it sets the edge's allowance on the
// cutting pattern (raw: none; folded: turned under; lasting: pulled under the last at the sole).
enum class EdgeFinish { Raw, Folded, Lasting };

struct Stroke {
  std::string id;
  StrokeType type = StrokeType::Silhouette;
  bool closed = false;
  std::vector<Eigen::Vector2d> points;  // view (u, v) in mm, in drawing order
  std::string pair;                     // id of the same feature in another view, or empty
  Bulge bulge = Bulge::Out;             // folds only
  EdgeFinish edge = EdgeFinish::Raw;    // borders only
  std::optional<double> allowance_mm;   // borders and seams: overrides the default allowance (mm)
  // Not in the file, set under `symmetry: x` (mirrorForSymmetry): a side-view feature's mirror
  // lies on the model's side away from the viewer, where the stroke it copies lies on the near
  // one; `mirror` is the id of the stroke that is this one's mirror image (empty: itself).
  bool far_side = false;
  std::string mirror;

  // Number of segments: point i to i+1, plus the closing one for a closed stroke.
  int segmentCount() const {
    const int n = static_cast<int>(points.size());
    return closed ? n : n - 1;
  }
  // Segment i goes from point i to point (i+1) mod n.
  Eigen::Vector2d segmentStart(int i) const { return points[i]; }
  Eigen::Vector2d segmentEnd(int i) const { return points[(i + 1) % points.size()]; }
};

// Concept art under a view; it never influences the model.
struct Background {
  std::string image;                            // path relative to the project file's folder
  Eigen::Vector2d origin_mm = Eigen::Vector2d::Zero();  // canvas position of the image's bottom-left corner
  double mm_per_px = 1.0;
  double opacity = 0.5;
};

struct ViewSketch {
  bool present = false;  // the view appears in the file
  std::optional<Background> background;
  std::vector<Stroke> strokes;
};

struct Material {
  double thickness_mm = 1.4;
  double fold_angle_deg = 60.0;
  std::string name;                  // printed on each piece's label
  // Allowances added beyond the sew line on the cutting pattern (mm): each side of a seam, and a
  // border by its EdgeFinish (a raw edge has none).
  double seam_allowance_mm = 6.0;
  double folded_allowance_mm = 5.0;
  double lasting_allowance_mm = 18.0;
  // The geodesic radius (mm) of a fold's region of influence: thicker leather makes wider folds
  // (after Rohmer et al. 2010). Fold initialization bends that much surface on the fold's side;
  // validation asks for room for it.
  double foldRegionRadius_mm() const { return 15.0 * thickness_mm; }
};

// A vertex counts as developable below this angle defect per area (deg/m^2, docs/format.md
// `settings`): the default for a sketch, and for an imported model, which has no settings.
inline constexpr double kDefaultDevelopableThreshold_deg_per_m2 = 5.0;

struct Settings {
  double target_edge_mm = 6.0;
  int max_iterations = 10;
  double developable_threshold_deg_per_m2 = kDefaultDevelopableThreshold_deg_per_m2;
};

// A piece named by the panel visible at `point` (view mm) in `view` (docs/format.md, `pieces`).
struct PieceLabel {
  std::string name;
  View view = View::Side;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  int quantity = 1;  // how many to cut
};

// Allowances are 0 to this (mm): beyond it a value is a typing error, not a design.
inline constexpr double kMaxAllowance_mm = 50.0;

// docs/format.md `symmetry`: none, or mirror-symmetric about the plane x = 0.
enum class Symmetry { None, X };

struct Sketch {
  std::string name;
  Symmetry symmetry = Symmetry::None;
  Material material;
  Settings settings;
  std::string size;                // printed on each piece's label (e.g. "EU 39")
  std::vector<PieceLabel> pieces;
  std::array<ViewSketch, 3> views;

  ViewSketch& view(View v) { return views[static_cast<int>(v)]; }
  const ViewSketch& view(View v) const { return views[static_cast<int>(v)]; }
};

// A stroke addressed by view and index into that view's strokes.
struct StrokeRef {
  View view = View::Front;
  int stroke = -1;
  bool valid() const { return stroke >= 0; }
  friend bool operator==(const StrokeRef& a, const StrokeRef& b) {
    return a.view == b.view && a.stroke == b.stroke;
  }
};

// One segment of a silhouette stroke: the provenance of visual-hull faces.
struct SegmentRef {
  View view = View::Front;
  int stroke = -1;   // index into the view's strokes
  int segment = -1;  // segment index within the stroke (see Stroke::segmentStart)
  bool valid() const { return stroke >= 0 && segment >= 0; }
  friend bool operator==(const SegmentRef& a, const SegmentRef& b) {
    return a.view == b.view && a.stroke == b.stroke && a.segment == b.segment;
  }
};

const char* viewName(View v);        // "front", "side", "top"
const char* strokeTypeName(StrokeType t);
std::optional<View> viewFromName(const std::string& name);
std::optional<StrokeType> strokeTypeFromName(const std::string& name);

// The stroke with this id, searched across all views.
std::optional<StrokeRef> findStroke(const Sketch& sketch, const std::string& id);
const Stroke& strokeAt(const Sketch& sketch, StrokeRef ref);

// Points of one stroke closer than this (mm) are one point: far below what a pen draws, far above
// what exact geometry can tell apart without slivers (a point repeated, or a nanometre off,
// left CGAL's mesher with a zero-length constraint it could not refine).
inline constexpr double kSamePoint_mm = 1e-3;
// The sketch with every stroke's repeated points dropped: each point closer than kSamePoint_mm
// to the last one kept (and, for a closed stroke, a last point on its first).
Sketch withoutRepeatedPoints(Sketch sketch);

}  // namespace sf

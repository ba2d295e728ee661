// Problems found in a sketch or during a run, for the designer: a stable code (report.json),
// a sentence naming the values at fault, and the stroke id or JSON path it concerns.
//
// The one way failure is reported in modeling/ and io/: a function that can fail takes a
// `Diagnostics& diag` and appends what went wrong, and returns its product: a std::optional, a
// bool (a file written) or a result struct that says whether it is usable. An empty product
// always comes with an error in `diag`, or with a warning where the run goes on without it (the
// error map image). The entry points a caller starts from
// (runPipeline, flattenModel, readProject, importAndFlatten) return a result that owns its
// Diagnostics. Nothing is thrown past a header that does not say so, and messages name strokes,
// fields and files, never a CLI flag or a menu: the CLI and the app add their own advice.
// A pure query (findStroke, a curve that may not exist) returns an empty optional without a
// diagnostic; its header says when.
// A precondition a header states (sizes that must agree, one entry per vertex) is a programming
// error, not a failure: builds without NDEBUG check it (diagnostics/expects.h).
#pragma once

#include <string>
#include <vector>

namespace sf {

enum class Code {
  // the file
  NotJson,
  WrongFormat,
  UnsupportedVersion,
  MissingField,
  WrongType,
  BadValue,
  UnsupportedUnits,
  UnknownField,  // warning
  UnknownView,   // warning
  DuplicateId,
  TooFewPoints,
  TooManyPoints,
  NonFiniteCoordinate,
  CoordinateOutOfRange,
  // the sketch
  SilhouetteNotClosed,
  SilhouetteSelfIntersecting,
  SilhouetteZeroArea,
  TooFewSilhouetteViews,
  ViewsDisagree,
  PairUnknown,
  PairSameView,
  PairTypeMismatch,
  PairNotSymmetric,
  PairOnSilhouette,
  FeatureOutsideSilhouette,
  FoldNoRoom,
  MissingBackground,  // warning
  // the pipeline
  HullEmpty,
  HullFailed,
  BorderEnclosesNothing,  // warning
  PairNoOverlap,          // warning
  FeatureMissesModel,     // warning
  SeamSeparatesNothing,   // warning: a seam along an outline whose wall no other view's wall meets
  TessellationFailed,
  MeshQualityRelaxed,  // warning
  TrimRemovedEverything,
  PanelNotDisk,
  PanelCut,  // warning: a panel with several boundary loops cut on to one, so it flattens
  UnfoldFallback,  // warning
  OutlineNotTrued,  // warning
  UnfoldFailed,
  ErrorMapNotRendered,  // warning
  Cancelled,
  TimeBudgetExceeded,
  MemoryBudgetExceeded,
  LoopStopped,  // warning
  ConstraintNotMet,  // warning: a final constraint figure outside the report's tolerance
  PatternDistorted,  // warning: a pattern's area or edge lengths too far from its 3D panel's
  SeamSidesDiffer,   // warning: a seam's two pattern edges differ in length by more than kSeamSidesTolerance_mm
  PatternOverlaps,   // warning: a pattern whose outline crosses itself or whose triangles turn over
  ConditioningSkipped,  // warning: input conditioning would have moved a stroke too far
  // the cutting pattern
  PieceOffModel,        // a `pieces` point on no panel of the model
  PiecesShareAPanel,    // two `pieces` on one panel
  NotSymmetric,         // warning: with `symmetry: x`, an outline whose halves are not mirror images
  // an imported 3D model (sketchfold-cli flatten)
  ModelUnreadable,      // not a mesh file we read, or a broken one (the line is named)
  ModelRepaired,        // warning: what the import repaired (welds, degenerate faces, orientation, splits)
  NonManifoldEdge,      // a panel with an edge of three or more faces is refused
  PanelNotOrientable,   // a panel whose faces cannot be oriented consistently is refused
  Io,
  Internal,
};

// The kebab-case code written to report.json, e.g. "silhouette-not-closed".
const char* codeName(Code code);

struct Diagnostic {
  Code code = Code::Internal;
  std::string message;
  std::string stroke;  // stroke id, when the problem belongs to one
  std::string path;    // JSON pointer into the project file, when known (e.g. "/views/front/strokes/2")
  int panel = -1;      // the panel label, when the problem belongs to a panel
};

// Errors stop the run, but for those about one part that leave the rest standing (a panel that
// cannot be flattened or is refused on import, a `pieces` entry that names no panel); warnings
// are reported and the run goes on. ok(): no error at all.
struct Diagnostics {
  std::vector<Diagnostic> errors;
  std::vector<Diagnostic> warnings;

  void error(Code c, std::string message, std::string stroke = {}, std::string path = {}) {
    errors.push_back({c, std::move(message), std::move(stroke), std::move(path)});
  }
  void warning(Code c, std::string message, std::string stroke = {}, std::string path = {}) {
    warnings.push_back({c, std::move(message), std::move(stroke), std::move(path)});
  }
  void panelWarning(Code c, std::string message, int panel) {
    warnings.push_back({c, std::move(message), {}, {}, panel});
  }
  bool ok() const { return errors.empty(); }
  void append(const Diagnostics& other) {
    errors.insert(errors.end(), other.errors.begin(), other.errors.end());
    warnings.insert(warnings.end(), other.warnings.begin(), other.warnings.end());
  }
};

// The first error's message, for a caller that reports another stage's failure in its own words
// ("" when there is none).
inline std::string firstMessage(const Diagnostics& diag) { return diag.errors.empty() ? std::string() : diag.errors.front().message; }

}  // namespace sf

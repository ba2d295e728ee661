// Beyond the paper: seams and darts that let distorted panels lie flat (the report's
// `suggested_seams`). A panel whose pattern is out of the fidelity tolerances holds curvature a
// flat piece cannot take. Where the panel spans walls of several extrusions of the hull, much of
// it sits on the creases where they meet, and a seam along an outline cuts there
// (suggest/outline_seam_cuts.h): those are tried first on the worst piece, the one that helps most
// kept. Else the curvature sits in a few places (unfold/distortion_hint's spots), and a cut runs
// from such a place along the shortest way, over surface its view sees, to the panel's edge (its
// boundary, a seam, or an earlier cut): a dart when it ends inside the panel, a seam when it
// splits it. Cuts are added one at a time to the worst piece, each measured by cutting the model
// there and unfolding it again, and kept only if the cut model unfolds without an error and its
// pieces' total excess over the tolerances falls by at least 1 %; until every piece is within
// tolerance, no place is left, max_cuts are kept or 3 max_cuts tried.
// Every cut is a seam stroke in the view that sees it (canvas mm), which, added to the sketch,
// gives the same cut (one along an outline is that run of it, closed for the whole outline); a cut no view sees (a box's back corner, behind its front one in
// the front view and edge-on in the side view) is a seam drawn in two views as a pair.
#pragma once

#include "mesh/model_mesh.h"
#include "sketch/sketch.h"
#include "unfold/unfolding.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sf {

struct SuggestedCut {
  std::string id;                       // "auto-seam-1", ... (unique in the sketch)
  View view = View::Front;
  std::vector<Eigen::Vector2d> points;  // the seam stroke, canvas mm, from just past the panel's edge inward
  // The same cut in a second view, when `view` sees it only edge-on or from behind: the two
  // strokes are a pair, and their 3D curve is the cut.
  struct Partner {
    std::string id;
    View view = View::Side;
    std::vector<Eigen::Vector2d> points;
  };
  std::optional<Partner> partner;
  enum class Kind { Dart, Seam } kind = Kind::Dart;
  bool closed = false;                  // a seam along a whole outline (a round end's)
  int panel = 0;                        // the panel it cuts (labels of the model it was found on)
  std::string reason;                   // what it releases and what it gives, for the designer
  std::vector<int> path;                // a dart or seam from the edge: model vertices along it, edge end first
  std::vector<int> edges;               // the model edges it cuts (a seam along an outline: its creases)
};

struct CutSuggestions {
  bool ran = false;
  std::vector<SuggestedCut> cuts;  // in the order they were added
  Sketch sketch;                   // the sketch with the cuts as seam strokes
  ModelMesh model;                 // the model cut along them (panels labelled again)
  UnfoldResult pieces;             // its patterns: the pieces the cuts give
  double seconds = 0;
};

struct SuggestionOptions {
  int max_cuts = 20;  // over the whole model
  std::function<bool()> cancelled;  // polled before each cut is tried; true stops with the cuts so far
};

// model: the final mesh with its panels; unfolding: its patterns; sketch: the one the model's
// tags index (the sketch as modelled); defect: per model vertex D(V) in deg/m^2 (for the
// unfolding's advice). Returns no cuts when every pattern is within tolerance. Cannot fail and
// writes no diagnostic (a tried cut whose unfolding has errors is dropped); ran is always true.
CutSuggestions suggestCuts(const ModelMesh& model, const UnfoldResult& unfolding, const Sketch& sketch,
                           const std::vector<double>& defect, const SuggestionOptions& options = {});

const char* cutKindName(SuggestedCut::Kind kind);  // "dart", "seam"

// The cut as the seam strokes a designer would draw (open, each with its view): one, or a pair.
std::vector<std::pair<View, Stroke>> seamStrokes(const SuggestedCut& cut);
// `sketch` with every cut added as a seam stroke in its view (the view marked present).
Sketch withSuggestedSeams(Sketch sketch, const std::vector<SuggestedCut>& cuts);

}  // namespace sf

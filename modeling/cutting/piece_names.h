// The sketch's `pieces` (docs/format.md): each names the panel visible at its point in its view, and
// says how many to cut.
#pragma once

#include "cutting/cutting_pattern.h"
#include "diagnostics/diagnostic.h"
#include "mesh/model_mesh.h"
#include "sketch/sketch.h"

#include <optional>
#include <utility>
#include <vector>

namespace sf {

// The panel label of the model face (world mm) nearest the viewer along the ray through `point`
// (canvas mm) in `view`; -1 where the ray misses the model (faces seen edge-on do not count).
int panelSeenAt(const ModelMesh& model, View view, const Eigen::Vector2d& point);

// Where a `pieces` entry can point to name `panel`: the view and canvas point (mm) of the panel's
// face that a view sees most squarely, checked with panelSeenAt; nullopt for a panel no view
// sees (all of it hidden behind others, as far as its 64 most squarely seen faces tell).
std::optional<std::pair<View, Eigen::Vector2d>> pieceAnchor(const ModelMesh& model, int panel);

// Per panel label of `model`, its name and quantity: from the piece that names it, else
// "panel N" and 1. A piece whose point is on no panel (Code::PieceOffModel), or on a panel
// another piece already names (Code::PiecesShareAPanel), is an error in `diag` naming the piece
// and its path "/pieces/k"; the other panels keep their names, and nothing throws.
std::vector<PieceName> namePanels(const ModelMesh& model, const Sketch& sketch, Diagnostics& diag);

// With `symmetry: x`: a panel and its mirror image (each one's area-weighted centroid, mirrored
// about x = 0, nearest the other's, their areas within 2 %) are one pattern cut as a pair. The one
// on +x (or the one a piece names) keeps the pattern, quantity doubled and `mirrored`; the other
// takes its name with quantity 0 (cut from its mirror image's pattern, turned over). A panel the
// plane cuts through is its own mirror image and stays one piece. Without `symmetry: x`, names
// are left as they are. `names`: namePanels' result for the same model.
void pairMirrorImages(const ModelMesh& model, const Sketch& sketch, std::vector<PieceName>& names);

// The names alone, as unfoldModel takes them.
std::vector<std::string> panelNames(const std::vector<PieceName>& names);

}  // namespace sf

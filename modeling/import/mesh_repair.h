// An imported model made fit for unfolding (issue: flatten an existing 3D model). From the
// file's polygons to a ModelMesh whose panels are the file's groups, with these repairs, each
// counted for the report:
// - vertices at the same coordinates are welded (an STL has no shared vertices at all). In an
//   indexed file (OBJ, PLY, OFF) two faces of one panel that only meet through welded copies
//   stay apart there: the file cut the panel along that edge, and the cut is kept;
// - polygons are triangulated (fans); faces with a repeated corner or no area are removed, as
//   are faces listed twice;
// - faces are turned to agree with their neighbours (a closed part then faces outward);
// - a vertex where separate fans of faces meet is split, one copy per fan;
// - a panel of several connected pieces becomes one panel per piece.
// A panel with an edge shared by three or more faces, or whose faces cannot be oriented
// consistently, is refused with an error naming it; the other panels go on.
//
// The edges between two panels (and the cuts inside one) become seam features of a sketch
// made for the model: one seam stroke per pair of panels, id "<panel a> | <panel b>", and one
// per cut panel, id "cut in <panel>". World mm throughout.
#pragma once

#include "diagnostics/diagnostic.h"
#include "import/mesh_soup.h"
#include "mesh/model_mesh.h"
#include "sketch/sketch.h"

#include <optional>
#include <string>
#include <vector>

namespace sf {

struct ImportRepairs {
  int welded_vertices = 0;           // vertex copies merged into another
  int triangulated_polygons = 0;     // faces with more than three corners
  int degenerate_faces_removed = 0;  // a repeated corner, or no area
  int duplicate_faces_removed = 0;
  int flipped_faces = 0;             // turned to agree with their neighbours
  int split_vertices = 0;            // extra copies made where separate fans met
  int split_panels = 0;              // panels of several pieces (each adds pieces - 1 panels)
  int cut_edges = 0;                 // edges kept apart inside a panel
  std::vector<std::string> refused_panels;
};

struct ImportedModel {
  ModelMesh model;                       // ModelMesh::panel: index into panel_names
  Sketch sketch;                         // the seam strokes the model's feature tags refer to
  std::vector<std::string> panel_names;  // per panel label
  ImportRepairs repairs;
};

// `soup` as readMeshFile gives it (every index in range). Refused panels are errors in diag
// (Code::NonManifoldEdge, Code::PanelNotOrientable) and the rest is still returned; what was
// repaired is one Code::ModelRepaired warning. nullopt with a Code::ModelUnreadable error when no
// panel is left, or with Code::Internal if a repaired face cannot be added. Never throws.
std::optional<ImportedModel> repairMesh(const MeshSoup& soup, Diagnostics& diag);

}  // namespace sf

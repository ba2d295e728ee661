// What to tell the designer about a panel that is not a topological disk: where to add a seam.
#pragma once

#include "mesh/model_mesh.h"
#include "sketch/sketch.h"
#include "unfold/disk_cut.h"
#include "unfold/panel_cut.h"

#include <optional>
#include <string>
#include <vector>

namespace sf {

// A sentence naming the panel, its topology, and a seam to add: from one boundary to another
// (or, on a closed panel, from its worst point to the farthest one) along the shortest path
// on the panel through its vertex of highest D(V), each boundary named by the strokes it runs
// along (sketch may be null); a closed panel also names the borders that do not open it.
// Coordinates in world mm. defect: per model vertex D(V) (deg/m^2). `stroke` gets the first
// stroke named (empty when none is). `sketch` must be the one the model's tags index.
std::string describeNonDiskPanel(const ModelMesh& model, const PanelMesh& panel, const std::vector<double>& defect,
                                 const std::string& name, const Sketch* sketch, std::string& stroke);

// A border stroke two or more of the panel's boundary loops run along, loops along borders
// only: the opening it draws came out in pieces (the hull trimmed in patches along it), which a
// disk cut would join with bridges across the opening. Its id and the number of such holes;
// nullopt when there is none (always without a sketch, which names the borders).
struct FragmentedOpening {
  std::string border;
  int holes = 0;
};
std::optional<FragmentedOpening> fragmentedOpening(const ModelMesh& model, const PanelMesh& panel, const Sketch* sketch);
// The sentence for it, naming the panel and the border.
std::string describeFragmentedOpening(const FragmentedOpening& fragments, const std::string& name);

// What a disk cut of `panel` (before the cut) did, in a sentence naming the strokes along its
// boundary loops (seams first; sketch may be null), the cut's ends (world mm) and lengths, and
// how to place it oneself; `stroke` gets the first stroke named.
std::string describeDiskCut(const ModelMesh& model, const PanelMesh& panel, const DiskCut& cut, const std::string& name,
                            const Sketch* sketch, std::string& stroke);

}  // namespace sf

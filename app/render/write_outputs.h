// Every output file of a run into one folder (docs/report.md): model.obj, model.ply,
// model.vtp, patterns.svg, patterns.pdf (the diagnostic sheet), cutting.svg, cutting.pdf,
// cutting-a4.pdf, cutting-letter.pdf, patterns.dxf (the cutting sheet), errormap.png. report.json is written by
// the caller, last, so it can list what happened here.
#pragma once

#include "cutting/cutting_pattern.h"
#include "diagnostics/diagnostic.h"
#include "mesh/model_mesh.h"
#include "unfold/unfolding.h"

#include <string>
#include <vector>

namespace sf::render {

struct RunOutputs {
  const ModelMesh* model = nullptr;
  const Sketch* sketch = nullptr;
  const std::vector<double>* defect = nullptr;  // D(V) per model vertex (deg/m^2)
  const UnfoldResult* unfolding = nullptr;
  const CuttingSheet* cutting = nullptr;
  double threshold = kDefaultDevelopableThreshold_deg_per_m2;  // developable_threshold_deg_per_m2
  bool render_errormap = true;  // false when no display could be found (no_render_reason says why)
  std::string no_render_reason;
};

// Returns false on the first file that cannot be written (a Code::Io error in diag); a missing
// error map is a warning (Code::ErrorMapNotRendered).
bool writeRunOutputs(const RunOutputs& run, const std::string& out_dir, Diagnostics& diag);

}  // namespace sf::render

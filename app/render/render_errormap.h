// errormap.png: the model rendered offscreen with VTK, coloured by D(V) on the pattern sheet's
// colour scale (io/pattern_sheet.h), with a scalar bar, seen from the front-left and above.
// Debian's VTK renders through X only: the caller makes sure a display can be opened
// (app/cli/headless_display.h) and this function refuses to start VTK when none can, because
// VTK aborts the process in that case.
#pragma once

#include "diagnostics/diagnostic.h"
#include "mesh/model_mesh.h"

#include <string>
#include <vector>

namespace sf::render {

// True when an X display can be opened (DISPLAY set and the server answers).
bool displayAvailable();

// False, with a Code::ErrorMapNotRendered warning in `diag`, when no display can be opened or the
// PNG cannot be written: the map shows the model, the patterns do not depend on it.
bool renderErrorMap(const ModelMesh& model, const Sketch& sketch, const std::vector<double>& defect_deg_per_m2,
                    double threshold, const std::string& path, Diagnostics& diag);

}  // namespace sf::render

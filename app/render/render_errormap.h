// errormap.png: the model rendered offscreen with VTK, coloured by D(V) on the pattern sheet's
// colour scale (io/pattern_sheet.h), with a scalar bar, seen from the front-left and above.
// Debian's VTK renders through X only: the caller makes sure a display can be opened
// (app/cli/headless_display.h) and this function refuses to start VTK when none can, because
// VTK aborts the process in that case.
#pragma once

#include "mesh/model_mesh.h"

#include <string>
#include <vector>

namespace sf::render {

// True when an X display can be opened (DISPLAY set and the server answers).
bool displayAvailable();

bool renderErrorMap(const ModelMesh& model, const Sketch& sketch, const std::vector<double>& defect_deg_per_m2,
                    double threshold, const std::string& path, std::string& error);

}  // namespace sf::render

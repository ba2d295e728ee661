// The error-map scene: the model (VTK poly data with `defect_deg_per_m2`, see write_vtp.h)
// coloured by D(V) on the pattern sheet's colour scale, a scalar bar, a white background and a
// camera from the front-left and above. Shared by errormap.png and the application's 3D view.
#pragma once

#include <vtkPolyData.h>
#include <vtkRenderer.h>

namespace sf::render {

void addErrorMapScene(vtkRenderer* renderer, vtkPolyData* poly, double threshold);

}  // namespace sf::render

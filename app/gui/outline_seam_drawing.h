// How a canvas shows a seam drawn along its view's outline (sketch/outline_seams.h): a little
// inside the outline, so that both lines stay visible, with a label saying which walls it cuts
// apart. Canvas millimetres.
#pragma once

#include "sketch/sketch.h"

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace sf::gui {

// Points (a seam's) on the view's outline (within kSeamOnOutline_mm) each moved `inset_mm` toward
// the inside of its silhouettes, along the normal of the outline segment nearest it; the others
// as they are.
std::vector<Eigen::Vector2d> insetIntoOutlines(const Sketch& sketch, View view, const std::vector<Eigen::Vector2d>& points, double inset_mm);

// "cuts this outline's wall from the side and top views' walls": the walls a seam along `view`'s
// outline separates.
QString outlineSeamLabel(const Sketch& sketch, View view);

}  // namespace sf::gui

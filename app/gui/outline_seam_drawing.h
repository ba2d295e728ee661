// How a canvas shows a seam drawn along its view's outline (sketch/outline_seams.h): a little
// inside the outline, so that both lines stay visible, with a label saying which walls it cuts
// apart. Canvas millimetres.
#pragma once

#include "sketch/sketch.h"

#include <Eigen/Core>
#include <QString>

#include <set>
#include <string>
#include <vector>

namespace sf::gui {

// Points (a seam's) on the view's outline (within kSeamOnOutline_mm) each moved `inset_mm` toward
// the inside of its silhouettes, along the normal of the outline segment nearest it; the others
// as they are.
std::vector<Eigen::Vector2d> insetIntoOutlines(const Sketch& sketch, View view, const std::vector<Eigen::Vector2d>& points, double inset_mm);

// "cuts this outline's wall from the side and top views' walls": the views whose walls a seam
// along `view`'s outline can separate its run's wall from.
QString outlineSeamLabel(const Sketch& sketch, View view);

// Where the label of a seam along the outline goes (canvas mm): `inset_mm` inside the outline
// at the middle of `seam` (on the outline, as in the sketch).
Eigen::Vector2d outlineSeamLabelPoint(const Sketch& sketch, View view, const Stroke& seam, double inset_mm);

// The ids of `view`'s seams that run along its outline (sketch/outline_seams.h).
std::set<std::string> outlineSeamIds(const Sketch& sketch, View view);

}  // namespace sf::gui

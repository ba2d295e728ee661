// The pattern sheet as drawing primitives, shared by the SVG and PDF writers so both show the
// same thing: error-map fills, cut/sew/fold lines, grainlines, labels, a 100 mm scale bar and
// the colour legend. Sheet millimetres, y up, origin at the sheet's lower left corner.
#pragma once

#include "unfold/unfolding.h"

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace sf::io {

using Rgb = std::array<unsigned char, 3>;

struct SheetPolyline {
  enum class Style { Cut, Sew, Fold, Grain, Bar, Notch };
  std::vector<Eigen::Vector2d> points;
  Style style = Style::Cut;
  bool closed = false;
  std::string piece;  // the pattern's name, for outlines
};

struct SheetTriangle {
  std::array<Eigen::Vector2d, 3> corners;
  Rgb fill{};
};

struct SheetText {
  Eigen::Vector2d at;  // baseline start
  double height_mm = 5;
  std::string text;
};

struct PatternSheet {
  std::string title = "sketchfold patterns, 1:1, millimetres";
  double width_mm = 0, height_mm = 0;
  std::vector<SheetTriangle> fills;
  std::vector<SheetPolyline> lines;
  std::vector<SheetText> texts;
};

inline constexpr double kScaleBarMm = 100;

// A 100 mm scale bar with 10 mm ticks, its left end at `at`, and its caption under it.
void addScaleBar(const Eigen::Vector2d& at, PatternSheet& sheet);
// Where its name is written: just above its extent's top left corner.
Eigen::Vector2d labelPosition(const Pattern& pattern);

// The error-map colour of D(V) (deg/m^2) against the developability threshold: green at or
// below it, through yellow to red at 10^5 times it (log scale).
Rgb errorColour(double defect_deg_per_m2, double threshold);

// defect: per model vertex D(V); each pattern triangle is filled by the mean of its corners.
PatternSheet buildPatternSheet(const UnfoldResult& unfolding, const std::vector<double>& defect, double threshold);

}  // namespace sf::io

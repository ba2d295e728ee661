#include "io/pattern_sheet.h"

#include "cutting/cutting_pattern.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sf::io {
namespace {

constexpr double kFooterMm = 40;          // below the patterns: scale bar and legend
constexpr double kLegendDecades = 5;      // the colour ramp spans threshold .. threshold * 10^5

Rgb mix(const Rgb& a, const Rgb& b, double t) {
  Rgb c;
  for (int k = 0; k < 3; ++k) c[static_cast<size_t>(k)] = static_cast<unsigned char>(std::lround(a[static_cast<size_t>(k)] + t * (b[static_cast<size_t>(k)] - a[static_cast<size_t>(k)])));
  return c;
}

std::string formatValue(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

void addPattern(const Pattern& p, const std::vector<double>& defect, double threshold, const Eigen::Vector2d& shift,
                PatternSheet& sheet) {
  auto at = [&](int v) { return Eigen::Vector2d(p.uv.row(v).transpose() + shift); };
  for (Eigen::Index f = 0; f < p.panel.F.rows(); ++f) {
    double d = 0;
    for (int k = 0; k < 3; ++k) d += defect[static_cast<size_t>(p.panel.model_vertex[static_cast<size_t>(p.panel.F(f, k))])] / 3;
    sheet.fills.push_back({{at(p.panel.F(f, 0)), at(p.panel.F(f, 1)), at(p.panel.F(f, 2))}, errorColour(d, threshold)});
  }
  for (const auto& loop : p.panel.boundary_loops) {
    SheetPolyline outline{{}, SheetPolyline::Style::Cut, true, p.name};
    for (int v : loop) outline.points.push_back(at(v));
    sheet.lines.push_back(std::move(outline));
  }
  for (const PatternLine& l : p.lines) {
    if (l.kind == PatternLine::Kind::Cut) continue;  // drawn by the outline
    sheet.lines.push_back({{at(l.a), at(l.b)}, l.kind == PatternLine::Kind::Sew ? SheetPolyline::Style::Sew : SheetPolyline::Style::Fold, false, p.name});
  }
  const auto grain = grainline(p.uv);
  sheet.lines.push_back({{grain[0] + shift, grain[1] + shift}, SheetPolyline::Style::Grain, false, p.name});
  // The label says how far the piece is from its surface, unscaled (docs/report.md's area_error).
  char fidelity[48];
  std::snprintf(fidelity, sizeof fidelity, "   area %+.1f %%%s", 100 * p.figures.area_error, patternDistorted(p.figures) ? " (distorted)" : "");
  sheet.texts.push_back({labelPosition(p) + shift, 5, p.name + fidelity});
}

void addScaleBarAndLegend(double threshold, PatternSheet& sheet) {
  const double y = 12;
  const double x0 = 20;
  addScaleBar({x0, y}, sheet);
  // Legend: a ramp of D(V) from the threshold to threshold * 10^5, log scale.
  const double lx = x0 + kScaleBarMm + 30, lw = 120, lh = 6;
  const int steps = 50;
  for (int k = 0; k < steps; ++k) {
    const double a = lx + lw * k / steps, b = lx + lw * (k + 1) / steps;
    const double value = threshold * std::pow(10.0, kLegendDecades * (k + 0.5) / steps);
    const Rgb c = errorColour(value, threshold);
    sheet.fills.push_back({{Eigen::Vector2d(a, y), Eigen::Vector2d(b, y), Eigen::Vector2d(b, y + lh)}, c});
    sheet.fills.push_back({{Eigen::Vector2d(a, y), Eigen::Vector2d(b, y + lh), Eigen::Vector2d(a, y + lh)}, c});
  }
  for (int d = 0; d <= kLegendDecades; ++d)
    sheet.texts.push_back({{lx + lw * d / kLegendDecades - 2, y - 6}, 3, formatValue(threshold * std::pow(10.0, d))});
  sheet.texts.push_back({{lx, y + lh + 3}, 4, "developability error D(V), deg/m2 (green: developable)"});
}

}  // namespace

void addScaleBar(const Eigen::Vector2d& at, PatternSheet& sheet) {
  const double x0 = at.x(), y = at.y();
  sheet.lines.push_back({{{x0, y}, {x0 + kScaleBarMm, y}}, SheetPolyline::Style::Bar, false, {}});
  for (int k = 0; k <= 10; ++k) {
    const double x = x0 + k * kScaleBarMm / 10, tick = k % 5 == 0 ? 4 : 2;
    sheet.lines.push_back({{{x, y}, {x, y + tick}}, SheetPolyline::Style::Bar, false, {}});
  }
  sheet.texts.push_back({{x0, y - 7}, 4, "100 mm at 1:1 - check with a ruler"});
}

Eigen::Vector2d labelPosition(const Pattern& p) {
  return {p.uv.col(0).minCoeff(), p.uv.col(1).maxCoeff() + 4};
}

Rgb errorColour(double defect, double threshold) {
  static const Rgb green{120, 200, 120}, yellow{250, 225, 90}, red{215, 50, 40};
  if (!(defect > threshold)) return green;
  const double t = std::clamp(std::log10(defect / threshold) / kLegendDecades, 0.0, 1.0);
  return t < 0.5 ? mix(green, yellow, 2 * t) : mix(yellow, red, 2 * t - 1);
}

PatternSheet buildPatternSheet(const UnfoldResult& u, const std::vector<double>& defect, double threshold) {
  PatternSheet sheet;
  sheet.width_mm = std::max(u.sheet_width_mm, 320.0);  // wide enough for the footer
  sheet.height_mm = u.sheet_height_mm + kFooterMm;
  const Eigen::Vector2d shift(0, kFooterMm);
  for (const Pattern& p : u.patterns) addPattern(p, defect, threshold, shift, sheet);
  addScaleBarAndLegend(threshold, sheet);
  return sheet;
}

}  // namespace sf::io

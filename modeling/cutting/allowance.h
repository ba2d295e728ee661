// The cut line of a piece: its sew line with every edge pushed out by that edge's allowance.
//
// Each edge with an allowance w > 0 adds the strip [a, b, b + n w, a + n w] (n its outward unit
// normal); each convex corner adds its mitre, the quadrilateral out to where the two offset
// lines meet, cut square where that point would lie more than twice the wider allowance from
// the corner. The cut region is the union of the piece and these (Clipper), so it never overlaps
// itself, and a concave corner (a dart's mouth, a slit) keeps the shape its edges give it: an
// edge with no allowance is cut on its sew line. Pattern millimetres.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace sf {

// How far a mitre may reach from its corner, in units of the wider of its two allowances.
inline constexpr double kMitreLimit = 2.0;

// sew: the piece's outline, counter-clockwise, not repeating its first point; allowance_mm[i]:
// the allowance of edge sew[i] -> sew[i + 1] (>= 0; one per edge, sew.size() of them). Returns
// the cut line, counter-clockwise, its points on Clipper's grid of 1e-4 mm. Cannot fail: with
// fewer than three points, no allowance above 0, or an empty union, `sew` comes back as it is.
std::vector<Eigen::Vector2d> cutOutline(const std::vector<Eigen::Vector2d>& sew, const std::vector<double>& allowance_mm);

// Twice the signed area of a closed polygon (mm^2 for mm; counter-clockwise positive).
double twiceSignedArea(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace sf

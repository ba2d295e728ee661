// Analytic test surfaces as triangle meshes: a parameter grid (s, t) in [0, 1]^2, its interior
// points jittered so the triangulation is irregular, mapped by a function to 3D (mm).
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <random>

namespace sf::test {

struct GridMesh {
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
};

inline GridMesh gridMesh(int nx, int ny, const std::function<Eigen::Vector3d(double, double)>& map, double jitter = 0.3,
                         unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  GridMesh g;
  g.V.resize((nx + 1) * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      double s = i, t = j;
      if (i > 0 && i < nx) s += offset(rng);
      if (j > 0 && j < ny) t += offset(rng);
      g.V.row(j * (nx + 1) + i) = map(s / nx, t / ny).transpose();
    }
  g.F.resize(2 * nx * ny, 3);
  int f = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
      if ((i + j) % 2 == 0) g.F.row(f++) << a, b, d, g.F.row(f++) << a, d, c;
      else g.F.row(f++) << a, b, c, g.F.row(f++) << b, d, c;
    }
  return g;
}

// A cylinder of radius r and height h (mm) cut open along one ruling: a polygon of nx sides.
inline GridMesh openCylinder(double r, double h, int nx, int ny) {
  // Columns stay on the polygon's corners (the jitter, under half a column, is rounded away), so
  // every triangle lies in one flat side: the mesh is exactly developable.
  return gridMesh(nx, ny, [&](double s, double t) {
    const double a = 2 * M_PI * std::round(s * nx) / nx;
    return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), h * t);
  });
}

// The part of a sphere of radius r (mm) above the square [-extent, extent]^2 (extent < r / sqrt 2).
inline GridMesh sphereCap(double r, double extent, int n) {
  return gridMesh(n, n, [&](double s, double t) {
    const double x = (2 * s - 1) * extent, y = (2 * t - 1) * extent;
    return Eigen::Vector3d(x, y, std::sqrt(r * r - x * x - y * y));
  });
}

}  // namespace sf::test

// Benchmark of `flatten` on model files: for each, faces, ABF++ time, Newton iterations, angle
// error (3D corner angles against pattern angles, degrees), flipped triangles and L2 stretch, all
// read from the report flatten writes, so the same figures can be taken from an outside run of
// `sketchfold-cli flatten` and compared with other flatteners on the same files.
//   build/bin/bench_flatten [MODEL.obj ...]
// Without files it writes its own into a temporary folder: a cut cylinder and a cut cone
// (developable: the angle error should be rounding) and spherical caps of 2k, 10k and 50k faces
// (not developable). ctest runs it without files.
#include "io/import_model.h"
#include "io/write_report.h"
#include "support/grid_meshes.h"
#include "pipeline/memory_use.h"

#include <QTemporaryDir>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace sf;

namespace {

std::string writeObj(const QTemporaryDir& dir, const std::string& name, const test::GridMesh& g) {
  const std::string path = dir.filePath(QString::fromStdString(name)).toStdString();
  std::ofstream out(path);
  out.precision(17);
  for (Eigen::Index v = 0; v < g.V.rows(); ++v) out << "v " << g.V.row(v) << "\n";
  for (Eigen::Index f = 0; f < g.F.rows(); ++f) out << "f " << g.F(f, 0) + 1 << " " << g.F(f, 1) + 1 << " " << g.F(f, 2) + 1 << "\n";
  return path;
}

std::vector<std::string> defaultModels(const QTemporaryDir& dir) {
  std::vector<std::string> files;
  files.push_back(writeObj(dir, "cylinder.obj", test::gridMesh(48, 20, [](double s, double t) {
    return Eigen::Vector3d(40 * std::cos(2 * M_PI * s), 40 * std::sin(2 * M_PI * s), 100 * t);  // cut where s = 0 meets s = 1
  })));
  files.push_back(writeObj(dir, "cone.obj", test::gridMesh(48, 20, [](double s, double t) {
    const double r = 20 + 30 * t;
    return Eigen::Vector3d(r * std::cos(1.5 * M_PI * s), r * std::sin(1.5 * M_PI * s), 80 * t);
  })));
  for (int n : {32, 71, 158}) {  // 2n^2 faces: about 2k, 10k and 50k
    files.push_back(writeObj(dir, "cap-" + std::to_string(2 * n * n) + ".obj", test::gridMesh(n, n, [](double s, double t) {
      const double x = 120 * (s - 0.5), y = 120 * (t - 0.5);
      return Eigen::Vector3d(x, y, std::sqrt(100.0 * 100.0 - x * x - y * y));
    })));
  }
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  sf::keepFreedMemoryForReuse();
  QTemporaryDir dir;
  std::vector<std::string> files(argv + 1, argv + argc);
  if (files.empty()) files = defaultModels(dir);
  std::printf("%-16s %8s %9s %7s %10s %9s %6s %9s\n", "model", "faces", "abf_ms", "newton", "mean_deg", "max_deg", "flips", "l2");
  int failures = 0;
  for (const std::string& file : files) {
    const io::ImportedFlattening run = io::importAndFlatten(file, FlattenOptions{});
    const auto report = io::flattenReportJson(run.diag, run.imported ? &*run.imported : nullptr, &run.result,
                                              kDefaultDevelopableThreshold_deg_per_m2);
    const std::string name = file.substr(file.find_last_of('/') + 1);
    if (!report.contains("patterns")) {
      std::printf("%-16s not flattened: %s\n", name.c_str(), report["errors"].dump().c_str());
      ++failures;
      continue;
    }
    long faces = 0, flips = 0;
    double seconds = 0;
    int newton = 0;
    for (const auto& p : report["patterns"]) {
      faces += p["faces"].get<long>();
      flips += p["flipped_triangles"].get<long>();
      seconds += p["flatten_s"].get<double>();
      newton = std::max(newton, p["newton_iterations"].get<int>());
    }
    std::printf("%-16s %8ld %9.1f %7d %10.4f %9.3f %6ld %9.5f\n", name.c_str(), faces, 1e3 * seconds, newton, report["angle_error_deg"]["mean"].get<double>(),
                report["angle_error_deg"]["max"].get<double>(), flips, report["stretch"]["l2"].get<double>());
  }
  return failures == 0 ? 0 : 1;
}

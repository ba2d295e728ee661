// libFuzzer target: small random sketches through the whole pipeline (tests/fuzz/README.md).
// The bytes choose, per view, a star-shaped silhouette (3 to 12 points, so that most are valid)
// and up to two features of any type, sometimes paired across views, plus the mesh size and the
// iteration count. A sketch validateSketch rejects stops there, as in the CLI. The pipeline must
// not crash or hang (a 20 s budget per input, far above a normal run of these sizes), and a model
// it returns must have finite coordinates. With SKETCHFOLD_FUZZ_WRITE=FILE.sfold set, the sketch of
// the input is written there instead (to keep a finding as a regression project).
#include "io/project_file.h"
#include "pipeline/pipeline.h"
#include "sketch/validate_sketch.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

namespace {

class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  int next() { return at_ < size_ ? data_[at_++] : 0; }
  double in(double lo, double hi) { return lo + (hi - lo) * next() / 255.0; }

 private:
  const uint8_t* data_;
  size_t size_, at_ = 0;
};

sf::Sketch sketchFrom(Bytes& b) {
  using namespace sf;
  Sketch s;
  s.settings.target_edge_mm = b.in(8, 20);
  s.settings.max_iterations = b.next() % 4;
  s.material.thickness_mm = b.in(0.5, 3);
  s.material.fold_angle_deg = b.in(10, 80);
  const char* prefix[3] = {"f", "s", "t"};
  for (View v : kAllViews) {
    ViewSketch& view = s.view(v);
    view.present = true;
    if (b.next() % 5 == 0) continue;  // a view without strokes
    Stroke sil;
    sil.id = std::string(prefix[static_cast<int>(v)]) + "-sil";
    sil.closed = true;
    const int n = 3 + b.next() % 10;
    const Eigen::Vector2d centre(b.in(-20, 20), b.in(-20, 20));
    for (int i = 0; i < n; ++i) {
      const double angle = 2 * M_PI * i / n, r = b.in(15, 80);
      sil.points.push_back(centre + r * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
    view.strokes.push_back(sil);
    const int features = b.next() % 3;
    for (int k = 0; k < features; ++k) {
      Stroke f;
      f.type = static_cast<StrokeType>(1 + b.next() % 3);
      f.id = std::string(prefix[static_cast<int>(v)]) + "-feature-" + std::to_string(k);
      f.bulge = b.next() % 2 ? Bulge::Out : Bulge::In;
      const int m = 2 + b.next() % 4;
      for (int i = 0; i < m; ++i) f.points.emplace_back(b.in(-100, 100), b.in(-100, 100));
      view.strokes.push_back(f);
    }
  }
  // Sometimes a front feature paired with the side feature of the same type.
  if (b.next() % 3 == 0)
    for (Stroke& f : s.view(View::Front).strokes)
      for (Stroke& g : s.view(View::Side).strokes)
        if (f.type != StrokeType::Silhouette && f.type == g.type && f.pair.empty() && g.pair.empty()) {
          f.pair = g.id;
          g.pair = f.id;
        }
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes bytes(data, size);
  const sf::Sketch sketch = sketchFrom(bytes);
  if (const char* path = std::getenv("SKETCHFOLD_FUZZ_WRITE")) {
    sf::io::Project project;
    project.sketch = sketch;
    std::ofstream(path) << sf::io::serializeProject(project);
    return 0;
  }
  sf::Diagnostics diag;
  if (!sf::validateSketch(sketch, diag)) return 0;
  sf::PipelineOptions options;
  options.threads = 1;
  options.time_budget_s = 20;
  const sf::PipelineResult r = sf::runPipeline(sketch, options);
  if (r.ok)
    for (auto v : r.model.mesh.vertices()) {
      const auto p = r.model.mesh.point(v);
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) std::abort();
    }
  return 0;
}

// sketchfold-concept-art: renders each view's strokes as a pencil drawing into the background
// image the project names (origin and scale from the project), so the examples carry concept art
// drawn from their own sketch.
#include "io/project_file.h"

#include <QColor>
#include <QImage>
#include <QPainter>
#include <QPainterPath>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>

namespace {

using namespace sf;

constexpr double kMarginMm = 20.0;

// A slow random wobble (mm) along a stroke, as a hand's pencil drifts.
std::vector<Eigen::Vector2d> wobble(const std::vector<Eigen::Vector2d>& pts, std::mt19937& rng, double amplitude_mm) {
  std::normal_distribution<double> step(0.0, amplitude_mm * 0.35);
  Eigen::Vector2d drift = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : pts) {
    drift = 0.8 * drift + Eigen::Vector2d(step(rng), step(rng));
    out.push_back(p + drift);
  }
  return out;
}

void drawPencil(QPainter& painter, const Stroke& s, const std::function<QPointF(const Eigen::Vector2d&)>& toPx,
                std::mt19937& rng, double px_per_mm) {
  const bool outline = s.type == StrokeType::Silhouette;
  std::vector<Eigen::Vector2d> pts = s.points;
  if (s.closed) pts.push_back(pts.front());
  if (!s.closed && pts.size() >= 2) {  // pencil lines overshoot their ends a little
    const Eigen::Vector2d a = (pts[0] - pts[1]).normalized(), b = (pts.back() - pts[pts.size() - 2]).normalized();
    pts.insert(pts.begin(), pts.front() + 3.0 * a);
    pts.push_back(pts.back() + 3.0 * b);
  }
  const int passes = outline ? 4 : 2;
  for (int pass = 0; pass < passes; ++pass) {
    const auto w = wobble(pts, rng, outline ? 0.8 : 0.5);
    QPainterPath path(toPx(w[0]));
    for (size_t i = 1; i < w.size(); ++i) path.lineTo(toPx(w[i]));
    QColor graphite(55, 55, 62, outline ? 120 : 70);
    painter.setPen(QPen(graphite, std::max(1.0, (outline ? 0.45 : 0.3) * px_per_mm), Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.drawPath(path);
  }
}

bool render(const Sketch& sketch, View v, const std::filesystem::path& file) {
  const ViewSketch& vs = sketch.view(v);
  const Background& bg = *vs.background;
  Eigen::Vector2d hi = bg.origin_mm;
  for (const Stroke& s : vs.strokes)
    for (const auto& p : s.points) hi = hi.cwiseMax(p);
  hi += Eigen::Vector2d::Constant(kMarginMm);
  const double px_per_mm = 1.0 / bg.mm_per_px;
  const int width = static_cast<int>(std::ceil((hi.x() - bg.origin_mm.x()) * px_per_mm));
  const int height = static_cast<int>(std::ceil((hi.y() - bg.origin_mm.y()) * px_per_mm));
  QImage image(width, height, QImage::Format_RGB32);
  image.fill(QColor(248, 245, 236));
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  std::mt19937 rng(1234 + static_cast<int>(v));
  // Paper grain.
  std::uniform_int_distribution<int> grain(-6, 6), xs(0, width - 1), ys(0, height - 1);
  for (int i = 0; i < width * height / 12; ++i) {
    const int g = 238 + grain(rng);
    image.setPixelColor(xs(rng), ys(rng), QColor(g, g - 2, g - 10));
  }
  // Canvas v points up; image rows go down.
  auto toPx = [&](const Eigen::Vector2d& p) {
    return QPointF((p.x() - bg.origin_mm.x()) * px_per_mm, height - (p.y() - bg.origin_mm.y()) * px_per_mm);
  };
  for (const Stroke& s : vs.strokes) drawPencil(painter, s, toPx, rng, px_per_mm);
  painter.end();
  std::filesystem::create_directories(file.parent_path());
  return image.save(QString::fromStdString(file.string()), "PNG");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: sketchfold-concept-art PROJECT.sfold\n";
    return 2;
  }
  const io::LoadResult load = io::readProject(argv[1]);
  if (!load.project) {
    for (const auto& e : load.diag.errors) std::cerr << "error: " << e.message << "\n";
    return 2;
  }
  const auto folder = std::filesystem::path(argv[1]).parent_path();
  for (View v : kAllViews) {
    const auto& bg = load.project->sketch.view(v).background;
    if (!bg) continue;
    const auto file = folder / bg->image;
    if (!render(load.project->sketch, v, file)) {
      std::cerr << "error: cannot write " << file << "\n";
      return 1;
    }
    std::cout << "wrote " << file.string() << "\n";
  }
  return 0;
}

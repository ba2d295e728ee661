#include "sketch/sketch.h"

namespace sf {

const char* viewName(View v) {
  switch (v) {
    case View::Front: return "front";
    case View::Side: return "side";
    case View::Top: return "top";
  }
  return "?";
}

const char* strokeTypeName(StrokeType t) {
  switch (t) {
    case StrokeType::Silhouette: return "silhouette";
    case StrokeType::Border: return "border";
    case StrokeType::Seam: return "seam";
    case StrokeType::Fold: return "fold";
  }
  return "?";
}

std::optional<View> viewFromName(const std::string& name) {
  for (View v : kAllViews)
    if (name == viewName(v)) return v;
  return std::nullopt;
}

std::optional<StrokeType> strokeTypeFromName(const std::string& name) {
  for (StrokeType t : {StrokeType::Silhouette, StrokeType::Border, StrokeType::Seam, StrokeType::Fold})
    if (name == strokeTypeName(t)) return t;
  return std::nullopt;
}

std::optional<StrokeRef> findStroke(const Sketch& sketch, const std::string& id) {
  for (View v : kAllViews) {
    const auto& strokes = sketch.view(v).strokes;
    for (int i = 0; i < static_cast<int>(strokes.size()); ++i)
      if (strokes[i].id == id) return StrokeRef{v, i};
  }
  return std::nullopt;
}

const Stroke& strokeAt(const Sketch& sketch, StrokeRef ref) {
  return sketch.view(ref.view).strokes.at(static_cast<size_t>(ref.stroke));
}

Sketch withoutRepeatedPoints(Sketch sketch) {
  for (View v : kAllViews)
    for (Stroke& s : sketch.view(v).strokes) {
      std::vector<Eigen::Vector2d> kept;
      for (const Eigen::Vector2d& p : s.points)
        if (kept.empty() || (p - kept.back()).norm() >= kSamePoint_mm) kept.push_back(p);
      if (s.closed)
        while (kept.size() > 1 && (kept.back() - kept.front()).norm() < kSamePoint_mm) kept.pop_back();
      s.points = std::move(kept);
    }
  return sketch;
}

}  // namespace sf

#include "io/project_file.h"

#include "io/atomic_file.h"

#include <algorithm>
#include <sstream>

namespace sf::io {
namespace {

// JSON text with objects one key per line and lists of numbers (points) kept on one line.
void write(std::ostream& out, const Json& j, int indent) {
  const std::string pad(static_cast<size_t>(indent), ' ');
  const bool flat_list = j.is_array() && std::all_of(j.begin(), j.end(), [](const Json& e) {
    return e.is_primitive() || (e.is_array() && std::all_of(e.begin(), e.end(), [](const Json& x) { return x.is_primitive(); }));
  });
  if (j.is_object() && !j.empty()) {
    out << "{\n";
    size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
      out << pad << "  " << Json(it.key()).dump() << ": ";
      write(out, it.value(), indent + 2);
      out << (i + 1 < j.size() ? ",\n" : "\n");
    }
    out << pad << "}";
  } else if (j.is_array() && !j.empty() && !flat_list) {
    out << "[\n";
    for (size_t i = 0; i < j.size(); ++i) {
      out << pad << "  ";
      write(out, j[i], indent + 2);
      out << (i + 1 < j.size() ? ",\n" : "\n");
    }
    out << pad << "]";
  } else {
    out << j.dump(-1, ' ', false, Json::error_handler_t::replace);
  }
}

void appendUnknown(Json& obj, const Json& unknown) {
  for (auto it = unknown.begin(); it != unknown.end(); ++it) obj[it.key()] = it.value();
}

Json pointsJson(const std::vector<Eigen::Vector2d>& pts) {
  Json a = Json::array();
  for (const auto& p : pts) a.push_back(Json::array({p.x(), p.y()}));
  return a;
}

}  // namespace

std::string serializeProject(const Project& project) {
  const Sketch& sk = project.sketch;
  const UnknownFields& u = project.unknown;
  Json root = Json::object();
  root["format"] = "sketchfold";
  root["version"] = 1;
  root["name"] = sk.name;
  root["units"] = "mm";
  Json material = {{"thickness_mm", sk.material.thickness_mm}, {"fold_angle_deg", sk.material.fold_angle_deg}};
  if (!sk.material.name.empty()) material["name"] = sk.material.name;
  material["seam_allowance_mm"] = sk.material.seam_allowance_mm;
  material["folded_allowance_mm"] = sk.material.folded_allowance_mm;
  material["lasting_allowance_mm"] = sk.material.lasting_allowance_mm;
  appendUnknown(material, u.material);
  root["material"] = material;
  if (!sk.size.empty()) root["size"] = sk.size;
  if (sk.symmetry == Symmetry::X) root["symmetry"] = "x";
  if (!sk.pieces.empty()) {
    Json pieces = Json::array();
    for (const PieceLabel& piece : sk.pieces) {
      Json pj = {{"name", piece.name}, {"view", viewName(piece.view)}, {"point", Json::array({piece.point.x(), piece.point.y()})},
                 {"quantity", piece.quantity}};
      if (auto it = u.piece.find(piece.name); it != u.piece.end()) appendUnknown(pj, it->second);
      pieces.push_back(pj);
    }
    root["pieces"] = pieces;
  }
  Json settings = {{"target_edge_mm", sk.settings.target_edge_mm},
                   {"max_iterations", sk.settings.max_iterations},
                   {"developable_threshold_deg_per_m2", sk.settings.developable_threshold_deg_per_m2}};
  appendUnknown(settings, u.settings);
  root["settings"] = settings;
  Json views = Json::object();
  for (View v : kAllViews) {
    const ViewSketch& vs = sk.view(v);
    if (!vs.present && vs.strokes.empty() && !vs.background) continue;
    Json view = Json::object();
    if (vs.background) {
      const Background& b = *vs.background;
      Json bj = {{"image", b.image}, {"origin_mm", Json::array({b.origin_mm.x(), b.origin_mm.y()})},
                 {"mm_per_px", b.mm_per_px}, {"opacity", b.opacity}};
      appendUnknown(bj, u.background[static_cast<size_t>(v)]);
      view["background"] = bj;
    }
    Json strokes = Json::array();
    for (const Stroke& s : vs.strokes) {
      Json sj = {{"id", s.id}, {"type", strokeTypeName(s.type)}, {"closed", s.closed}, {"points", pointsJson(s.points)}};
      if (!s.pair.empty()) sj["pair"] = s.pair;
      if (s.type == StrokeType::Border && s.edge != EdgeFinish::Raw) sj["edge"] = s.edge == EdgeFinish::Folded ? "folded" : "lasting";
      if (s.allowance_mm) sj["allowance_mm"] = *s.allowance_mm;
      auto fold_unknown = u.fold.find(s.id);
      if (s.type == StrokeType::Fold || fold_unknown != u.fold.end()) {
        Json fold = Json::object();
        if (s.type == StrokeType::Fold) fold["bulge"] = s.bulge == Bulge::Out ? "out" : "in";
        if (fold_unknown != u.fold.end()) appendUnknown(fold, fold_unknown->second);
        sj["fold"] = fold;
      }
      if (auto it = u.stroke.find(s.id); it != u.stroke.end()) appendUnknown(sj, it->second);
      strokes.push_back(sj);
    }
    view["strokes"] = strokes;
    appendUnknown(view, u.view[static_cast<size_t>(v)]);
    views[viewName(v)] = view;
  }
  appendUnknown(views, u.views);
  root["views"] = views;
  appendUnknown(root, u.root);
  std::ostringstream out;
  write(out, root, 0);
  out << "\n";
  return out.str();
}

bool writeProject(const Project& project, const std::string& path, Diagnostics& diag) {
  return writeFileAtomically(path, serializeProject(project), diag);
}

}  // namespace sf::io

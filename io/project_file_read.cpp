#include "io/project_file.h"

#include "io/project_json.h"
#include "sketch/conditioning.h"
#include "sketch/validate_sketch.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sf::io {
namespace {

using detail::isOverflowMarker;
using detail::ObjectReader;
using detail::parseMarkingOverflows;
using detail::typeName;

// Sketches are leather goods: a coordinate beyond 100 m is a unit mistake, not a design.
constexpr double kMaxCoordinate_mm = 1e5;

bool validAllowance(double x) { return x >= 0 && x <= kMaxAllowance_mm; }
constexpr const char* kAllowanceRule = "an allowance from 0 to 50 mm";

void readMaterial(const Json& j, Project& p, Diagnostics& diag) {
  if (!j.is_object()) return diag.error(Code::WrongType, "\"material\" must be an object.", {}, "/material");
  ObjectReader r(j, "/material", diag);
  r.number("thickness_mm", p.sketch.material.thickness_mm, [](double x) { return x > 0 && x <= 50; },
           "a thickness above 0 and at most 50 mm");
  r.number("fold_angle_deg", p.sketch.material.fold_angle_deg, [](double x) { return x > 0 && x < 180; },
           "an angle between 0 and 180 degrees");
  if (const Json* name = r.get("name")) {
    if (name->is_string()) p.sketch.material.name = name->get<std::string>();
    else r.wrongType("name", "text", *name);
  }
  for (auto [key, value] : {std::pair{"seam_allowance_mm", &p.sketch.material.seam_allowance_mm},
                            std::pair{"folded_allowance_mm", &p.sketch.material.folded_allowance_mm},
                            std::pair{"lasting_allowance_mm", &p.sketch.material.lasting_allowance_mm}})
    r.number(key, *value, validAllowance, kAllowanceRule);
  r.keepUnknown(p.unknown.material);
}

void readSettings(const Json& j, Project& p, Diagnostics& diag) {
  if (!j.is_object()) return diag.error(Code::WrongType, "\"settings\" must be an object.", {}, "/settings");
  ObjectReader r(j, "/settings", diag);
  Settings& s = p.sketch.settings;
  r.number("target_edge_mm", s.target_edge_mm, [](double x) { return x >= 0.1 && x <= 1000; },
           "an edge length from 0.1 to 1000 mm");
  double iterations = s.max_iterations;
  r.number("max_iterations", iterations, [](double x) { return x >= 0 && x <= 1000 && x == std::floor(x); },
           "a whole number from 0 to 1000");
  s.max_iterations = static_cast<int>(iterations);
  r.number("developable_threshold_deg_per_m2", s.developable_threshold_deg_per_m2, [](double x) { return x > 0; },
           "a positive number of degrees per square metre");
  r.keepUnknown(p.unknown.settings);
}

void readBackground(const Json& j, const std::string& path, View v, Project& p, Diagnostics& diag) {
  if (!j.is_object()) return diag.error(Code::WrongType, "\"background\" at " + path + " must be an object.", {}, path);
  ObjectReader r(j, path, diag);
  Background b;
  if (const Json* image = r.get("image")) {
    if (image->is_string()) b.image = image->get<std::string>();
    else r.wrongType("image", "a file path", *image);
  } else {
    r.missing("image", "The background at " + path);
  }
  if (const Json* o = r.get("origin_mm")) {
    if (o->is_array() && o->size() == 2 && (*o)[0].is_number() && (*o)[1].is_number() &&
        std::isfinite((*o)[0].get<double>()) && std::isfinite((*o)[1].get<double>()))
      b.origin_mm = {(*o)[0].get<double>(), (*o)[1].get<double>()};
    else
      r.wrongType("origin_mm", "two finite numbers [u, v] in mm", *o);
  }
  r.number("mm_per_px", b.mm_per_px, [](double x) { return x > 0; }, "a positive scale");
  r.number("opacity", b.opacity, [](double x) { return x >= 0 && x <= 1; }, "between 0 and 1");
  r.keepUnknown(p.unknown.background[static_cast<size_t>(v)]);
  p.sketch.view(v).background = b;
}

void readPoints(const Json& j, const std::string& path, const std::string& id, Stroke& s, Diagnostics& diag) {
  if (!j.is_array()) {
    diag.error(Code::WrongType, "Stroke '" + id + "': \"points\" must be a list of [u, v] pairs.", id, path);
    return;
  }
  for (size_t i = 0; i < j.size(); ++i) {
    const Json& pt = j[i];
    const std::string ppath = path + "/" + std::to_string(i);
    if (!pt.is_array() || pt.size() != 2) {
      diag.error(Code::WrongType, "Stroke '" + id + "': point " + std::to_string(i) + " must be a pair [u, v], not " + pt.dump() + ".", id, ppath);
      return;
    }
    for (int c = 0; c < 2; ++c) {
      if (isOverflowMarker(pt[c])) {
        diag.error(Code::NonFiniteCoordinate, "Stroke '" + id + "': point " + std::to_string(i) + " has a coordinate too large to be a number.", id, ppath);
        return;
      }
      if (!pt[c].is_number()) {
        diag.error(Code::WrongType, "Stroke '" + id + "': point " + std::to_string(i) + " has a coordinate that is not a number (" + pt[c].dump() + ").", id, ppath);
        return;
      }
      const double x = pt[c].get<double>();
      if (!std::isfinite(x)) {
        diag.error(Code::NonFiniteCoordinate, "Stroke '" + id + "': point " + std::to_string(i) + " has a coordinate that is not finite.", id, ppath);
        return;
      }
      if (std::abs(x) > kMaxCoordinate_mm) {
        diag.error(Code::CoordinateOutOfRange,
                   "Stroke '" + id + "': point " + std::to_string(i) + " lies " + pt[c].dump() +
                       " mm from the origin; coordinates are millimetres and must stay within 100 m.",
                   id, ppath);
        return;
      }
    }
    s.points.emplace_back(pt[0].get<double>(), pt[1].get<double>());
  }
  if (s.points.size() < 2)
    diag.error(Code::TooFewPoints, "Stroke '" + id + "' has " + std::to_string(s.points.size()) + " point(s); a stroke needs at least 2.", id, path);
}

void readStroke(const Json& j, const std::string& path, View v, Project& p, Diagnostics& diag) {
  if (!j.is_object()) return diag.error(Code::WrongType, "The stroke at " + path + " must be an object.", {}, path);
  Stroke s;
  std::string id;
  if (auto it = j.find("id"); it != j.end() && it->is_string() && !it->get<std::string>().empty()) id = it->get<std::string>();
  ObjectReader r(j, path, diag, id);
  const std::string who = id.empty() ? "The stroke at " + path : "Stroke '" + id + "'";
  if (const Json* jid = r.get("id")) {
    if (!jid->is_string()) r.wrongType("id", "text", *jid);
    else if (id.empty()) r.badValue("id", who + " has an empty id.");
  } else {
    r.missing("id", who);
  }
  s.id = id;
  if (const Json* t = r.get("type")) {
    const auto type = t->is_string() ? strokeTypeFromName(t->get<std::string>()) : std::nullopt;
    if (type) s.type = *type;
    else r.badValue("type", who + " has type " + t->dump() + "; it must be \"silhouette\", \"border\", \"seam\" or \"fold\".");
  } else {
    r.missing("type", who);
  }
  if (const Json* c = r.get("closed")) {
    if (c->is_boolean()) s.closed = c->get<bool>();
    else r.wrongType("closed", "true or false", *c);
  }
  if (const Json* pts = r.get("points")) readPoints(*pts, r.at("points"), id, s, diag);
  else r.missing("points", who);
  if (const Json* pair = r.get("pair")) {
    if (pair->is_string() && !pair->get<std::string>().empty()) s.pair = pair->get<std::string>();
    else if (!pair->is_null()) r.wrongType("pair", "the id of another stroke", *pair);
  }
  if (const Json* fold = r.get("fold")) {
    if (!fold->is_object()) {
      r.wrongType("fold", "an object such as {\"bulge\": \"out\"}", *fold);
    } else {
      ObjectReader fr(*fold, r.at("fold"), diag, id);
      if (const Json* bulge = fr.get("bulge")) {
        if (*bulge == "out") s.bulge = Bulge::Out;
        else if (*bulge == "in") s.bulge = Bulge::In;
        else fr.badValue("bulge", who + ": fold bulge is " + bulge->dump() + "; it must be \"out\" or \"in\".");
      }
      Json unknown = Json::object();
      fr.keepUnknown(unknown);
      if (!unknown.empty()) p.unknown.fold[id] = unknown;
    }
  }
  if (const Json* edge = r.get("edge")) {
    if (s.type != StrokeType::Border) r.badValue("edge", who + " has an \"edge\" finish, which only a border stroke can have.");
    else if (*edge == "raw") s.edge = EdgeFinish::Raw;
    else if (*edge == "folded") s.edge = EdgeFinish::Folded;
    else if (*edge == "lasting") s.edge = EdgeFinish::Lasting;
    else r.badValue("edge", who + " has edge " + edge->dump() + "; it must be \"raw\", \"folded\" or \"lasting\".");
  }
  if (r.get("allowance_mm")) {
    if (s.type != StrokeType::Border && s.type != StrokeType::Seam) {
      r.badValue("allowance_mm", who + " has an allowance, which only a border or a seam can have.");
    } else {
      double allowance = -1;
      r.number("allowance_mm", allowance, validAllowance, kAllowanceRule);
      if (validAllowance(allowance)) s.allowance_mm = allowance;
    }
  }
  Json unknown = Json::object();
  r.keepUnknown(unknown);
  if (!unknown.empty()) p.unknown.stroke[id] = unknown;
  p.sketch.view(v).strokes.push_back(std::move(s));
}

void readPiece(const Json& j, const std::string& path, Project& p, Diagnostics& diag) {
  if (!j.is_object()) return diag.error(Code::WrongType, "The piece at " + path + " must be an object.", {}, path);
  ObjectReader r(j, path, diag);
  PieceLabel piece;
  std::string who = "The piece at " + path;
  if (const Json* name = r.get("name")) {
    if (name->is_string() && !name->get<std::string>().empty()) piece.name = name->get<std::string>(), who = "Piece '" + piece.name + "'";
    else r.wrongType("name", "the piece's name", *name);
  } else {
    r.missing("name", who);
  }
  if (const Json* view = r.get("view")) {
    const auto v = view->is_string() ? viewFromName(view->get<std::string>()) : std::nullopt;
    if (v) piece.view = *v;
    else r.badValue("view", who + " is in view " + view->dump() + "; it must be \"front\", \"side\" or \"top\".");
  } else {
    r.missing("view", who);
  }
  if (const Json* point = r.get("point")) {
    if (point->is_array() && point->size() == 2 && (*point)[0].is_number() && (*point)[1].is_number() &&
        std::isfinite((*point)[0].get<double>()) && std::isfinite((*point)[1].get<double>()))
      piece.point = {(*point)[0].get<double>(), (*point)[1].get<double>()};
    else
      r.badValue("point", who + ": \"point\" is " + point->dump() + "; it must be a pair [u, v] of millimetres.");
  } else {
    r.missing("point", who);
  }
  double quantity = 1;
  r.number("quantity", quantity, [](double x) { return x >= 1 && x <= 1000 && x == std::floor(x); }, "a whole number from 1 to 1000");
  piece.quantity = static_cast<int>(quantity);
  Json unknown = Json::object();
  r.keepUnknown(unknown);
  if (!unknown.empty()) p.unknown.piece[piece.name] = unknown;
  p.sketch.pieces.push_back(std::move(piece));
}

void readPieces(const Json& j, Project& p, Diagnostics& diag) {
  if (!j.is_array()) return diag.error(Code::WrongType, "\"pieces\" must be a list of pieces.", {}, "/pieces");
  for (size_t i = 0; i < j.size(); ++i) readPiece(j[i], "/pieces/" + std::to_string(i), p, diag);
}

void readView(const Json& j, View v, Project& p, Diagnostics& diag) {
  const std::string path = std::string("/views/") + viewName(v);
  if (!j.is_object()) return diag.error(Code::WrongType, "The " + std::string(viewName(v)) + " view must be an object.", {}, path);
  ObjectReader r(j, path, diag);
  p.sketch.view(v).present = true;
  if (const Json* b = r.get("background")) readBackground(*b, r.at("background"), v, p, diag);
  if (const Json* strokes = r.get("strokes")) {
    if (!strokes->is_array()) {
      r.wrongType("strokes", "a list of strokes", *strokes);
    } else {
      for (size_t i = 0; i < strokes->size(); ++i) readStroke((*strokes)[i], r.at("strokes") + "/" + std::to_string(i), v, p, diag);
    }
  }
  r.keepUnknown(p.unknown.view[static_cast<size_t>(v)]);
}

void checkUniqueIds(const Sketch& sketch, Diagnostics& diag) {
  std::map<std::string, std::string> seen;  // id -> where first seen
  for (View v : kAllViews) {
    const auto& strokes = sketch.view(v).strokes;
    for (size_t i = 0; i < strokes.size(); ++i) {
      const std::string& id = strokes[i].id;
      if (id.empty()) continue;
      const std::string where = std::string("/views/") + viewName(v) + "/strokes/" + std::to_string(i);
      auto [it, fresh] = seen.emplace(id, where);
      if (!fresh)
        diag.error(Code::DuplicateId, "Two strokes have the id '" + id + "' (at " + it->second + " and " + where + "); ids must be unique.", id, where);
    }
  }
}

}  // namespace

LoadResult parseProject(const std::string& text, SketchCheck check) {
  LoadResult result;
  Diagnostics& diag = result.diag;
  Json root;
  try {
    root = parseMarkingOverflows(text);
  } catch (const Json::parse_error& e) {
    diag.error(Code::NotJson, "The file is not valid JSON (at byte " + std::to_string(e.byte) + "); a .sfold project is a JSON file.", {}, "/");
    return result;
  } catch (const Json::exception& e) {
    diag.error(Code::NotJson, std::string("The file could not be read as JSON: ") + e.what(), {}, "/");
    return result;
  }
  if (!root.is_object()) {
    diag.error(Code::NotJson, "The file holds " + typeName(root) + ", not a sketchfold project object.", {}, "/");
    return result;
  }
  Project p;
  ObjectReader r(root, "", diag);
  const Json* format = r.get("format");
  if (!format || *format != "sketchfold") {
    diag.error(Code::WrongFormat, std::string("This is not a sketchfold project: \"format\" is ") + (format ? format->dump() : "missing") + ", expected \"sketchfold\".", {}, "/format");
    return result;
  }
  const Json* version = r.get("version");
  if (!version) {
    r.missing("version", "The project");
    return result;
  }
  if (!version->is_number_integer() && !(version->is_number() && version->get<double>() == std::floor(version->get<double>()))) {
    r.wrongType("version", "a whole number", *version);
    return result;
  }
  if (version->get<double>() != 1) {
    const bool newer = version->get<double>() > 1;
    diag.error(Code::UnsupportedVersion,
               "The project is format version " + version->dump() + (newer ? ", written by a newer sketchfold" : "") +
                   "; this sketchfold reads version 1." + (newer ? " Open it with a newer version; it is not modified." : ""),
               {}, "/version");
    return result;
  }
  if (const Json* name = r.get("name")) {
    if (name->is_string()) p.sketch.name = name->get<std::string>();
    else r.wrongType("name", "text", *name);
  }
  if (const Json* units = r.get("units"); units && *units != "mm")
    diag.error(Code::UnsupportedUnits, "\"units\" is " + units->dump() + "; version 1 projects are in \"mm\".", {}, "/units");
  if (const Json* m = r.get("material")) readMaterial(*m, p, diag);
  if (const Json* s = r.get("settings")) readSettings(*s, p, diag);
  if (const Json* size = r.get("size")) {
    if (size->is_string()) p.sketch.size = size->get<std::string>();
    else r.wrongType("size", "text", *size);
  }
  if (const Json* pieces = r.get("pieces")) readPieces(*pieces, p, diag);
  if (const Json* symmetry = r.get("symmetry")) {
    if (*symmetry == "x") p.sketch.symmetry = Symmetry::X;
    else if (*symmetry != "none")
      r.badValue("symmetry", "\"symmetry\" is " + symmetry->dump() + "; it must be \"x\" (mirror-symmetric about x = 0) or \"none\".");
  }
  const Json* views = r.get("views");
  if (!views) {
    r.missing("views", "The project");
  } else if (!views->is_object()) {
    r.wrongType("views", "an object with \"front\", \"side\" and \"top\"", *views);
  } else {
    for (auto it = views->begin(); it != views->end(); ++it) {
      if (auto v = viewFromName(it.key())) {
        readView(it.value(), *v, p, diag);
      } else {
        p.unknown.views[it.key()] = it.value();
        diag.warning(Code::UnknownView, "Unknown view \"" + it.key() + "\" is kept as it is but not used; the views are front, side and top.", {}, "/views/" + it.key());
      }
    }
  }
  r.keepUnknown(p.unknown.root);
  checkUniqueIds(p.sketch, diag);
  if (!diag.ok()) return result;
  // The geometry is judged as it will be modelled (conditioned: sketch/conditioning.h); the
  // project keeps the strokes as drawn.
  if (check == SketchCheck::Reject) {
    if (!validateSketch(asModelled(p.sketch), diag)) return result;
  } else {
    Diagnostics geometry;
    validateSketch(asModelled(p.sketch), geometry);
    diag.warnings.insert(diag.warnings.end(), geometry.errors.begin(), geometry.errors.end());
    diag.warnings.insert(diag.warnings.end(), geometry.warnings.begin(), geometry.warnings.end());
  }
  result.project = std::move(p);
  return result;
}

LoadResult readProject(const std::string& path, SketchCheck check) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    LoadResult r;
    r.diag.error(Code::Io, "Cannot open the project file '" + path + "'.");
    return r;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseProject(ss.str(), check);
}

void checkBackgroundImages(const Project& project, const std::string& project_path, Diagnostics& diag) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(project_path).parent_path();
  for (View v : kAllViews) {
    const auto& b = project.sketch.view(v).background;
    if (!b || b->image.empty()) continue;
    const fs::path image = fs::path(b->image).is_absolute() ? fs::path(b->image) : folder / b->image;
    std::error_code ec;
    if (!fs::exists(image, ec))
      diag.warning(Code::MissingBackground,
                   std::string("The ") + viewName(v) + " background image '" + b->image +
                       "' was not found; the model does not depend on it.",
                   {}, std::string("/views/") + viewName(v) + "/background/image");
  }
}

}  // namespace sf::io

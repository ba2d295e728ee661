#include "app/gui/document.h"

#include <QDir>
#include <QFileInfo>

namespace sf::gui {

Document::Document(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::indexChanged, this, [this] { emit changed(); });
  reset();
}

QString Document::folder() const { return path_.isEmpty() ? QString() : QFileInfo(path_).absolutePath(); }

void Document::reset() {
  project_ = io::Project{};
  project_.sketch.name = "untitled";
  for (View v : kAllViews) project_.sketch.view(v).present = true;
  path_.clear();
  undo_.clear();
  ++generation_;
  emit changed();
}

bool Document::load(const QString& path, QString& error) {
  io::LoadResult r = io::readProject(path.toStdString(), io::SketchCheck::Warn);
  if (!r.project) {
    const Diagnostic& d = r.diag.errors.front();
    error = QString::fromStdString(d.message) + (d.stroke.empty() ? QString() : " (stroke " + QString::fromStdString(d.stroke) + ")");
    return false;
  }
  project_ = std::move(*r.project);
  for (View v : kAllViews) project_.sketch.view(v).present = true;
  path_ = path;
  undo_.clear();
  ++generation_;
  emit changed();
  return true;
}

bool Document::save(const QString& path, QString& error) {
  // Background images are stored relative to the project file: follow the file to its folder.
  const QDir from(folder()), to(QFileInfo(path).absolutePath());
  for (View v : kAllViews)
    if (auto& bg = project_.sketch.view(v).background) {
      const QString image = QString::fromStdString(bg->image);
      const QString absolute = QFileInfo(image).isAbsolute() ? image : from.absoluteFilePath(image);
      bg->image = to.relativeFilePath(absolute).toStdString();
    }
  if (!writeCopy(path, error)) return false;
  path_ = path;
  undo_.setClean();
  emit changed();
  return true;
}

bool Document::writeCopy(const QString& path, QString& error) const {
  Diagnostics diag;
  if (io::writeProject(project_, path.toStdString(), diag)) return true;
  error = QString::fromStdString(firstMessage(diag));
  return false;
}

std::string Document::newStrokeId(View view, StrokeType type) const {
  static const char* kType[] = {"sil", "border", "seam", "fold"};
  const std::string prefix = std::string(1, viewName(view)[0]) + "-" + kType[static_cast<int>(type)] + "-";
  for (int n = 1;; ++n) {
    const std::string id = prefix + std::to_string(n);
    if (!findStroke(project_.sketch, id)) return id;
  }
}

}  // namespace sf::gui

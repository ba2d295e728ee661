// The open project: its sketch, where it lives on disk, and the undo stack every edit goes
// through. The canvases and the window observe `changed`.
#pragma once

#include "io/project_file.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

namespace sf::gui {

class Document : public QObject {
  Q_OBJECT
 public:
  explicit Document(QObject* parent = nullptr);

  const io::Project& project() const { return project_; }
  const Sketch& sketch() const { return project_.sketch; }
  QString path() const { return path_; }
  QString folder() const;  // where background images are looked up
  QUndoStack* undoStack() { return &undo_; }
  bool isModified() const { return !undo_.isClean(); }

  void reset();                                        // a new, empty project
  bool load(const QString& path, QString& error);      // error names the field or stroke at fault
  bool save(const QString& path, QString& error);      // atomic; the stack is marked clean
  bool writeCopy(const QString& path, QString& error) const;  // autosave: the document stays as it is
  // How many projects this document has held: reset() and a load() that succeeds begin another
  // (work started on one, such as an import, is not shown over the next).
  int generation() const { return generation_; }

  // For the undo commands only: the sketch to change, then notify().
  Sketch& editableSketch() { return project_.sketch; }
  void notify() { emit changed(); }

  // A fresh stroke id for a view and type, e.g. "f-seam-3".
  std::string newStrokeId(View view, StrokeType type) const;

 signals:
  void changed();

 private:
  io::Project project_;
  QString path_;
  QUndoStack undo_;
  int generation_ = 0;
};

}  // namespace sf::gui

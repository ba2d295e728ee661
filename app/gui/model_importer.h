// File > Import model in a worker thread: the file read, repaired into panels and flattened
// (io/import_model.h, the path the CLI's flatten and bench_flatten take too) while the window
// stays responsive. A big scan takes seconds to repair and flatten.
#pragma once

#include "io/import_model.h"

#include <QObject>
#include <QString>
#include <QThread>

#include <memory>

namespace sf::gui {

class ModelImporter : public QObject {
  Q_OBJECT
 public:
  explicit ModelImporter(QObject* parent = nullptr);
  ~ModelImporter() override;  // an import going on is waited for (it cannot be stopped midway)

  // Starts importing `path`; false (nothing started) while an import is going on.
  bool start(const QString& path);

 signals:
  void progress(QString line);
  // On the window's thread: the import of `path` has ended (`run->ok()` says whether it gave a
  // model; its diag says what was repaired or refused). The receiver may move from `run`.
  void finished(QString path, std::shared_ptr<sf::io::ImportedFlattening> run);

 private:
  void finish(const QString& path, std::shared_ptr<io::ImportedFlattening> run);
  QThread* worker_ = nullptr;
};

}  // namespace sf::gui

#include "app/gui/model_importer.h"

namespace sf::gui {

ModelImporter::ModelImporter(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<sf::io::ImportedFlattening>>();
}

ModelImporter::~ModelImporter() {
  if (!worker_) return;
  worker_->wait();  // its queued finish is dropped with this object
  delete worker_;
}

bool ModelImporter::start(const QString& path) {
  if (worker_) return false;
  worker_ = QThread::create([this, path] {
    FlattenOptions options;
    options.progress = [this](const std::string& line) { emit progress(QString::fromStdString(line)); };
    auto run = std::make_shared<io::ImportedFlattening>(io::importAndFlatten(path.toStdString(), options));
    QMetaObject::invokeMethod(this, [this, path, run] { finish(path, run); }, Qt::QueuedConnection);
  });
  worker_->start();
  return true;
}

void ModelImporter::finish(const QString& path, std::shared_ptr<io::ImportedFlattening> run) {
  worker_->wait();
  delete worker_;
  worker_ = nullptr;
  emit finished(path, run);
}

}  // namespace sf::gui

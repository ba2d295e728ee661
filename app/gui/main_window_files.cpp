// The window's File menu at work: projects opened and saved (with the autosave and the recent
// list), background art, a model imported, the outputs exported.
#include "app/gui/fidelity_summary.h"
#include "app/gui/main_window.h"
#include "app/gui/model_view.h"
#include "app/gui/sketch_commands.h"
#include "app/render/write_outputs.h"
#include "io/write_report.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>

namespace sf::gui {

bool MainWindow::openProject(const QString& path, QString& error) {
  if (!doc_.load(path, error)) return false;
  result_.reset();
  imported_.reset();
  flattened_.reset();
  showOutputs(nullptr, doc_.sketch(), {}, 0, {}, nullptr, nullptr, nlohmann::ordered_json());
  fitCanvases();
  addRecent(path);
  return true;
}

bool MainWindow::saveProject(const QString& path, QString& error) {
  if (!doc_.save(path, error)) return false;
  QFile::remove(autosavePath());
  addRecent(path);
  return true;
}

bool MainWindow::setBackground(View view, const QString& image_path, QString& error) {
  const QImage image(image_path);
  if (image.isNull()) {
    error = "Cannot read the image " + image_path;
    return false;
  }
  Background bg;
  // Relative to the project file once it has one (Document::save keeps it so); absolute before.
  const QString absolute = QFileInfo(image_path).absoluteFilePath();
  bg.image = (doc_.folder().isEmpty() ? absolute : QDir(doc_.folder()).relativeFilePath(absolute)).toStdString();
  // Centred on the origin, 300 mm wide: the user moves and scales it afterwards if needed.
  bg.mm_per_px = 300.0 / image.width();
  bg.origin_mm = {-150.0, -0.1 * image.height() * bg.mm_per_px};
  doc_.undoStack()->push(new SetBackgroundCommand(&doc_, view, bg));
  return true;
}

bool MainWindow::importModel(const QString& path) {
  if (!importer_.start(path)) return false;
  import_generation_ = doc_.generation();
  statusBar()->showMessage("Importing " + QFileInfo(path).fileName() + "…");
  return true;
}

void MainWindow::onImported(const QString& path, std::shared_ptr<io::ImportedFlattening> run) {
  constexpr double kThreshold = kDefaultDevelopableThreshold_deg_per_m2;  // a model file has no settings
  if (doc_.generation() != import_generation_) {
    // A project opened (or a new one begun) while the model was imported: it is what the
    // designer works on now, and the import is not shown over it.
    statusBar()->showMessage("Import of " + QFileInfo(path).fileName() + " dropped: another project was opened meanwhile");
    emit importFinished(false, "Another project was opened while " + QFileInfo(path).fileName() + " was imported; import it again.");
    return;
  }
  const Diagnostics& diag = run->diag;
  if (!run->ok()) {
    QString error = "The model could not be imported:";
    for (const Diagnostic& d : diag.errors) error += "\n" + QString::fromStdString(d.message);
    statusBar()->showMessage("Import of " + QFileInfo(path).fileName() + " failed");
    emit importFinished(false, error);
    return;
  }
  run->result.diag = diag;  // the report lists the import's repairs and refusals too
  result_.reset();
  imported_ = std::make_shared<const ImportedModel>(std::move(*run->imported));
  flattened_ = std::make_shared<FlattenResult>(std::move(run->result));
  showOutputs(&flattened_->model, imported_->sketch, flattened_->developability.defect_deg_per_m2, kThreshold, {}, &flattened_->unfolding,
              &flattened_->cutting, io::flattenReportJson(diag, imported_.get(), flattened_.get(), kThreshold));
  results_->setCurrentWidget(model_view_);
  QString message = QString("Imported %1: %2")
                        .arg(QFileInfo(path).fileName(), fidelitySummary(flattened_->unfolding, flattened_->developability.percent_developable));
  if (!diag.errors.empty()) message += ": " + QString::fromStdString(diag.errors.front().message);
  else if (!diag.warnings.empty()) message += ": " + QString::fromStdString(diag.warnings.front().message);
  statusBar()->showMessage(message);
  emit importFinished(true, {});
}

bool MainWindow::confirmDiscard() {
  if (!doc_.isModified()) return true;
  const auto answer = QMessageBox::question(this, "Unsaved changes", "Save the changes to the sketch first?",
                                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

void MainWindow::open() {
  if (!confirmDiscard()) return;
  const QString path = QFileDialog::getOpenFileName(this, "Open sketch", doc_.folder(), "sketchfold projects (*.sfold)");
  if (path.isEmpty()) return;
  QString error;
  const QString autosaved = path + ".autosave";
  QString chosen = path;
  if (QFileInfo::exists(autosaved) && QFileInfo(autosaved).lastModified() > QFileInfo(path).lastModified() &&
      QMessageBox::question(this, "Recover", "An autosave newer than this file exists (the last session did not end "
                                             "normally). Recover it?") == QMessageBox::Yes)
    chosen = autosaved;
  if (!openProject(chosen, error)) {
    QMessageBox::warning(this, "Open", error);
    return;
  }
  if (chosen != path) doc_.save(path, error), doc_.undoStack()->resetClean();
}

bool MainWindow::save() {
  if (doc_.path().isEmpty() || doc_.path().endsWith(".autosave")) return saveAs();
  QString error;
  if (saveProject(doc_.path(), error)) return true;
  QMessageBox::warning(this, "Save", error);
  return false;
}

bool MainWindow::saveAs() {
  const QString path = QFileDialog::getSaveFileName(this, "Save sketch", doc_.folder(), "sketchfold projects (*.sfold)");
  if (path.isEmpty()) return false;
  QString error;
  if (saveProject(path, error)) return true;
  QMessageBox::warning(this, "Save", error);
  return false;
}

void MainWindow::exportOutputs() {
  const bool imported = flattened_ != nullptr;
  if (!imported && (!result_ || !result_->ok)) {
    QMessageBox::information(this, "Export", "Run the model (or import one) first.");
    return;
  }
  const QString folder = QFileDialog::getExistingDirectory(this, "Export into");
  if (folder.isEmpty()) return;
  render::RunOutputs out;
  out.model = imported ? &flattened_->model : &result_->model;
  out.sketch = imported ? &imported_->sketch : &result_->sketch;
  out.defect = imported ? &flattened_->developability.defect_deg_per_m2 : &result_->developability.defect_deg_per_m2;
  out.unfolding = imported ? &flattened_->unfolding : &result_->unfolding;
  out.cutting = imported ? &flattened_->cutting : &result_->cutting;
  out.threshold = imported ? kDefaultDevelopableThreshold_deg_per_m2 : doc_.sketch().settings.developable_threshold_deg_per_m2;
  Diagnostics diag = imported ? flattened_->diag : result_->diag;
  const bool written = render::writeRunOutputs(out, folder.toStdString(), diag);
  const auto report = imported ? io::flattenReportJson(diag, imported_.get(), flattened_.get(), out.threshold) : io::reportJson(diag, result_.get(), out.threshold);
  // A failed write is the last error in diag (the writers add a Code::Io error naming the file).
  const bool ok = written && io::writeReport(report, (folder + "/report.json").toStdString(), diag);
  statusBar()->showMessage(ok ? "Exported to " + folder : "Export failed: " + QString::fromStdString(diag.errors.back().message));
}

void MainWindow::loadBackgroundFor(View view) {
  const QString path = QFileDialog::getOpenFileName(this, "Concept art", doc_.folder(), "Images (*.png *.jpg *.jpeg)");
  if (path.isEmpty()) return;
  QString error;
  if (!setBackground(view, path, error)) QMessageBox::warning(this, "Background", error);
}

QString MainWindow::autosavePath() const {
  if (!doc_.path().isEmpty()) return doc_.path() + ".autosave";
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  return dir + "/untitled.sfold.autosave";
}

void MainWindow::autosave() {
  if (!doc_.isModified()) return;
  QString error;
  if (!doc_.writeCopy(autosavePath(), error)) statusBar()->showMessage("Autosave failed: " + error);
}

void MainWindow::addRecent(const QString& path) {
  QSettings settings("sketchfold", "sketchfold");
  QStringList files = settings.value("recent").toStringList();
  if (!path.isEmpty()) {
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > 8) files.removeLast();
    settings.setValue("recent", files);
  }
  recent_->clear();
  for (const QString& f : files)
    recent_->addAction(f, this, [this, f] {
      QString error;
      if (confirmDiscard() && !openProject(f, error)) QMessageBox::warning(this, "Open", error);
    });
}

}  // namespace sf::gui

// The window: its menus, toolbar and docks wired to the document, the canvases, the pipeline
// runner and the result views, and the runs shown. The File menu's work is in
// main_window_files.cpp.
#include "app/gui/main_window.h"

#include "app/gui/fidelity_summary.h"
#include "app/gui/model_view.h"
#include "app/gui/pattern_view.h"
#include "cutting/piece_names.h"
#include "app/gui/sketch_commands.h"
#include "io/pattern_sheet.h"
#include "io/write_report.h"

#include <QActionGroup>
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QSpinBox>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QSlider>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>

namespace sf::gui {
namespace {

constexpr int kAutosaveMs = 30000;

}  // namespace

MainWindow::MainWindow() {
  for (View v : kAllViews) {
    auto* c = new SketchCanvas(&doc_, v);
    canvases_[static_cast<size_t>(v)] = c;
    connect(c, &SketchCanvas::cursorMoved, this, [this](View view, QPointF mm) {
      cursor_->setText(QString("%1: %2, %3 mm").arg(viewName(view)).arg(mm.x(), 0, 'f', 1).arg(mm.y(), 0, 'f', 1));
    });
    connect(c, &SketchCanvas::maximiseToggled, this, [this](View view) { toggleMaximised(canvas(view)); });
    connect(c, &SketchCanvas::viewMoved, this, [this](View from, double scale, double u, double v) {
      for (auto* other : canvases_)
        if (other->view() != from) other->follow(from, scale, u, v);
    });
    connect(c, &SketchCanvas::backgroundDropped, this, [this](View view, QString path) {
      QString error;
      if (!setBackground(view, path, error)) QMessageBox::warning(this, "Background", error);
    });
  }
  model_view_ = new ModelView;
  pattern_view_ = new PatternView;
  report_ = new QPlainTextEdit;
  report_->setReadOnly(true);
  report_->setObjectName("report");
  results_ = new QTabWidget;
  results_->addTab(model_view_, "3D model");
  results_->addTab(pattern_view_, "Patterns");
  connect(pattern_view_, &PatternView::nameRequested, this, [this](int panel, QString name, int quantity, QPoint) {
    if (flattened_) return;  // an imported model's names are its file's groups
    QDialog dialog(this);
    dialog.setWindowTitle("Name the piece");
    auto* form = new QFormLayout(&dialog);
    auto* name_edit = new QLineEdit(name);
    auto* count = new QSpinBox;
    count->setRange(1, 1000);
    count->setValue(quantity);
    form->addRow("Name", name_edit);
    form->addRow("Quantity to cut", count);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted || name_edit->text().trimmed().isEmpty()) return;
    QString error;
    if (!namePiece(panel, name_edit->text().trimmed(), count->value(), error)) QMessageBox::warning(this, "Name the piece", error);
  });
  results_->addTab(report_, "Report");

  auto* top = top_row_ = new QSplitter(Qt::Horizontal);
  top->addWidget(canvas(View::Top));
  top->addWidget(results_);
  auto* bottom = bottom_row_ = new QSplitter(Qt::Horizontal);
  bottom->addWidget(canvas(View::Front));
  bottom->addWidget(canvas(View::Side));
  auto* grid = new QSplitter(Qt::Vertical);
  grid->addWidget(top);
  grid->addWidget(bottom);
  // Equal quarters to begin with.
  for (QSplitter* s : {top, bottom}) s->setSizes({750, 750});
  grid->setSizes({450, 450});
  // Keep the columns aligned like an orthographic drawing.
  connect(top, &QSplitter::splitterMoved, bottom, [top, bottom] { bottom->setSizes(top->sizes()); });
  connect(bottom, &QSplitter::splitterMoved, top, [top, bottom] { top->setSizes(bottom->sizes()); });
  setCentralWidget(grid);

  progress_ = new QProgressBar;
  progress_->setMaximumWidth(260);
  progress_->setVisible(false);
  cursor_ = new QLabel;
  statusBar()->addPermanentWidget(cursor_);
  statusBar()->addPermanentWidget(progress_);
  buildMenus();

  connect(&doc_, &Document::changed, this, &MainWindow::updateTitle);
  connect(&runner_, &PipelineRunner::progress, this, [this](QString line) {
    statusBar()->showMessage(line);
    if (line.startsWith("iteration")) progress_->setValue(std::min(progress_->maximum(), progress_->value() + 1));
    else if (line.startsWith("initialize") || line.startsWith("unfold")) progress_->setValue(progress_->value() + 1);
  });
  connect(&runner_, &PipelineRunner::finished, this, &MainWindow::onFinished);
  connect(&importer_, &ModelImporter::progress, this, [this](QString line) { statusBar()->showMessage(line); });
  connect(&importer_, &ModelImporter::finished, this, &MainWindow::onImported);
  connect(&preview_, &LivePreview::ready, this, &MainWindow::onPreview);
  auto* timer = new QTimer(this);
  connect(timer, &QTimer::timeout, this, &MainWindow::autosave);
  timer->start(kAutosaveMs);
  resize(1500, 950);
  updateTitle();
}

MainWindow::~MainWindow() { runner_.cancel(); }

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("&New", QKeySequence::New, this, [this] {
    if (confirmDiscard()) doc_.reset();
  });
  file->addAction("&Open…", QKeySequence::Open, this, &MainWindow::open);
  recent_ = file->addMenu("Open &recent");
  file->addAction("&Save", QKeySequence::Save, this, &MainWindow::save);
  file->addAction("Save &as…", QKeySequence::SaveAs, this, &MainWindow::saveAs);
  file->addAction("&Import model…", this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Import a 3D model", doc_.folder(), "3D models (*.obj *.ply *.off *.stl)");
    if (path.isEmpty()) return;
    if (!importModel(path)) return statusBar()->showMessage("An import is going on; try again when it has ended.");
    connect(
        this, &MainWindow::importFinished, this,
        [this](bool ok, const QString& error) {
          if (!ok) QMessageBox::warning(this, "Import model", error);
        },
        Qt::SingleShotConnection);
  });
  file->addAction("&Export outputs…", this, &MainWindow::exportOutputs);
  QMenu* backgrounds = file->addMenu("&Background image");
  for (View v : kAllViews) backgrounds->addAction(QString("%1 view…").arg(viewName(v)), this, [this, v] { loadBackgroundFor(v); });
  file->addSeparator();
  file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);
  addRecent({});

  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = doc_.undoStack()->createUndoAction(this);
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = doc_.undoStack()->createRedoAction(this);
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);

  QToolBar* pens = addToolBar("Pens");
  pens->setObjectName("pens");
  tools_ = new QActionGroup(this);
  const std::pair<Tool, const char*> tools[] = {{Tool::Silhouette, "Silhouette"}, {Tool::Border, "Border"}, {Tool::Seam, "Seam"},
                                                {Tool::Fold, "Fold"},             {Tool::Eraser, "Eraser"}, {Tool::Select, "Select"}};
  for (const auto& [tool, name] : tools) {
    QAction* a = pens->addAction(name);
    a->setCheckable(true);
    a->setData(static_cast<int>(tool));
    a->setObjectName(QString("tool-") + name);
    tools_->addAction(a);
    connect(a, &QAction::triggered, this, [this, tool = tool] { selectTool(tool); });
  }
  tools_->actions().front()->setChecked(true);
  pens->addSeparator();
  pens->addAction(undo);
  pens->addAction(redo);
  pens->addSeparator();
  auto* opacity = new QSlider(Qt::Horizontal);
  opacity->setRange(0, 100);
  opacity->setValue(50);
  opacity->setMaximumWidth(120);
  opacity->setToolTip("Opacity of the concept art in every view");
  connect(opacity, &QSlider::sliderReleased, this, [this, opacity] {
    doc_.undoStack()->beginMacro("Background opacity");  // one undo step for every view
    for (View v : kAllViews)
      if (auto bg = doc_.sketch().view(v).background) {
        bg->opacity = opacity->value() / 100.0;
        doc_.undoStack()->push(new SetBackgroundCommand(&doc_, v, bg));
      }
    doc_.undoStack()->endMacro();
  });
  pens->addWidget(new QLabel(" art "));
  pens->addWidget(opacity);
  pens->addSeparator();
  // A symmetric design: every stroke is mirrored about x = 0 as it is modelled, and the canvases
  // show the mirror images as they are drawn.
  symmetric_ = pens->addAction("Symmetric");
  symmetric_->setObjectName("symmetric");
  symmetric_->setCheckable(true);
  symmetric_->setToolTip("Mirror-symmetric about x = 0: what is drawn on one side is on both (the project's \"symmetry\": \"x\")");
  connect(symmetric_, &QAction::triggered, this, [this](bool on) {
    if ((doc_.sketch().symmetry == Symmetry::X) != on) doc_.undoStack()->push(new SetSymmetryCommand(&doc_, on ? Symmetry::X : Symmetry::None));
  });
  connect(&doc_, &Document::changed, this, [this] { symmetric_->setChecked(doc_.sketch().symmetry == Symmetry::X); });

  QMenu* run = menuBar()->addMenu("&Run");
  run_ = run->addAction("&Run model", QKeySequence(Qt::CTRL | Qt::Key_R), this, &MainWindow::runModel);
  cancel_ = run->addAction("&Cancel", QKeySequence(Qt::Key_Escape), this, [this] { runner_.cancel(); });
  cancel_->setEnabled(false);
  run->addSeparator();
  suggest_ = run->addAction("&Suggest seams", this, &MainWindow::suggestSeams);
  accept_ = run->addAction("&Accept suggested seams", this, [this] { proposals_.accept(); });
  reject_ = run->addAction("Re&ject suggested seams", this, [this] { proposals_.reject(); });
  suggest_->setEnabled(false);
  accept_->setEnabled(false);
  reject_->setEnabled(false);
  connect(&proposals_, &SeamProposals::changed, this, &MainWindow::showProposals);
  connect(&proposals_, &SeamProposals::suggested, this, [this](bool any) {
    suggest_->setEnabled(true);
    if (!any) statusBar()->showMessage("No seam to suggest: every pattern is within tolerance, or no cut brings one closer");
  });
  // Suggestions are found on the last run's model: not for a drawing edited since.
  connect(&doc_, &Document::changed, this, [this] { suggest_->setEnabled(false); });
  QToolBar* running = addToolBar("Run");
  running->addAction(run_);
  running->addAction(cancel_);

  QMenu* view = menuBar()->addMenu("&View");
  QAction* live = view->addAction("&Live preview");
  live->setCheckable(true);
  live->setChecked(preview_.enabled());
  connect(live, &QAction::toggled, &preview_, &LivePreview::setEnabled);
  QAction* edges = view->addAction("Selected silhouette edges");
  edges->setCheckable(true);
  edges->setChecked(true);
  connect(edges, &QAction::toggled, model_view_, &ModelView::setShowSilhouetteEdges);
  QAction* features = view->addAction("Feature curves");
  features->setCheckable(true);
  features->setChecked(true);
  connect(features, &QAction::toggled, model_view_, &ModelView::setShowFeatures);
  view->addAction("Maximise the results", QKeySequence(Qt::Key_F11), this, [this] { toggleMaximised(results_); });
  view->addAction("Fit canvases", QKeySequence(Qt::Key_F5), this, &MainWindow::fitCanvases);
}

void MainWindow::fitCanvases() {
  std::array<SketchCanvas::ViewPlacement, 3> fitted;
  double scale = 1e300;
  for (size_t i = 0; i < canvases_.size(); ++i) {
    fitted[i] = canvases_[i]->fittedPlacement();
    scale = std::min(scale, fitted[i].scale);
  }
  for (size_t i = 0; i < canvases_.size(); ++i) canvases_[i]->place({scale, fitted[i].center});
  // Aligned with the front view along the axes they share (x with the top, z with the side).
  const SketchCanvas::ViewPlacement front = canvas(View::Front)->placement();
  for (View v : {View::Side, View::Top}) canvas(v)->follow(View::Front, scale, front.center.x(), front.center.y());
}

void MainWindow::toggleMaximised(QWidget* quarter) {
  // The other quarters (and the rows or columns left empty) hide; the same call shows them again.
  const bool maximise = !maximised_;
  maximised_ = maximise;
  for (QWidget* w : std::initializer_list<QWidget*>{canvas(View::Top), canvas(View::Front), canvas(View::Side), results_})
    w->setVisible(!maximise || w == quarter);
  for (QSplitter* row : {top_row_, bottom_row_}) {
    bool any = false;
    for (int i = 0; i < row->count(); ++i) any = any || !row->widget(i)->isHidden();
    row->setVisible(any);
  }
}

void MainWindow::selectTool(Tool tool) {
  for (auto* c : canvases_) c->setTool(tool);
  for (QAction* a : tools_->actions())
    if (a->data().toInt() == static_cast<int>(tool)) a->setChecked(true);
}

void MainWindow::runModel() {
  if (runner_.isRunning()) return;
  progress_->setRange(0, 6 + doc_.sketch().settings.max_iterations);
  progress_->setValue(0);
  progress_->setVisible(true);
  run_->setEnabled(false);
  cancel_->setEnabled(true);
  preview_.stop();
  runner_.start(doc_.sketch());
}

void MainWindow::onPreview(std::shared_ptr<const PipelineResult> result) {
  if (runner_.isRunning()) return;  // the full run of this drawing will show
  showRun(*result);
  statusBar()->showMessage(result->ok ? QString("Preview (%1 vertices, %2 ms): %3 - Run model for the full model")
                                            .arg(result->model.mesh.n_vertices())
                                            .arg(std::lround(1e3 * result->times.total_s))
                                            .arg(fidelitySummary(result->unfolding, result->developability.percent_developable))
                                      : QString("Preview: ") + QString::fromStdString(result->diag.errors.empty() ? "no model" : result->diag.errors.front().message));
  emit previewFinished();
}

void MainWindow::onFinished(std::shared_ptr<const PipelineResult> result) {
  runner_.wait();
  result_ = std::move(result);
  suggest_->setEnabled(result_->ok && result_->unfolding.diag.ok());
  progress_->setVisible(false);
  run_->setEnabled(true);
  cancel_->setEnabled(false);
  imported_.reset();
  flattened_.reset();
  showRun(*result_);
  QString message = result_->ok ? "Full model: " + fidelitySummary(result_->unfolding, result_->developability.percent_developable)
                                : QString("The run stopped");
  if (!result_->diag.errors.empty()) {
    const Diagnostic& d = result_->diag.errors.front();
    message += ": " + QString::fromStdString(d.message) + (d.stroke.empty() ? "" : " [" + QString::fromStdString(d.stroke) + "]");
  }
  statusBar()->showMessage(message);
  emit runFinished();
}

void MainWindow::showRun(const PipelineResult& r) {
  const double threshold = doc_.sketch().settings.developable_threshold_deg_per_m2;
  showOutputs(r.ok ? &r.model : nullptr, r.sketch, r.developability.defect_deg_per_m2, threshold, r.loop.selection,
              r.ok ? &r.unfolding : nullptr, r.ok ? &r.cutting : nullptr, io::reportJson(r.diag, &r, threshold));
  for (SketchCanvas* canvas : canvases_) canvas->setProblems(r.diag);
}

void MainWindow::showOutputs(const ModelMesh* model, const Sketch& sketch, const std::vector<double>& defect, double threshold,
                             const std::vector<StrokeSelection>& selection, const UnfoldResult* unfolding, const CuttingSheet* cutting,
                             const nlohmann::ordered_json& report) {
  model_view_->showModel(model, sketch, defect, threshold, selection);
  if (unfolding)
    pattern_view_->setPatterns(io::buildPatternSheet(*unfolding, defect, threshold), cutting ? std::optional(*cutting) : std::nullopt);
  else
    pattern_view_->clear();
  if (report.is_null()) report_->clear();
  else report_->setPlainText(QString::fromStdString(io::reportText(report)));
}

bool MainWindow::namePiece(int panel, const QString& name, int quantity, QString& error) {
  if (!result_ || !result_->ok) {
    error = "Run the model first.";
    return false;
  }
  const auto anchor = pieceAnchor(result_->model, panel);
  if (!anchor) {
    error = "No view sees panel " + QString::number(panel) + ", so no point can name it.";
    return false;
  }
  // The piece that named this panel before (if any) is replaced.
  std::vector<PieceLabel> pieces;
  for (const PieceLabel& p : doc_.sketch().pieces)
    if (panelSeenAt(result_->model, p.view, p.point) != panel) pieces.push_back(p);
  pieces.push_back({name.toStdString(), anchor->first, anchor->second, quantity});
  doc_.undoStack()->push(new SetPiecesCommand(&doc_, std::move(pieces), "Name piece " + name));
  return true;
}

void MainWindow::suggestSeams() {
  if (!result_ || !result_->ok) return;
  if (proposals_.busy()) {  // a search for an edited drawing is still ending (at its next tried cut)
    statusBar()->showMessage("The previous search for seams is still ending; try again in a moment");
    return;
  }
  suggest_->setEnabled(false);  // again when the search ends on the drawing as it is
  statusBar()->showMessage("Suggesting seams and darts (each is tried by unfolding the model again)...");
  proposals_.suggest(result_);
}

void MainWindow::showProposals() {
  const auto& s = proposals_.current();
  for (View v : kAllViews) canvases_[static_cast<size_t>(v)]->setProposals(proposals_.strokes(v));
  accept_->setEnabled(s.has_value());
  reject_->setEnabled(s.has_value());
  const double threshold = doc_.sketch().settings.developable_threshold_deg_per_m2;
  if (s) {
    // The pieces the cuts would give, on the model as it is.
    pattern_view_->setPatterns(io::buildPatternSheet(s->pieces, result_->developability.defect_deg_per_m2, threshold), std::nullopt);
    results_->setCurrentWidget(pattern_view_);
    statusBar()->showMessage(QString("%1 seam(s) and dart(s) suggested; the pieces: %2. Run > Accept or Reject.")
                                 .arg(s->cuts.size())
                                 .arg(fidelitySummary(s->pieces, result_->developability.percent_developable)));
  } else if (result_ && result_->ok) {
    pattern_view_->setPatterns(io::buildPatternSheet(result_->unfolding, result_->developability.defect_deg_per_m2, threshold),
                               result_->cutting);
  }
}

void MainWindow::updateTitle() {
  const QString name = doc_.path().isEmpty() ? "untitled" : QFileInfo(doc_.path()).fileName();
  setWindowTitle(name + (doc_.isModified() ? " *" : "") + " — sketchfold");
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!confirmDiscard()) {
    e->ignore();
    return;
  }
  runner_.cancel();
  runner_.wait();
  QFile::remove(autosavePath());
  e->accept();
}

}  // namespace sf::gui

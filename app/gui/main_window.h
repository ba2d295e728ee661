// The sketching window: the top, front and side canvases laid out as an orthographic drawing
// (top above front, side beside front), the 3D, pattern and report views, the pen toolbar,
// the document commands (undo/redo, files, autosave) and runs of the pipeline.
#pragma once

#include "app/gui/document.h"
#include "app/gui/live_preview.h"
#include "app/gui/model_importer.h"
#include "app/gui/pipeline_runner.h"
#include "app/gui/seam_proposals.h"
#include "app/gui/sketch_canvas.h"
#include "pipeline/flatten_model.h"

#include <nlohmann/json.hpp>

#include <QMainWindow>
#include <array>
#include <memory>

class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QTabWidget;
class QActionGroup;
class QSplitter;

namespace sf::gui {

class ModelView;
class PatternView;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  MainWindow();
  ~MainWindow() override;

  Document* document() { return &doc_; }
  SketchCanvas* canvas(View v) { return canvases_[static_cast<size_t>(v)]; }
  PipelineRunner* runner() { return &runner_; }
  const PipelineResult* lastResult() const { return result_.get(); }
  // The live preview: after each edit of the drawing (pen up, an undo, a drag let go) the model
  // is rebuilt in the background at a preview resolution and shown; a newer edit cancels the
  // run of an older one. Run model gives the full result. On by default (View > Live preview).
  LivePreview* preview() { return &preview_; }
  // The imported model's flattening on show (File > Import model), or null.
  const FlattenResult* lastFlattening() const { return flattened_.get(); }
  // Without dialogs (scripts, tests): open, save, set a background, pick a tool.
  bool openProject(const QString& path, QString& error);
  bool saveProject(const QString& path, QString& error);
  bool setBackground(View view, const QString& image_path, QString& error);
  // Reads, repairs and flattens a 3D model (OBJ, PLY, OFF, STL) in the background and shows it
  // in the 3D, pattern and report views; importFinished follows. False (nothing started) while
  // another import is going on.
  bool importModel(const QString& path);
  void selectTool(Tool tool);
  void runModel();
  // Names the piece cut from `panel` of the model on show and sets how many to cut (one undoable
  // edit of the sketch's `pieces`); false with why when no view sees the panel.
  bool namePiece(int panel, const QString& name, int quantity, QString& error);
  PatternView* patternView() { return pattern_view_; }
  // Run > Suggest seams / Accept / Reject: the last run's suggested seams as proposals on the
  // canvases, and the pieces they would give in the pattern view.
  void suggestSeams();
  SeamProposals* proposals() { return &proposals_; }
  // Fits the three canvases to their drawings at one scale (the smallest that fits each), the
  // side and top views aligned with the front along the axes they share.
  void fitCanvases();
  // Where the autosave of the open document goes, and writing it (every 30 s when modified).
  QString autosavePath() const;
  void autosave();

 signals:
  void runFinished();
  void previewFinished();  // a preview of the drawing as it is now is on show
  // An import has ended: ok, its model is on show; else `error` gives the reasons (the model
  // on show before stays; so does a project opened while it ran, the import then dropped).
  void importFinished(bool ok, QString error);

 protected:
  void closeEvent(QCloseEvent*) override;

 private:
  void buildMenus();
  bool confirmDiscard();
  void open();
  bool save();
  bool saveAs();
  void exportOutputs();
  void loadBackgroundFor(View view);
  void addRecent(const QString& path);
  void updateTitle();
  void toggleMaximised(QWidget* quarter);
  void onFinished(std::shared_ptr<const PipelineResult> result);
  void onImported(const QString& path, std::shared_ptr<io::ImportedFlattening> run);
  // The result views: a model (null clears them), its patterns and cutting sheet (null: none) and
  // its report.
  void showOutputs(const ModelMesh* model, const Sketch& sketch, const std::vector<double>& defect, double threshold,
                   const std::vector<StrokeSelection>& selection, const UnfoldResult* unfolding, const CuttingSheet* cutting,
                   const nlohmann::ordered_json& report);

  void showProposals();
  void onPreview(std::shared_ptr<const PipelineResult> result);
  // A run of the document's sketch (full or preview) in the result views, its problems on the canvases.
  void showRun(const PipelineResult& result);

  Document doc_;
  PipelineRunner runner_;
  ModelImporter importer_;
  int import_generation_ = 0;  // the document's generation when the import going on began
  SeamProposals proposals_{&doc_};
  LivePreview preview_{&doc_};
  std::shared_ptr<const PipelineResult> result_;
  std::shared_ptr<const ImportedModel> imported_;  // with flattened_: the imported model on show
  std::shared_ptr<const FlattenResult> flattened_;
  std::array<SketchCanvas*, 3> canvases_{};
  ModelView* model_view_ = nullptr;
  PatternView* pattern_view_ = nullptr;
  QPlainTextEdit* report_ = nullptr;
  QTabWidget* results_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* cursor_ = nullptr;
  QActionGroup* tools_ = nullptr;
  QAction* run_ = nullptr;
  QAction* cancel_ = nullptr;
  QAction* suggest_ = nullptr;
  QAction* accept_ = nullptr;
  QAction* reject_ = nullptr;
  QAction* symmetric_ = nullptr;  // the toolbar's Symmetric toggle
  QMenu* recent_ = nullptr;
  QSplitter* top_row_ = nullptr;
  QSplitter* bottom_row_ = nullptr;
  bool maximised_ = false;
};

}  // namespace sf::gui

// The live model: after each edit of the drawing (a stroke finished, undone, moved) the model is
// rebuilt in the background at a preview resolution (edges kCoarser times the project's
// target_edge_mm, at most kIterations loop iterations), so the 3D view and the patterns follow
// the pen: the boot previews in about 0.2 s (1314 vertices) where its full run takes 0.7 s. A burst of edits runs once (a
// short wait after the last), and an edit during a run cancels it and runs the newer drawing.
// A drawing that does not validate yet (one view drawn, a stroke left open) is not run.
#pragma once

#include "app/gui/document.h"
#include "app/gui/pipeline_runner.h"

#include <QObject>
#include <QTimer>

#include <memory>

namespace sf::gui {

class LivePreview : public QObject {
  Q_OBJECT
 public:
  static constexpr double kCoarser = 2.0;
  static constexpr int kIterations = 4;
  static constexpr int kWaitMs = 40;  // after the last edit

  explicit LivePreview(Document* doc, QObject* parent = nullptr);
  ~LivePreview() override;

  void setEnabled(bool on);
  bool enabled() const { return enabled_; }
  // A full run starts: the preview's run is cancelled and nothing is pending.
  void stop();
  bool busy() const { return awaiting_ || timer_.isActive(); }  // a preview is due
  bool running() const { return runner_.isRunning(); }
  // The last preview shown (of the drawing as it was then), or null.
  const PipelineResult* last() const { return last_.get(); }
  int runsStarted() const { return started_; }
  int runsSuperseded() const { return superseded_; }

 signals:
  // A preview of the drawing as it is now (no edit came after it started).
  void ready(std::shared_ptr<const sf::PipelineResult> result);

 private:
  void start();
  void onFinished(std::shared_ptr<const PipelineResult> result);

  Document* doc_;
  PipelineRunner runner_;
  QTimer timer_;
  std::shared_ptr<const PipelineResult> last_;
  bool enabled_ = true;
  bool again_ = false;  // the drawing changed during the run: run it again when it ends
  bool awaiting_ = false;  // a run started whose result has not been handled (it may have ended)
  int started_ = 0, superseded_ = 0;
};

}  // namespace sf::gui

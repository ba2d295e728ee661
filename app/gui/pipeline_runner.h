// Runs the pipeline in a worker thread so the canvases stay responsive: progress lines arrive
// as signals, cancel() stops the run at the next stage or iteration.
#pragma once

#include "pipeline/pipeline.h"

#include <QObject>
#include <QThread>

#include <atomic>
#include <memory>

namespace sf::gui {

class PipelineRunner : public QObject {
  Q_OBJECT
 public:
  explicit PipelineRunner(QObject* parent = nullptr);
  ~PipelineRunner() override;

  bool isRunning() const { return thread_ && thread_->isRunning(); }
  // Runs `sketch` with `options` (their progress and cancelled are the runner's); ignored while
  // a run is going on.
  void start(const Sketch& sketch, const PipelineOptions& options = {});
  void cancel() { cancelled_ = true; }
  // Blocks until the current run, if any, has ended (tests, closing the window).
  void wait();

 signals:
  void progress(QString line);
  void finished(std::shared_ptr<const sf::PipelineResult> result);

 private:
  QThread* thread_ = nullptr;
  std::atomic<bool> cancelled_{false};
};

}  // namespace sf::gui

#include "app/gui/pipeline_runner.h"

namespace sf::gui {

PipelineRunner::PipelineRunner(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<const sf::PipelineResult>>();
}

PipelineRunner::~PipelineRunner() {
  cancel();
  wait();
}

void PipelineRunner::start(const Sketch& sketch, const PipelineOptions& base) {
  if (isRunning()) return;
  wait();
  cancelled_ = false;
  thread_ = QThread::create([this, sketch, base] {
    PipelineOptions options = base;
    options.progress = [this](const std::string& line) { emit progress(QString::fromStdString(line)); };
    options.cancelled = [this] { return cancelled_.load(); };
    auto result = std::make_shared<const PipelineResult>(runPipeline(sketch, options));
    emit finished(result);
  });
  thread_->start();
}

void PipelineRunner::wait() {
  if (!thread_) return;
  thread_->wait();
  delete thread_;
  thread_ = nullptr;
}

}  // namespace sf::gui

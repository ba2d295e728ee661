#include "app/gui/live_preview.h"

#include "sketch/conditioning.h"
#include "sketch/validate_sketch.h"

namespace sf::gui {

LivePreview::LivePreview(Document* doc, QObject* parent) : QObject(parent), doc_(doc) {
  timer_.setSingleShot(true);
  timer_.setInterval(kWaitMs);
  connect(&timer_, &QTimer::timeout, this, &LivePreview::start);
  connect(doc_, &Document::changed, this, [this] {
    if (!enabled_) return;
    if (runner_.isRunning()) {
      again_ = true;
      runner_.cancel();
    }
    timer_.start();
  });
  connect(&runner_, &PipelineRunner::finished, this, &LivePreview::onFinished);
}

LivePreview::~LivePreview() { runner_.cancel(); }

void LivePreview::setEnabled(bool on) {
  enabled_ = on;
  if (!on) stop();
}

void LivePreview::stop() {
  timer_.stop();
  again_ = false;
  runner_.cancel();
}

void LivePreview::start() {
  if (runner_.isRunning()) {  // the cancelled run ends first; onFinished starts the newer drawing
    again_ = true;
    return;
  }
  Diagnostics diag;
  if (!validateSketch(asModelled(doc_->sketch()), diag)) return;  // not a drawing to model yet
  Sketch coarse = doc_->sketch();
  coarse.settings.target_edge_mm *= kCoarser;
  coarse.settings.max_iterations = std::min(kIterations, coarse.settings.max_iterations);
  ++started_;
  awaiting_ = true;
  runner_.start(coarse);
}

void LivePreview::onFinished(std::shared_ptr<const PipelineResult> result) {
  runner_.wait();
  awaiting_ = false;
  if (again_) {  // superseded by a newer edit: its result is of an older drawing
    again_ = false;
    ++superseded_;
    if (enabled_ && !timer_.isActive()) start();
    return;
  }
  bool cancelled = false;
  for (const Diagnostic& d : result->diag.errors) cancelled = cancelled || d.code == Code::Cancelled;
  if (cancelled) return;  // stopped for a full run
  last_ = result;
  emit ready(result);
}

}  // namespace sf::gui

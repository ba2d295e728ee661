#include "app/gui/seam_proposals.h"

#include "app/gui/sketch_commands.h"

namespace sf::gui {

SeamProposals::SeamProposals(Document* doc, QObject* parent) : QObject(parent), doc_(doc) {
  connect(doc_, &Document::changed, this, [this] {
    if (applying_) return;
    cancelled_ = true;
    clear();
  });
}

SeamProposals::~SeamProposals() {
  cancelled_ = true;
  if (worker_) worker_->wait();
}

void SeamProposals::suggest(std::shared_ptr<const PipelineResult> result) {
  if (worker_ || !result) return;
  cancelled_ = false;
  worker_ = QThread::create([this, result, sketch = doc_->sketch()] {
    SuggestionOptions options;
    options.cancelled = [this] { return cancelled_.load(); };
    auto found = std::make_shared<CutSuggestions>(
        suggestCuts(result->model, result->unfolding, sketch, result->developability.defect_deg_per_m2, options));
    // Handed to the window's thread; dropped there if the drawing was edited meanwhile.
    QMetaObject::invokeMethod(this, [this, found] { finish(found); }, Qt::QueuedConnection);
  });
  worker_->start();
}

void SeamProposals::finish(std::shared_ptr<CutSuggestions> found) {
  worker_->wait();
  delete worker_;
  worker_ = nullptr;
  if (cancelled_) return;
  if (!found->cuts.empty()) current_ = std::move(*found);
  else current_.reset();
  emit changed();
  emit suggested(current_.has_value());
}

void SeamProposals::accept() {
  if (!current_) return;
  applying_ = true;
  doc_->undoStack()->beginMacro(QString("Add %1 suggested seam(s)").arg(current_->cuts.size()));
  for (const SuggestedCut& c : current_->cuts)
    for (const auto& [view, stroke] : seamStrokes(c)) doc_->undoStack()->push(new AddStrokeCommand(doc_, view, stroke));
  doc_->undoStack()->endMacro();
  applying_ = false;
  clear();
}

void SeamProposals::reject() { clear(); }

void SeamProposals::clear() {
  if (!current_) return;
  current_.reset();
  emit changed();
}

std::vector<Stroke> SeamProposals::strokes(View view) const {
  std::vector<Stroke> out;
  if (current_)
    for (const SuggestedCut& c : current_->cuts)
      for (const auto& [in, stroke] : seamStrokes(c))
        if (in == view) out.push_back(stroke);
  return out;
}

}  // namespace sf::gui

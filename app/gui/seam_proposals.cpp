#include "app/gui/seam_proposals.h"

#include "app/gui/sketch_commands.h"

namespace sf::gui {

SeamProposals::SeamProposals(Document* doc, QObject* parent) : QObject(parent), doc_(doc) {
  connect(doc_, &Document::changed, this, [this] {
    if (!applying_) clear();
  });
}

bool SeamProposals::suggest(const PipelineResult& result) {
  current_ = suggestCuts(result.model, result.unfolding, doc_->sketch(), result.developability.defect_deg_per_m2);
  if (current_->cuts.empty()) current_.reset();
  emit changed();
  return current_.has_value();
}

void SeamProposals::accept() {
  if (!current_) return;
  applying_ = true;
  doc_->undoStack()->beginMacro(QString("Add %1 suggested seam(s)").arg(current_->cuts.size()));
  for (const SuggestedCut& c : current_->cuts) doc_->undoStack()->push(new AddStrokeCommand(doc_, c.view, seamStroke(c)));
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
      if (c.view == view) out.push_back(seamStroke(c));
  return out;
}

}  // namespace sf::gui

// Run > Suggest seams: the seams and darts suggested for the last run's distorted patterns
// (suggest/cut_suggestion.h), held as proposals until the designer accepts them (one undoable
// edit adding them as seam strokes) or rejects them. Any edit of the drawing drops them: they
// were found on the model of the drawing as it was.
#pragma once

#include "app/gui/document.h"
#include "pipeline/pipeline.h"

#include <QObject>
#include <QThread>

#include <atomic>
#include <memory>
#include <optional>

namespace sf::gui {

class SeamProposals : public QObject {
  Q_OBJECT
 public:
  explicit SeamProposals(Document* doc, QObject* parent = nullptr);
  ~SeamProposals() override;  // a search going on is cancelled and waited for

  // Starts looking for cuts on `result` (a run of the document's current sketch) in a worker
  // thread (the bag's take tens of seconds); ignored while one is going on. suggested() follows,
  // unless the drawing is edited first (the search is then cancelled: its cuts would be for a
  // drawing that is gone).
  void suggest(std::shared_ptr<const PipelineResult> result);
  bool busy() const { return worker_ != nullptr; }
  void accept();  // adds them to the document as one undoable edit
  void reject();
  const std::optional<CutSuggestions>& current() const { return current_; }
  std::vector<Stroke> strokes(View view) const;  // the proposals drawn in a view

 signals:
  void changed();
  void suggested(bool any);  // a search ended on the drawing as it is; any: it found cuts

 private:
  void clear();
  void finish(std::shared_ptr<CutSuggestions> found);
  Document* doc_;
  std::optional<CutSuggestions> current_;
  QThread* worker_ = nullptr;
  std::atomic<bool> cancelled_{false};
  bool applying_ = false;  // the document's change is our own accept
};

}  // namespace sf::gui

// Run > Suggest seams: the seams and darts suggested for the last run's distorted patterns
// (suggest/cut_suggestion.h), held as proposals until the designer accepts them (one undoable
// edit adding them as seam strokes) or rejects them. Any edit of the drawing drops them: they
// were found on the model of the drawing as it was.
#pragma once

#include "app/gui/document.h"
#include "pipeline/pipeline.h"

#include <QObject>

#include <optional>

namespace sf::gui {

class SeamProposals : public QObject {
  Q_OBJECT
 public:
  explicit SeamProposals(Document* doc, QObject* parent = nullptr);

  // Suggests cuts on `result` (a run of the document's current sketch); true when there are any.
  bool suggest(const PipelineResult& result);
  void accept();  // adds them to the document as one undoable edit
  void reject();
  const std::optional<CutSuggestions>& current() const { return current_; }
  std::vector<Stroke> strokes(View view) const;  // the proposals drawn in a view

 signals:
  void changed();

 private:
  void clear();
  Document* doc_;
  std::optional<CutSuggestions> current_;
  bool applying_ = false;  // the document's change is our own accept
};

}  // namespace sf::gui

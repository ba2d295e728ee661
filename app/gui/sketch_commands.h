// The undoable edits of a sketch (strokes, pairs, background art). Each keeps what it needs to
// undo itself exactly.
#pragma once

#include "app/gui/document.h"

#include <QUndoCommand>

namespace sf::gui {

// Adds `stroke` at the end of a view's strokes.
class AddStrokeCommand : public QUndoCommand {
 public:
  AddStrokeCommand(Document* doc, View view, Stroke stroke);
  void redo() override;
  void undo() override;

 private:
  Document* doc_;
  View view_;
  Stroke stroke_;
};

// Removes the stroke at `index` (and clears the pair of its partner).
class RemoveStrokeCommand : public QUndoCommand {
 public:
  RemoveStrokeCommand(Document* doc, View view, int index);
  void redo() override;
  void undo() override;

 private:
  Document* doc_;
  View view_;
  int index_;
  Stroke stroke_;
  std::string partner_;  // the id whose `pair` pointed at the removed stroke
};

// Replaces the stroke at `index` by `after` (a move, a flipped fold, a new pair).
class ChangeStrokeCommand : public QUndoCommand {
 public:
  ChangeStrokeCommand(Document* doc, View view, int index, Stroke after, const QString& text);
  void redo() override;
  void undo() override;

 private:
  Document* doc_;
  View view_;
  int index_;
  Stroke before_, after_;
};

// Sets or clears the pairing of two strokes in different views (both ends of the link). Pairing
// a stroke that was paired elsewhere unpairs its former partner too, so no pair points one way.
class PairStrokesCommand : public QUndoCommand {
 public:
  PairStrokesCommand(Document* doc, const std::string& a, const std::string& b, bool pair);
  void redo() override;
  void undo() override;

 private:
  void set(const std::string& pair_of_a, const std::string& pair_of_b);
  Document* doc_;
  std::string a_, b_;
  bool pair_;
  std::string old_a_, old_b_;
  std::vector<std::pair<std::string, std::string>> former_;  // (former partner, the stroke it pointed at)
};

// Sets, moves or removes a view's background art.
class SetBackgroundCommand : public QUndoCommand {
 public:
  SetBackgroundCommand(Document* doc, View view, std::optional<Background> after, const QString& text = "Set background");
  void redo() override;
  void undo() override;

 private:
  void set(const std::optional<Background>& b);
  Document* doc_;
  View view_;
  std::optional<Background> before_, after_;
};

// Replaces the sketch's `pieces` (a piece named, renamed or given a quantity).
class SetPiecesCommand : public QUndoCommand {
 public:
  SetPiecesCommand(Document* doc, std::vector<PieceLabel> after, const QString& text);
  void redo() override;
  void undo() override;

 private:
  Document* doc_;
  std::vector<PieceLabel> before_, after_;
};

// Sets the design's symmetry (docs/format.md `symmetry`).
class SetSymmetryCommand : public QUndoCommand {
 public:
  SetSymmetryCommand(Document* doc, Symmetry after);
  void redo() override;
  void undo() override;

 private:
  Document* doc_;
  Symmetry before_, after_;
};

}  // namespace sf::gui

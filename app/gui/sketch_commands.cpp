#include "app/gui/sketch_commands.h"

namespace sf::gui {
namespace {

Stroke* strokeById(Sketch& sketch, const std::string& id) {
  const auto ref = findStroke(sketch, id);
  return ref ? &sketch.view(ref->view).strokes[static_cast<size_t>(ref->stroke)] : nullptr;
}

}  // namespace

AddStrokeCommand::AddStrokeCommand(Document* doc, View view, Stroke stroke)
    : QUndoCommand(QString("Draw %1").arg(QString::fromStdString(stroke.id))), doc_(doc), view_(view), stroke_(std::move(stroke)) {}

void AddStrokeCommand::redo() {
  doc_->editableSketch().view(view_).strokes.push_back(stroke_);
  doc_->notify();
}

void AddStrokeCommand::undo() {
  doc_->editableSketch().view(view_).strokes.pop_back();
  doc_->notify();
}

RemoveStrokeCommand::RemoveStrokeCommand(Document* doc, View view, int index)
    : doc_(doc), view_(view), index_(index), stroke_(doc->sketch().view(view).strokes[static_cast<size_t>(index)]) {
  setText(QString("Erase %1").arg(QString::fromStdString(stroke_.id)));
}

void RemoveStrokeCommand::redo() {
  Sketch& s = doc_->editableSketch();
  auto& strokes = s.view(view_).strokes;
  strokes.erase(strokes.begin() + index_);
  partner_.clear();
  if (!stroke_.pair.empty())
    if (Stroke* p = strokeById(s, stroke_.pair); p && p->pair == stroke_.id) partner_ = p->id, p->pair.clear();
  doc_->notify();
}

void RemoveStrokeCommand::undo() {
  Sketch& s = doc_->editableSketch();
  auto& strokes = s.view(view_).strokes;
  strokes.insert(strokes.begin() + index_, stroke_);
  if (!partner_.empty())
    if (Stroke* p = strokeById(s, partner_)) p->pair = stroke_.id;
  doc_->notify();
}

ChangeStrokeCommand::ChangeStrokeCommand(Document* doc, View view, int index, Stroke after, const QString& text)
    : QUndoCommand(text), doc_(doc), view_(view), index_(index),
      before_(doc->sketch().view(view).strokes[static_cast<size_t>(index)]), after_(std::move(after)) {}

void ChangeStrokeCommand::redo() {
  doc_->editableSketch().view(view_).strokes[static_cast<size_t>(index_)] = after_;
  doc_->notify();
}

void ChangeStrokeCommand::undo() {
  doc_->editableSketch().view(view_).strokes[static_cast<size_t>(index_)] = before_;
  doc_->notify();
}

PairStrokesCommand::PairStrokesCommand(Document* doc, const std::string& a, const std::string& b, bool pair)
    : QUndoCommand(QString(pair ? "Pair %1 with %2" : "Unpair %1 and %2").arg(QString::fromStdString(a), QString::fromStdString(b))),
      doc_(doc), a_(a), b_(b), pair_(pair) {
  Sketch& s = doc->editableSketch();
  if (Stroke* p = strokeById(s, a)) old_a_ = p->pair;
  if (Stroke* p = strokeById(s, b)) old_b_ = p->pair;
  for (const auto& [former, of] : {std::pair{old_a_, a}, std::pair{old_b_, b}})
    if (pair && !former.empty() && former != a && former != b)
      if (const Stroke* p = strokeById(s, former); p && p->pair == of) former_.push_back({former, of});
}

void PairStrokesCommand::set(const std::string& pair_of_a, const std::string& pair_of_b) {
  Sketch& s = doc_->editableSketch();
  if (Stroke* p = strokeById(s, a_)) p->pair = pair_of_a;
  if (Stroke* p = strokeById(s, b_)) p->pair = pair_of_b;
  doc_->notify();
}

void PairStrokesCommand::redo() {
  for (const auto& f : former_)
    if (Stroke* p = strokeById(doc_->editableSketch(), f.first)) p->pair.clear();
  pair_ ? set(b_, a_) : set({}, {});
}

void PairStrokesCommand::undo() {
  for (const auto& [former, of] : former_)
    if (Stroke* p = strokeById(doc_->editableSketch(), former)) p->pair = of;
  set(old_a_, old_b_);
}

SetBackgroundCommand::SetBackgroundCommand(Document* doc, View view, std::optional<Background> after, const QString& text)
    : QUndoCommand(text), doc_(doc), view_(view), before_(doc->sketch().view(view).background), after_(std::move(after)) {}

void SetBackgroundCommand::redo() { set(after_); }
void SetBackgroundCommand::undo() { set(before_); }

void SetBackgroundCommand::set(const std::optional<Background>& b) {
  doc_->editableSketch().view(view_).background = b;
  doc_->notify();
}

SetPiecesCommand::SetPiecesCommand(Document* doc, std::vector<PieceLabel> after, const QString& text)
    : QUndoCommand(text), doc_(doc), before_(doc->sketch().pieces), after_(std::move(after)) {}

void SetPiecesCommand::redo() {
  doc_->editableSketch().pieces = after_;
  doc_->notify();
}

void SetPiecesCommand::undo() {
  doc_->editableSketch().pieces = before_;
  doc_->notify();
}

SetSymmetryCommand::SetSymmetryCommand(Document* doc, Symmetry after)
    : QUndoCommand(after == Symmetry::X ? "Symmetric about x = 0" : "Not symmetric"), doc_(doc), before_(doc->sketch().symmetry), after_(after) {}

void SetSymmetryCommand::redo() {
  doc_->editableSketch().symmetry = after_;
  doc_->notify();
}

void SetSymmetryCommand::undo() {
  doc_->editableSketch().symmetry = before_;
  doc_->notify();
}

}  // namespace sf::gui

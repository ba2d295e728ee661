#include "app/gui/sketch_canvas.h"

#include "app/gui/outline_seam_drawing.h"
#include "app/gui/sketch_commands.h"
#include "sketch/freehand.h"
#include "sketch/outline.h"
#include "sketch/stroke_loops.h"
#include "sketch/stroke_snapping.h"
#include "sketch/symmetry.h"
#include "sketch/view_frame.h"

#include <QContextMenuEvent>
#include <QDir>
#include <QMenu>
#include <QMimeData>
#include <QPainter>
#include <QPainterPath>

#include <cmath>

namespace sf::gui {
namespace {

constexpr double kSnapPx = 12;        // endpoints this close to a partner's extent snap onto it
constexpr double kVertexSnapPx = 0.5;  // silhouette points this close to another view's vertex heights go there
// Seam and border ends this close to an outline, a border or an outline's corner end on it:
// 3 mm at the usual 2 px/mm, conditioning's kEndReach_mm.
constexpr double kOutlineSnapPx = 6;
// How far an outline drawn with the pen may run on over its start and be joined there (15 mm at
// the usual 2 px/mm; conditioning joins a file's trace within kMaxLoopOverrun_mm).
constexpr double kLoopOverrunPx = 30;
constexpr double kGrabPx = 8;         // a press this close to a point of the selected stroke takes that point
constexpr double kFollowOutlinePx = 6;  // a border or seam this close to an outline all along follows it
constexpr double kOutlineSeamInsetPx = 3;  // a seam along the outline is drawn this far inside it

QColor colourOf(StrokeType t) {
  switch (t) {
    case StrokeType::Silhouette: return Qt::black;
    case StrokeType::Border: return QColor(0xe0, 0xb0, 0x00);
    case StrokeType::Seam: return QColor(0xc8, 0x9c, 0x00);
    case StrokeType::Fold: return QColor(0xd0, 0x20, 0x20);
  }
  return Qt::black;
}

StrokeType typeOf(Tool t) {
  switch (t) {
    case Tool::Border: return StrokeType::Border;
    case Tool::Seam: return StrokeType::Seam;
    case Tool::Fold: return StrokeType::Fold;
    default: return StrokeType::Silhouette;
  }
}

bool isPen(Tool t) { return t == Tool::Silhouette || t == Tool::Border || t == Tool::Seam || t == Tool::Fold; }

}  // namespace

SketchCanvas::SketchCanvas(Document* doc, View view, QWidget* parent) : QWidget(parent), doc_(doc), view_(view) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setAcceptDrops(true);
  setMinimumSize(200, 150);
  setObjectName(QString("canvas-") + viewName(view));
  connect(doc_, &Document::changed, this, qOverload<>(&QWidget::update));
  // A problem found by a run belongs to the drawing it ran on; which seams run along the outline
  // is found once per edit, not on every repaint.
  connect(doc_, &Document::changed, this, [this] { problems_.clear(), outline_seams_ = outlineSeamIds(doc_->sketch(), view_); });
  outline_seams_ = outlineSeamIds(doc_->sketch(), view_);
}

QPointF SketchCanvas::toWidget(const Eigen::Vector2d& mm) const {
  return {width() / 2.0 + (mm.x() - center_.x()) * scale_, height() / 2.0 - (mm.y() - center_.y()) * scale_};
}

Eigen::Vector2d SketchCanvas::toMm(const QPointF& px) const {
  return {center_.x() + (px.x() - width() / 2.0) / scale_, center_.y() - (px.y() - height() / 2.0) / scale_};
}

SketchCanvas::ViewPlacement SketchCanvas::fittedPlacement() const {
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const Stroke& s : doc_->sketch().view(view_).strokes)
    for (const auto& p : s.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (lo.x() > hi.x()) lo = {-100, -20}, hi = {100, 180};
  const Eigen::Vector2d size = (hi - lo).cwiseMax(Eigen::Vector2d(10, 10)) * 1.25;
  return {std::min(width() / size.x(), height() / size.y()), 0.5 * (lo + hi)};
}

void SketchCanvas::place(const ViewPlacement& p) {
  scale_ = p.scale;
  center_ = p.center;
  update();
}

void SketchCanvas::fitToDrawing() {
  place(fittedPlacement());
  moved();
}

void SketchCanvas::follow(View from, double scale, double center_u, double center_v) {
  // The axis both views show keeps its centre; the other stays where this canvas has it.
  const int world = sharedAxis(from, view_);
  scale_ = scale;
  if (world >= 0) {
    const double shared = ViewFrame::of(from).canvasCoordinate(world) == 0 ? center_u : center_v;
    center_[ViewFrame::of(view_).canvasCoordinate(world)] = shared;
  }
  update();
}

void SketchCanvas::moved() {
  update();
  emit viewMoved(view_, scale_, center_.x(), center_.y());
}

int SketchCanvas::strokeAt(const QPointF& px, double radius_px) const {
  const Eigen::Vector2d q = toMm(px);
  int best = -1;
  double best_d = radius_px / scale_;
  const auto& strokes = doc_->sketch().view(view_).strokes;
  for (size_t i = 0; i < strokes.size(); ++i) {
    // A feature drawn along a silhouette (a border on its top edge) wins where both are as near.
    const double d = distanceToPolyline(strokes[i].points, strokes[i].closed, q) +
                     (strokes[i].type == StrokeType::Silhouette ? 2.0 / scale_ : 0.0);
    if (d < best_d) best_d = d, best = static_cast<int>(i);
  }
  return best;
}

const QImage* SketchCanvas::backgroundImage() {
  const auto& bg = doc_->sketch().view(view_).background;
  if (!bg) return nullptr;
  const QString path = QDir(doc_->folder()).filePath(QString::fromStdString(bg->image));
  if (path != image_path_) image_path_ = path, image_ = QImage(path);
  return image_.isNull() ? nullptr : &image_;
}

void SketchCanvas::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  p.setRenderHint(QPainter::Antialiasing);
  if (const QImage* img = backgroundImage()) {
    const Background& bg = *doc_->sketch().view(view_).background;
    const Eigen::Vector2d size = Eigen::Vector2d(img->width(), img->height()) * bg.mm_per_px;
    const QPointF top_left = toWidget(bg.origin_mm + Eigen::Vector2d(0, size.y()));
    const QPointF bottom_right = toWidget(bg.origin_mm + Eigen::Vector2d(size.x(), 0));
    p.setOpacity(bg.opacity);
    p.drawImage(QRectF(top_left, bottom_right), *img);
    p.setOpacity(1);
  }
  // Axes through the origin, and the view's name.
  p.setPen(QPen(QColor(220, 220, 220), 1));
  const QPointF o = toWidget(Eigen::Vector2d::Zero());
  p.drawLine(QPointF(0, o.y()), QPointF(width(), o.y()));
  p.drawLine(QPointF(o.x(), 0), QPointF(o.x(), height()));
  p.setPen(Qt::darkGray);
  p.drawText(8, 18, QString(viewName(view_)));
  for (const Stroke& s : doc_->sketch().view(view_).strokes) {
    if (s.points.empty()) continue;
    // A seam along the outline is drawn just inside it, so that both lines show.
    const bool along_outline = outline_seams_.count(s.id) > 0;
    Stroke shown = s;
    if (along_outline) shown.points = insetIntoOutlines(doc_->sketch(), view_, s.points, kOutlineSeamInsetPx / scale_);
    const QPainterPath path = strokePath(shown);
    QPen pen(colourOf(s.type), s.type == StrokeType::Silhouette ? 2.2 : 2.0);
    if (s.type == StrokeType::Seam) pen.setStyle(Qt::DashLine);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
    if (s.type == StrokeType::Fold && s.points.size() >= 2) {
      // The drawing direction as an arrow at the middle, with the bulge beside it.
      const size_t m = s.points.size() / 2;
      const QPointF a = toWidget(s.points[m - 1]), b = toWidget(s.points[m]);
      const QPointF d = b - a;
      const double len = std::hypot(d.x(), d.y());
      if (len > 0) {
        const QPointF t = d / len * 9, n(-t.y() * 0.5, t.x() * 0.5);
        p.drawLine(b, b - t + n);
        p.drawLine(b, b - t - n);
        p.drawText(b + QPointF(6, -6), s.bulge == Bulge::Out ? "out" : "in");
      }
    }
    if (!s.pair.empty()) p.drawText(toWidget(s.points.front()) + QPointF(4, 12), QString::fromStdString("↔ " + s.pair));
    if (along_outline) {  // centred on the seam's middle, inside the outline
      const QString label = QString::fromStdString(s.id) + ": " + outlineSeamLabel(doc_->sketch(), view_);
      const QPointF at = toWidget(outlineSeamLabelPoint(doc_->sketch(), view_, s, 16 / scale_));
      p.drawText(at - QPointF(p.fontMetrics().horizontalAdvance(label) / 2.0, -4), label);
    }
  }
  // A symmetric design's mirror images (the front and top views show x as u; the side view's
  // strokes lie on both sides already, seen through).
  if (doc_->sketch().symmetry == Symmetry::X && view_ != View::Side)
    for (Stroke s : doc_->sketch().view(view_).strokes) {
      s.points = mirrored(std::move(s.points));
      QPen pen(colourOf(s.type).lighter(160), 1.2, Qt::DotLine);
      p.setPen(pen);
      p.setBrush(Qt::NoBrush);
      p.drawPath(strokePath(s));
    }
  paintProblems(p);
  paintProposals(p);
  // While a stroke is drawn: the extent of its candidate partners (for a silhouette, the other
  // views' outlines), to end it on.
  if (isPen(tool_) && !trace_.empty()) {
    p.setPen(QPen(QColor(80, 140, 255), 1, Qt::DotLine));
    for (const PartnerExtent& e : partnerExtents(doc_->sketch(), view_, typeOf(tool_)))
      for (double c : {e.lo, e.hi}) {
        Eigen::Vector2d mm = Eigen::Vector2d::Zero();
        mm[e.canvas_axis] = c;
        const QPointF w = toWidget(mm);
        if (e.canvas_axis == 0) p.drawLine(QPointF(w.x(), 0), QPointF(w.x(), height()));
        else p.drawLine(QPointF(0, w.y()), QPointF(width(), w.y()));
      }
    p.setPen(QPen(Qt::gray, 1.5));
    for (size_t i = 1; i < trace_.size(); ++i) p.drawLine(toWidget(trace_[i - 1]), toWidget(trace_[i]));
  }
}

QPainterPath SketchCanvas::strokePath(const Stroke& s) const {
  QPainterPath path(toWidget(s.points[0]));
  for (size_t i = 1; i < s.points.size(); ++i) path.lineTo(toWidget(s.points[i]));
  if (s.closed) path.closeSubpath();
  return path;
}

void SketchCanvas::setProblems(const Diagnostics& diag) {
  problems_.clear();
  for (bool error : {true, false})
    for (const Diagnostic& d : error ? diag.errors : diag.warnings)
      for (const Stroke& s : doc_->sketch().view(view_).strokes)
        if (!d.stroke.empty() && s.id == d.stroke) problems_.push_back({d, error});
  update();
}

void SketchCanvas::setProposals(std::vector<Stroke> proposals) {
  proposals_ = std::move(proposals);
  update();
}

void SketchCanvas::paintProposals(QPainter& p) {
  const QColor colour(200, 0, 160);
  for (const Stroke& s : proposals_) {
    if (s.points.size() < 2) continue;
    p.setPen(QPen(colour, 2.5, Qt::DashLine, Qt::RoundCap));
    p.setBrush(Qt::NoBrush);
    p.drawPath(strokePath(s));
    p.drawText(toWidget(s.points.back()) + QPointF(6, -6), QString::fromStdString(s.id));
  }
}

void SketchCanvas::paintProblems(QPainter& p) {
  const QFontMetrics metrics(font());
  for (const auto& [d, error] : problems_) {
    const Stroke* stroke = nullptr;
    for (const Stroke& s : doc_->sketch().view(view_).strokes)
      if (s.id == d.stroke) stroke = &s;
    if (!stroke || stroke->points.empty()) continue;
    const QColor colour = error ? QColor(220, 30, 30) : QColor(230, 140, 0);
    const QPainterPath path = strokePath(*stroke);
    QColor halo = colour;
    halo.setAlpha(90);
    p.setPen(QPen(halo, 9, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
    // The message in a box beside the stroke's first point, kept inside the canvas.
    const QString text = QString::fromStdString(d.stroke + ": " + d.message);
    QRect box = metrics.boundingRect(QRect(0, 0, 280, 2000), Qt::TextWordWrap, text).adjusted(-6, -4, 6, 4);
    QPointF at = toWidget(stroke->points[0]) + QPointF(10, 10);
    at.setX(std::clamp(at.x(), 4.0, std::max(4.0, width() - box.width() - 4.0)));
    at.setY(std::clamp(at.y(), 24.0, std::max(24.0, height() - box.height() - 4.0)));
    box.moveTopLeft(at.toPoint());
    p.setPen(QPen(colour, 1.5));
    p.setBrush(QColor(255, 255, 255, 235));
    p.drawRoundedRect(box, 4, 4);
    p.setPen(Qt::black);
    p.drawText(box.adjusted(6, 4, -6, -4), Qt::TextWordWrap, text);
  }
}

void SketchCanvas::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::MiddleButton) {
    pan_from_ = e->position();
    return;
  }
  if (e->button() != Qt::LeftButton) return;
  const Eigen::Vector2d q = toMm(e->position());
  if (isPen(tool_)) {
    trace_ = {q};
  } else if (tool_ == Tool::Eraser) {
    if (int i = strokeAt(e->position()); i >= 0) doc_->undoStack()->push(new RemoveStrokeCommand(doc_, view_, i));
  } else if (tool_ == Tool::Select) {
    dragging_ = strokeAt(e->position());
    dragging_point_ = -1;
    if (dragging_ >= 0) {
      // A press within a few pixels of one of the stroke's points takes that point.
      const auto& points = doc_->sketch().view(view_).strokes[static_cast<size_t>(dragging_)].points;
      double best = kGrabPx / scale_;
      for (size_t i = 0; i < points.size(); ++i)
        if ((points[i] - q).norm() < best) best = (points[i] - q).norm(), dragging_point_ = static_cast<int>(i);
    }
    dragging_art_ = dragging_ < 0 && doc_->sketch().view(view_).background.has_value();
    drag_from_ = q;
  }
}

void SketchCanvas::mouseMoveEvent(QMouseEvent* e) {
  emit cursorMoved(view_, QPointF(toMm(e->position()).x(), toMm(e->position()).y()));
  if (pan_from_) {
    const QPointF d = e->position() - *pan_from_;
    center_ -= Eigen::Vector2d(d.x(), -d.y()) / scale_;
    pan_from_ = e->position();
    moved();
  } else if (!trace_.empty()) {
    trace_.push_back(toMm(e->position()));
    update();
  }
}

void SketchCanvas::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() == Qt::MiddleButton) {
    pan_from_.reset();
    return;
  }
  if (e->button() != Qt::LeftButton) return;
  if (!trace_.empty()) {
    trace_.push_back(toMm(e->position()));
    finishTrace();
  } else if (dragging_art_) {
    dragging_art_ = false;
    Background bg = *doc_->sketch().view(view_).background;
    bg.origin_mm += toMm(e->position()) - drag_from_;
    doc_->undoStack()->push(new SetBackgroundCommand(doc_, view_, bg, "Move background"));
  } else if (dragging_ >= 0) {
    const Eigen::Vector2d offset = toMm(e->position()) - drag_from_;
    if (offset.norm() > 0) {
      Stroke moved = doc_->sketch().view(view_).strokes[static_cast<size_t>(dragging_)];
      if (dragging_point_ >= 0) moved.points[static_cast<size_t>(dragging_point_)] += offset;
      else
        for (auto& p : moved.points) p += offset;
      doc_->undoStack()->push(new ChangeStrokeCommand(doc_, view_, dragging_, moved,
                                                      (dragging_point_ >= 0 ? "Move a point of " : "Move ") + QString::fromStdString(moved.id)));
    }
    dragging_ = -1;
  }
}

void SketchCanvas::finishTrace() {
  const StrokeType type = typeOf(tool_);
  Stroke s;
  s.type = type;
  s.closed = type == StrokeType::Silhouette;  // silhouettes close on release
  // An outline drawn round past its start closes where it began, and the pen's small loops go,
  // as conditioning does (sketch/stroke_loops.h).
  if (s.closed) joinLoopEnds(trace_, kOutlineSnapPx / scale_, kLoopOverrunPx / scale_);
  cutSmallLoops(trace_, s.closed, kOutlineSnapPx / scale_);
  s.points = smoothFreehand(trace_, s.closed, std::max(1.0, 4.0 / scale_));
  trace_.clear();
  update();
  if (s.points.size() < (s.closed ? 3u : 2u)) return;  // a click, not a stroke
  // A silhouette spans the shared axis as the other views' outlines do, its points within half a
  // pixel of their vertices' coordinates there; a feature's ends snap onto a candidate partner's
  // extent, so that a pairing (context menu) matches.
  snapToPartners(s.points, type, partnerExtents(doc_->sketch(), view_, type), kSnapPx / scale_, kVertexSnapPx / scale_);
  // A border or a seam drawn along a silhouette is that part of the outline (an open sole or
  // top; a gusset's seam, or drawn all the way round, a round end's).
  if (type == StrokeType::Border || type == StrokeType::Seam)
    for (const Stroke& other : doc_->sketch().view(view_).strokes)
      if (other.type == StrokeType::Silhouette)
        if (type == StrokeType::Border) {
          if (auto along = followOutline(s.points, other.points, kFollowOutlinePx / scale_, kOutlineSnapPx / scale_, std::nullopt)) {
            s.points = std::move(*along);
            break;
          }
        } else if (auto along = followOutlineAround(s.points, other.points, kFollowOutlinePx / scale_, kOutlineSnapPx / scale_)) {
          s.points = std::move(along->points);
          s.closed = along->closed;
          break;
        }
  // Seam and border ends snap onto this view's silhouettes and borders when they end a few pixels
  // from one: a seam that stops just short of the outline would leave a slit instead of a cut.
  if (type == StrokeType::Seam || type == StrokeType::Border)
    snapEnds(s.points, doc_->sketch().view(view_).strokes, silhouetteOutlines(doc_->sketch(), view_), kOutlineSnapPx / scale_);
  s.id = doc_->newStrokeId(view_, type);
  doc_->undoStack()->push(new AddStrokeCommand(doc_, view_, s));
}

void SketchCanvas::zoomAt(const QPointF& px, double factor) {
  const Eigen::Vector2d before = toMm(px);
  scale_ = std::clamp(scale_ * factor, 0.05, 200.0);
  center_ += before - toMm(px);
  moved();
}

void SketchCanvas::wheelEvent(QWheelEvent* e) {
  const double factor = std::pow(1.0015, e->angleDelta().y());
  const auto& art = doc_->sketch().view(view_).background;
  if (tool_ == Tool::Select && (e->modifiers() & Qt::ControlModifier) && art) {
    // Scale the art about the point under the cursor.
    Background bg = *art;
    const Eigen::Vector2d at = toMm(e->position());
    bg.mm_per_px *= factor;
    bg.origin_mm = at + (bg.origin_mm - at) * factor;
    doc_->undoStack()->push(new SetBackgroundCommand(doc_, view_, bg, "Scale background"));
    return;
  }
  zoomAt(e->position(), factor);
}

void SketchCanvas::mouseDoubleClickEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) emit maximiseToggled(view_);
}

void SketchCanvas::keyPressEvent(QKeyEvent* e) {
  const QPointF middle(width() / 2.0, height() / 2.0);
  const double step = 40 / scale_;
  switch (e->key()) {
    case Qt::Key_Plus: case Qt::Key_Equal: zoomAt(middle, 1.25); break;
    case Qt::Key_Minus: zoomAt(middle, 0.8); break;
    case Qt::Key_Left: center_.x() -= step, moved(); break;
    case Qt::Key_Right: center_.x() += step, moved(); break;
    case Qt::Key_Up: center_.y() += step, moved(); break;
    case Qt::Key_Down: center_.y() -= step, moved(); break;
    case Qt::Key_F: fitToDrawing(); break;
    default: QWidget::keyPressEvent(e);
  }
}

void SketchCanvas::contextMenuEvent(QContextMenuEvent* e) {
  const int i = strokeAt(e->pos());
  if (i < 0) return;
  const Stroke s = doc_->sketch().view(view_).strokes[static_cast<size_t>(i)];
  QMenu menu(this);
  if (s.type == StrokeType::Fold)
    menu.addAction("Flip fold direction", [&] {
      Stroke flipped = s;
      flipped.bulge = s.bulge == Bulge::Out ? Bulge::In : Bulge::Out;
      doc_->undoStack()->push(new ChangeStrokeCommand(doc_, view_, i, flipped, "Flip " + QString::fromStdString(s.id)));
    });
  if (!s.pair.empty())
    menu.addAction("Unpair from " + QString::fromStdString(s.pair),
                   [&] { doc_->undoStack()->push(new PairStrokesCommand(doc_, s.id, s.pair, false)); });
  else if (s.type != StrokeType::Silhouette) {
    QMenu* pair = menu.addMenu("Pair with");
    for (const PartnerExtent& x : partnerExtents(doc_->sketch(), view_, s.type))
      pair->addAction(QString::fromStdString(x.id), [&, id = x.id] { doc_->undoStack()->push(new PairStrokesCommand(doc_, s.id, id, true)); });
    pair->setEnabled(!pair->isEmpty());
  }
  menu.addAction("Delete", [&] { doc_->undoStack()->push(new RemoveStrokeCommand(doc_, view_, i)); });
  menu.exec(e->globalPos());
}

void SketchCanvas::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void SketchCanvas::dropEvent(QDropEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile()) emit backgroundDropped(view_, urls.front().toLocalFile());
}

}  // namespace sf::gui

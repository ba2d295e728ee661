#include "app/gui/pattern_view.h"

#include "io/cutting_drawing.h"
#include "app/render/pattern_painter.h"

#include <QContextMenuEvent>

namespace sf::gui {
namespace {

bool inside(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& q) {
  bool in = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d &a = polygon[i], &b = polygon[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x()) in = !in;
  }
  return in;
}

}  // namespace

PatternView::PatternView(QWidget* parent) : QWidget(parent), errormap_toggle_(new QCheckBox("Error map", this)) {
  setObjectName("pattern-view");
  setMinimumSize(200, 150);
  errormap_toggle_->setObjectName("errormap-toggle");
  errormap_toggle_->setToolTip("Show the patterns coloured by the developability error instead of the cutting sheet");
  errormap_toggle_->move(8, 6);
  connect(errormap_toggle_, &QCheckBox::toggled, this, [this] { update(); });
}

void PatternView::setPatterns(std::optional<io::PatternSheet> errormap, std::optional<CuttingSheet> cutting) {
  errormap_ = std::move(errormap);
  cutting_ = std::move(cutting);
  cutting_drawing_ = cutting_ ? std::optional(io::drawCuttingSheet(*cutting_)) : std::nullopt;
  errormap_toggle_->setEnabled(errormap_ && cutting_drawing_);
  update();
}

bool PatternView::showsErrorMap() const { return shown() && shown() == &*errormap_; }
void PatternView::showErrorMap(bool on) { errormap_toggle_->setChecked(on); }

const io::PatternSheet* PatternView::shown() const {
  if (cutting_drawing_ && !(errormap_ && errormap_toggle_->isChecked())) return &*cutting_drawing_;
  return errormap_ ? &*errormap_ : nullptr;
}

// The sheet fits the widget: `dots` pixels per mm, its lower left corner at `origin` (pixels).
static void fit(const io::PatternSheet& sheet, const QSize& size, double& dots, QPointF& origin) {
  dots = std::min(size.width() / sheet.width_mm, size.height() / sheet.height_mm);
  origin = {(size.width() - dots * sheet.width_mm) / 2, (size.height() - dots * sheet.height_mm) / 2};
}

void PatternView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  const io::PatternSheet* sheet = shown();
  if (!sheet) {
    p.setPen(Qt::darkGray);
    p.drawText(rect(), Qt::AlignCenter, "Run the model to see its patterns");
    return;
  }
  double dots;
  QPointF origin;
  fit(*sheet, size(), dots, origin);
  p.translate(origin);
  render::paintPatternSheet(p, *sheet, dots);
}

const CuttingPiece* PatternView::pieceAt(const QPoint& position) const {
  if (!cutting_ || shown() != &*cutting_drawing_) return nullptr;
  double dots;
  QPointF origin;
  fit(*cutting_drawing_, size(), dots, origin);
  const Eigen::Vector2d at((position.x() - origin.x()) / dots, cutting_drawing_->height_mm - (position.y() - origin.y()) / dots);
  for (const CuttingPiece& piece : cutting_->pieces)
    if (inside(piece.cut_line, at)) return &piece;
  return nullptr;
}

void PatternView::contextMenuEvent(QContextMenuEvent* event) {
  if (const CuttingPiece* piece = pieceAt(event->pos()))
    emit nameRequested(piece->panel, QString::fromStdString(piece->name), piece->quantity, event->globalPos());
}

}  // namespace sf::gui

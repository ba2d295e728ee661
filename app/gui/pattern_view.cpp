#include "app/gui/pattern_view.h"

#include "io/pattern_painter.h"

namespace sf::gui {

PatternView::PatternView(QWidget* parent) : QWidget(parent) {
  setObjectName("pattern-view");
  setMinimumSize(200, 150);
}

void PatternView::setSheet(std::optional<io::PatternSheet> sheet) {
  sheet_ = std::move(sheet);
  update();
}

void PatternView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  if (!sheet_) {
    p.setPen(Qt::darkGray);
    p.drawText(rect(), Qt::AlignCenter, "Run the model to see its patterns");
    return;
  }
  const double dots = std::min(width() / sheet_->width_mm, height() / sheet_->height_mm);
  p.translate((width() - dots * sheet_->width_mm) / 2, (height() - dots * sheet_->height_mm) / 2);
  io::paintPatternSheet(p, *sheet_, dots);
}

}  // namespace sf::gui

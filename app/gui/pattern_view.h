// The pattern view: the run's pattern sheet (ABF++ unfolding coloured by the error map, see
// io/pattern_sheet.h), scaled to fit the widget.
#pragma once

#include "io/pattern_sheet.h"

#include <QWidget>
#include <optional>

namespace sf::gui {

class PatternView : public QWidget {
  Q_OBJECT
 public:
  explicit PatternView(QWidget* parent = nullptr);
  void setSheet(std::optional<io::PatternSheet> sheet);

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  std::optional<io::PatternSheet> sheet_;
};

}  // namespace sf::gui

// The pattern view: the run's cutting sheet (allowances, notches, labels: io/cutting_drawing.h)
// or, toggled, its diagnostic sheet (the patterns coloured by the error map: io/pattern_sheet.h),
// scaled to fit the widget. Right-clicking a piece on the cutting sheet asks to name it.
#pragma once

#include "cutting/cutting_pattern.h"
#include "io/pattern_sheet.h"

#include <QCheckBox>
#include <QWidget>
#include <optional>

namespace sf::gui {

class PatternView : public QWidget {
  Q_OBJECT
 public:
  explicit PatternView(QWidget* parent = nullptr);
  // errormap: the diagnostic sheet; cutting: the sheet as cut (none: only the error map, e.g.
  // for the pieces suggested seams would give).
  void setPatterns(std::optional<io::PatternSheet> errormap, std::optional<CuttingSheet> cutting);
  void clear() { setPatterns(std::nullopt, std::nullopt); }
  bool showsErrorMap() const;
  void showErrorMap(bool on);
  // The cutting piece at a widget position, or null.
  const CuttingPiece* pieceAt(const QPoint& position) const;

 signals:
  // A piece right-clicked on the cutting sheet: its panel label, name and quantity.
  void nameRequested(int panel, QString name, int quantity, QPoint global_position);

 protected:
  void paintEvent(QPaintEvent*) override;
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  const io::PatternSheet* shown() const;
  std::optional<io::PatternSheet> errormap_, cutting_drawing_;
  std::optional<CuttingSheet> cutting_;
  QCheckBox* errormap_toggle_;
};

}  // namespace sf::gui

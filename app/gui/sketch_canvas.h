// One orthographic canvas (front, side or top): draws the view's background art and strokes in
// canvas millimetres (u right, v up; see modeling/sketch/view_frame.h) and turns pen input into
// undoable edits of the Document. Zoom with the wheel or +/-, pan with the middle button or the
// arrow keys, F fits the drawing, a double click maximises the canvas. With the select tool, a
// drag from a stroke's point moves that point, from elsewhere on a stroke the whole stroke, off
// the strokes the background art; Ctrl+wheel scales the art about the cursor. The three canvases
// are one orthographic drawing: when one zooms or pans, the others take its scale and its centre
// along the world axes they share (MainWindow connects viewMoved to follow).
#pragma once

#include "app/gui/document.h"
#include "diagnostics/diagnostic.h"

#include <QImage>
#include <QWidget>

#include <Eigen/Core>
#include <optional>
#include <set>
#include <string>

class QPainter;
class QPainterPath;

namespace sf::gui {

enum class Tool { Silhouette, Border, Seam, Fold, Eraser, Select };

class SketchCanvas : public QWidget {
  Q_OBJECT
 public:
  SketchCanvas(Document* doc, View view, QWidget* parent = nullptr);

  View view() const { return view_; }
  void setTool(Tool tool) { tool_ = tool; }
  // Pixels per mm and the canvas mm at the widget's centre.
  struct ViewPlacement {
    double scale;
    Eigen::Vector2d center;
  };
  ViewPlacement placement() const { return {scale_, center_}; }
  ViewPlacement fittedPlacement() const;  // the placement that fits this view's drawing
  void place(const ViewPlacement& p);      // without telling the other canvases
  void fitToDrawing();                     // fits, and the other canvases follow
  // Takes another canvas's scale, and its centre along the world axes this view shares with it.
  void follow(View from, double scale, double center_u, double center_v);
  // Widget pixels <-> canvas millimetres.
  QPointF toWidget(const Eigen::Vector2d& mm) const;
  Eigen::Vector2d toMm(const QPointF& px) const;
  // Stroke nearest to a widget point within `radius_px`, or -1.
  int strokeAt(const QPointF& px, double radius_px = 10) const;
  // The run's errors and warnings that name a stroke of this view, shown next to it (the stroke
  // haloed, the message beside its first point) until the drawing changes.
  struct Problem {
    Diagnostic diagnostic;
    bool error;  // else a warning
  };
  void setProblems(const Diagnostics& diag);
  const std::vector<Problem>& problems() const { return problems_; }
  // Suggested seams not yet accepted, drawn dashed with their ids (Run > Suggest seams).
  void setProposals(std::vector<Stroke> proposals);
  const std::vector<Stroke>& proposals() const { return proposals_; }

 signals:
  void cursorMoved(View view, QPointF mm);
  void backgroundDropped(View view, QString path);
  void maximiseToggled(View view);
  void viewMoved(View view, double scale, double center_u, double center_v);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void keyPressEvent(QKeyEvent*) override;
  void contextMenuEvent(QContextMenuEvent*) override;
  void dragEnterEvent(QDragEnterEvent*) override;
  void dropEvent(QDropEvent*) override;

 private:
  void finishTrace();
  void zoomAt(const QPointF& px, double factor);
  void moved();  // repaints and emits viewMoved
  void paintProblems(QPainter& p);
  void paintProposals(QPainter& p);
  QPainterPath strokePath(const Stroke& s) const;  // widget pixels; s has at least one point
  const QImage* backgroundImage();

  Document* doc_;
  View view_;
  Tool tool_ = Tool::Silhouette;
  double scale_ = 2.0;                          // pixels per mm
  Eigen::Vector2d center_ = Eigen::Vector2d(0, 60);  // canvas mm at the widget's centre
  std::vector<Eigen::Vector2d> trace_;          // the pen trace being drawn (mm)
  int dragging_ = -1;                           // stroke being moved (select tool)
  int dragging_point_ = -1;                     // its point being moved, or -1 for the whole stroke
  bool dragging_art_ = false;                   // background art being moved (select tool)
  Eigen::Vector2d drag_from_;
  std::optional<QPointF> pan_from_;
  QString image_path_;
  QImage image_;
  std::vector<Problem> problems_;
  std::set<std::string> outline_seams_;  // ids of this view's seams along its outline (outlineSeamIds)
  std::vector<Stroke> proposals_;
};

}  // namespace sf::gui

#include "gui/replay_player.h"

#include "support/time_scale.h"

#include <QApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QMimeData>
#include <QSignalSpy>
#include <QToolBar>
#include <QToolButton>
#include <QtTest/QtTest>

#include <optional>

namespace sf::test {
namespace {

std::optional<View> viewNamed(const QString& name) {
  for (View v : kAllViews)
    if (name == viewName(v)) return v;
  return std::nullopt;
}

std::optional<gui::Tool> toolNamed(const QString& name) {
  const std::pair<const char*, gui::Tool> tools[] = {{"silhouette", gui::Tool::Silhouette}, {"border", gui::Tool::Border},
                                                     {"seam", gui::Tool::Seam},             {"fold", gui::Tool::Fold},
                                                     {"eraser", gui::Tool::Eraser},         {"select", gui::Tool::Select}};
  for (const auto& [n, t] : tools)
    if (name == n) return t;
  return std::nullopt;
}

const char* toolText(gui::Tool t) {
  switch (t) {
    case gui::Tool::Silhouette: return "Silhouette";
    case gui::Tool::Border: return "Border";
    case gui::Tool::Seam: return "Seam";
    case gui::Tool::Fold: return "Fold";
    case gui::Tool::Eraser: return "Eraser";
    case gui::Tool::Select: return "Select";
  }
  return "";
}

// A point [u, v] in canvas mm, or nothing when the value is not two numbers.
std::optional<Eigen::Vector2d> pointOf(const QJsonValue& v) {
  const QJsonArray a = v.toArray();
  if (a.size() != 2 || !a[0].isDouble() || !a[1].isDouble()) return std::nullopt;
  return Eigen::Vector2d(a[0].toDouble(), a[1].toDouble());
}

// A non-empty list of points, or nothing when it is empty or one of them is not a point.
std::optional<std::vector<Eigen::Vector2d>> pointsOf(const QJsonValue& v) {
  std::vector<Eigen::Vector2d> out;
  for (const QJsonValue& p : v.toArray()) {
    const auto q = pointOf(p);
    if (!q) return std::nullopt;
    out.push_back(*q);
  }
  if (out.empty()) return std::nullopt;
  return out;
}

}  // namespace

void ReplayPlayer::clickTool(gui::Tool tool) {
  auto* bar = window_->findChild<QToolBar*>("pens");
  QAction* action = window_->findChild<QAction*>(QString("tool-") + toolText(tool));
  QTest::mouseClick(bar->widgetForAction(action), Qt::LeftButton);
}

void ReplayPlayer::drawStroke(View view, const std::vector<Eigen::Vector2d>& points) {
  gui::SketchCanvas* canvas = window_->canvas(view);
  // Zoom out (the minus key) until the whole stroke is on the canvas.
  for (int k = 0; k < 30; ++k) {
    bool inside = true;
    for (const auto& p : points) inside = inside && canvas->rect().adjusted(4, 4, -4, -4).contains(canvas->toWidget(p).toPoint());
    if (inside) break;
    QTest::keyClick(canvas, Qt::Key_Minus);
  }
  auto px = [&](const Eigen::Vector2d& p) { return canvas->toWidget(p).toPoint(); };
  QTest::mousePress(canvas, Qt::LeftButton, {}, px(points.front()));
  for (size_t i = 1; i < points.size(); ++i) {
    const QPointF a = canvas->toWidget(points[i - 1]), b = canvas->toWidget(points[i]);
    const int steps = std::max(1, static_cast<int>(std::ceil(QLineF(a, b).length() / 2.0)));
    for (int s = 1; s <= steps; ++s) QTest::mouseMove(canvas, (a + (b - a) * (double(s) / steps)).toPoint());
  }
  QTest::mouseRelease(canvas, Qt::LeftButton, {}, px(points.back()));
}

bool ReplayPlayer::chooseFromContextMenu(View view, const Eigen::Vector2d& at, const QString& action, const QString& submenu) {
  gui::SketchCanvas* canvas = window_->canvas(view);
  bool chosen = false;
  // The menu runs its own event loop: pick the entry once it is open.
  QTimer::singleShot(50, [&] {
    auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
    if (!menu) return;
    for (QAction* a : menu->actions()) {
      QMenu* sub = a->menu();
      if (!submenu.isEmpty() && sub && a->text() == submenu) {
        for (QAction* b : sub->actions())
          if (b->text() == action) b->trigger(), chosen = true;
      } else if (submenu.isEmpty() && a->text().startsWith(action)) {
        a->trigger();
        chosen = true;
      }
      if (chosen) break;
    }
    menu->close();
  });
  const QPoint pos = canvas->toWidget(at).toPoint();
  QContextMenuEvent event(QContextMenuEvent::Mouse, pos, canvas->mapToGlobal(pos));
  QApplication::sendEvent(canvas, &event);
  return chosen;
}

void ReplayPlayer::dropImage(View view, const QString& path) {
  gui::SketchCanvas* canvas = window_->canvas(view);
  QMimeData data;
  data.setUrls({QUrl::fromLocalFile(QFileInfo(path).absoluteFilePath())});
  const QPointF middle(canvas->width() / 2.0, canvas->height() / 2.0);
  QDragEnterEvent enter(middle.toPoint(), Qt::CopyAction, &data, Qt::LeftButton, {});
  QApplication::sendEvent(canvas, &enter);
  QDropEvent drop(middle, Qt::CopyAction, &data, Qt::LeftButton, {});
  QApplication::sendEvent(canvas, &drop);
}

void ReplayPlayer::keys(const QKeySequence& sequence) { QTest::keySequence(window_, sequence); }

bool ReplayPlayer::runAndWait(int timeout_ms) {
  QSignalSpy finished(window_, &gui::MainWindow::runFinished);
  keys(QKeySequence(Qt::CTRL | Qt::Key_R));
  return finished.wait(waitMs(timeout_ms));
}

bool ReplayPlayer::play(const QString& file, QString& error) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) {
    error = "cannot read " + file;
    return false;
  }
  QJsonParseError parse;
  const QJsonObject root = QJsonDocument::fromJson(f.readAll(), &parse).object();
  if (parse.error != QJsonParseError::NoError) {
    error = file + ": " + parse.errorString() + " at offset " + QString::number(parse.offset);
    return false;
  }
  const QDir folder = QFileInfo(file).absoluteDir();
  int index = 0;
  for (const QJsonValue& value : root["actions"].toArray()) {
    const QJsonObject a = value.toObject();
    const QString what = a["do"].toString();
    const auto view = viewNamed(a["view"].toString());
    auto fail = [&](const QString& why) {
      error = QString("action %1 (%2): %3").arg(index).arg(what, why);
      return false;
    };
    if (what == "tool") {
      const auto tool = toolNamed(a["tool"].toString());
      if (!tool) return fail("unknown tool");
      clickTool(*tool);
    } else if (what == "stroke") {
      if (!view) return fail("unknown view");
      const auto points = pointsOf(a["points"]);
      if (!points) return fail("points must be one or more [u, v] pairs of numbers");
      drawStroke(*view, *points);
    } else if (what == "flip-fold") {
      const auto at = pointOf(a["at"]);
      if (!at) return fail("at must be a [u, v] pair of numbers");
      if (!view || !chooseFromContextMenu(*view, *at, "Flip fold direction")) return fail("no fold there");
    } else if (what == "pair") {
      const auto ref = findStroke(window_->document()->sketch(), a["a"].toString().toStdString());
      if (!ref) return fail("no stroke " + a["a"].toString());
      const Stroke& s = strokeAt(window_->document()->sketch(), *ref);
      if (!chooseFromContextMenu(ref->view, s.points[s.points.size() / 2], a["b"].toString(), "Pair with"))
        return fail("cannot pair with " + a["b"].toString());
    } else if (what == "undo") {
      keys(QKeySequence::Undo);
    } else if (what == "redo") {
      keys(QKeySequence::Redo);
    } else if (what == "background") {
      if (!view) return fail("unknown view");
      dropImage(*view, folder.filePath(a["image"].toString()));
    } else if (what == "run") {
      if (!runAndWait()) return fail("the run did not finish");
    } else if (what == "cancel") {
      QSignalSpy finished(window_, &gui::MainWindow::runFinished);
      keys(QKeySequence(Qt::CTRL | Qt::Key_R));
      keys(QKeySequence(Qt::Key_Escape));
      if (!finished.wait(waitMs(180000))) return fail("the cancelled run did not end");
    } else if (what == "save") {
      QString why;
      if (!window_->saveProject(output_.filePath(a["path"].toString()), why)) return fail(why);
    } else {
      return fail("unknown action");
    }
    ++index;
  }
  return true;
}

}  // namespace sf::test

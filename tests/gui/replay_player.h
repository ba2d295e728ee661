// Plays a replay file (tests/gui/REPLAY.md) into a MainWindow through Qt input events.
#pragma once

#include "app/gui/main_window.h"

#include <QDir>
#include <QString>

namespace sf::test {

class ReplayPlayer {
 public:
  // `output`: where `save` actions write (their paths are relative to it).
  ReplayPlayer(gui::MainWindow* window, const QString& output) : window_(window), output_(output) {}
  // Plays every action; false with `error` naming the action at fault.
  bool play(const QString& file, QString& error);

  // The single actions, also for tests that script without a file. Points in canvas mm.
  void clickTool(gui::Tool tool);
  void drawStroke(View view, const std::vector<Eigen::Vector2d>& points);
  bool chooseFromContextMenu(View view, const Eigen::Vector2d& at, const QString& action, const QString& submenu = {});
  void dropImage(View view, const QString& path);
  void keys(const QKeySequence& sequence);
  bool runAndWait(int timeout_ms = 180000);

 private:
  gui::MainWindow* window_;
  QDir output_;
};

}  // namespace sf::test

// sketchfold: the sketching application.
//   sketchfold [PROJECT.sfold]
//   sketchfold --screenshot FILE.png PROJECT.sfold   opens, runs, saves the window as an image, exits
#include "app/gui/main_window.h"
#include "app/gui/opengl_format.h"

#include <QApplication>
#include <QTimer>

#include <cstdio>

int main(int argc, char** argv) {
  sf::gui::useVtkSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("sketchfold");

  const QStringList args = QApplication::arguments().mid(1);
  QString screenshot, project;
  for (int i = 0; i < args.size(); ++i) {
    if (args[i] == "--screenshot" && i + 1 < args.size()) screenshot = args[++i];
    else if (args[i] == "--help") {
      std::printf("usage: sketchfold [PROJECT.sfold]\n       sketchfold --screenshot FILE.png PROJECT.sfold\n");
      return 0;
    } else project = args[i];
  }
  if (!screenshot.isEmpty() && project.isEmpty()) {
    std::fprintf(stderr, "error: --screenshot needs a project file\n");
    return 2;
  }
  sf::gui::MainWindow window;
  window.show();
  if (!project.isEmpty()) {
    QString error;
    if (!window.openProject(project, error)) {
      std::fprintf(stderr, "error: %s\n", qPrintable(error));
      if (!screenshot.isEmpty()) return 2;
    }
  }
  if (!screenshot.isEmpty()) {
    QObject::connect(&window, &sf::gui::MainWindow::runFinished, &window, [&] {
      // Let the views repaint with the result before grabbing the window.
      QTimer::singleShot(500, &window, [&] {
        const bool saved = window.grab().save(screenshot);
        if (!saved) std::fprintf(stderr, "error: cannot write %s\n", qPrintable(screenshot));
        window.document()->undoStack()->setClean();
        QApplication::exit(saved ? 0 : 1);
      });
    });
    QTimer::singleShot(300, &window, [&] {
      for (sf::View v : sf::kAllViews) window.canvas(v)->fitToDrawing();
      window.runModel();
    });
  }
  return QApplication::exec();
}

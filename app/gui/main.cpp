// sketchfold: the sketching application.
//   sketchfold [PROJECT.sfold]
//   sketchfold --screenshot FILE.png PROJECT.sfold   opens, runs, saves the window as an image, exits
//   sketchfold [--screenshot FILE.png] MODEL.obj     imports a 3D model (also .ply, .off, .stl)
#include "app/gui/main_window.h"
#include "app/gui/opengl_format.h"
#include "mesh/quiet_openmesh.h"
#include "pipeline/memory_use.h"

#include <QApplication>
#include <QRegularExpression>
#include <QTimer>

#include <cstdio>

int main(int argc, char** argv) {
  sf::keepFreedMemoryForReuse();
  sf::silenceOpenMesh();
  sf::gui::useVtkSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("sketchfold");

  const QStringList args = QApplication::arguments().mid(1);
  QString screenshot, project;
  for (int i = 0; i < args.size(); ++i) {
    if (args[i] == "--screenshot" && i + 1 < args.size()) screenshot = args[++i];
    else if (args[i] == "--help") {
      std::printf("usage: sketchfold [PROJECT.sfold | MODEL.(obj|ply|off|stl)]\n       sketchfold --screenshot FILE.png PROJECT.sfold|MODEL\n");
      return 0;
    } else project = args[i];
  }
  if (!screenshot.isEmpty() && project.isEmpty()) {
    std::fprintf(stderr, "error: --screenshot needs a project file\n");
    return 2;
  }
  sf::gui::MainWindow window;
  window.show();
  const bool model = QRegularExpression(R"(\.(obj|ply|off|stl)$)", QRegularExpression::CaseInsensitiveOption).match(project).hasMatch();
  if (!project.isEmpty() && !model) {
    QString error;
    if (!window.openProject(project, error)) {
      std::fprintf(stderr, "error: %s\n", qPrintable(error));
      if (!screenshot.isEmpty()) return 2;
    }
  }
  // Let the views repaint with the result before grabbing the window.
  auto grab = [&] {
    QTimer::singleShot(500, &window, [&] {
      const bool saved = window.grab().save(screenshot);
      if (!saved) std::fprintf(stderr, "error: cannot write %s\n", qPrintable(screenshot));
      window.document()->undoStack()->setClean();
      QApplication::exit(saved ? 0 : 1);
    });
  };
  if (model) {
    // The import runs in the background; its refusal is told here as a project's would be.
    QObject::connect(&window, &sf::gui::MainWindow::importFinished, &window, [&, grab](bool ok, const QString& error) {
      if (ok) {
        if (!screenshot.isEmpty()) grab();  // imported: nothing to run
        return;
      }
      std::fprintf(stderr, "error: %s\n", qPrintable(error));
      if (!screenshot.isEmpty()) QApplication::exit(2);
    });
    window.importModel(project);
  } else if (!screenshot.isEmpty()) {
    QObject::connect(&window, &sf::gui::MainWindow::runFinished, &window, grab);
    QTimer::singleShot(300, &window, [&] {
      window.fitCanvases();
      window.runModel();
    });
  }
  return QApplication::exec();
}

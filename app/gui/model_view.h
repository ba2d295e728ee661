// The 3D view: VTK rendering inside a Qt6 QOpenGLWidget (Debian's VTK Qt module is built for
// Qt5, so this adapter hosts a vtkGenericOpenGLRenderWindow itself; see
// shared/notes/dependencies.md). Shows the model coloured by D(V) with its scalar bar, and
// optionally the selected silhouette edges and the feature curves. Left drag orbits, middle
// drag pans, the wheel zooms.
#pragma once

#include "pipeline/pipeline.h"

#include <QOpenGLWidget>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

namespace sf::gui {

class ModelView : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit ModelView(QWidget* parent = nullptr);
  ~ModelView() override;

  // Shows a model coloured by D(V) (deg/m^2, per vertex), with its feature curves (named by
  // `sketch`) and the selected silhouette edges; nullptr clears the view. Keeps no reference.
  void showModel(const ModelMesh* model, const Sketch& sketch, const std::vector<double>& defect, double threshold,
                 const std::vector<StrokeSelection>& selection);
  void setShowSilhouetteEdges(bool on);
  void setShowFeatures(bool on);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;

 private:
  void forward(QMouseEvent* e, unsigned long event);
  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkActor> silhouette_edges_, features_;
};

}  // namespace sf::gui

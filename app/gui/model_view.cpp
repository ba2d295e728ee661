#include "app/gui/model_view.h"

#include "app/render/errormap_scene.h"
#include "io/write_vtp.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

namespace sf::gui {
namespace {

// Line segments (world mm) as an actor of one colour.
vtkSmartPointer<vtkActor> linesActor(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& segments, double r, double g,
                                     double b) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (const auto& [p, q] : segments) {
    const vtkIdType ids[2] = {points->InsertNextPoint(p.data()), points->InsertNextPoint(q.data())};
    lines->InsertNextCell(2, ids);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetLines(lines);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(3);
  return actor;
}

}  // namespace

ModelView::ModelView(QWidget* parent) : QOpenGLWidget(parent) {
  setObjectName("model-view");
  setMinimumSize(200, 150);
  window_->SetReadyForRendering(false);
  window_->SetOwnContext(0);
  window_->SetFrameBlitModeToNoBlit();
  interactor_->SetRenderWindow(window_);
  interactor_->EnableRenderOff();
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor_->SetInteractorStyle(style);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetBackground(1, 1, 1);
  window_->AddRenderer(renderer_);
  // VTK asks to make its context current and whether it is; the answers are Qt's context.
  auto makeCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  makeCurrent->SetClientData(this);
  makeCurrent->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* view = static_cast<ModelView*>(self);
    if (view->context()) view->context()->makeCurrent(view->context()->surface());
  });
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, makeCurrent);
  auto isCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  isCurrent->SetClientData(this);
  isCurrent->SetCallback([](vtkObject*, unsigned long, void* self, void* answer) {
    auto* view = static_cast<ModelView*>(self);
    *static_cast<bool*>(answer) = view->context() && QOpenGLContext::currentContext() == view->context();
  });
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, isCurrent);
  auto render = vtkSmartPointer<vtkCallbackCommand>::New();
  render->SetClientData(this);
  render->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<ModelView*>(self)->update(); });
  interactor_->AddObserver(vtkCommand::RenderEvent, render);
}

ModelView::~ModelView() {
  makeCurrent();
  window_->Finalize();
  doneCurrent();
}

void ModelView::showModel(const ModelMesh* model, const Sketch& sketch, const std::vector<double>& defect, double threshold,
                          const std::vector<StrokeSelection>& selection) {
  renderer_->RemoveAllViewProps();
  silhouette_edges_ = features_ = nullptr;
  if (model) {
    render::addErrorMapScene(renderer_, io::modelPolyData(*model, sketch, defect), threshold);
    const TriMesh& m = model->mesh;
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> s_edges, feature_edges;
    for (const StrokeSelection& s : selection)
      for (const SilhouetteEdge& e : s.edges)
        s_edges.push_back({toEigen(m.point(TriMesh::VertexHandle(e.a))), toEigen(m.point(TriMesh::VertexHandle(e.b)))});
    for (auto e : m.edges())
      if (model->feature(e).valid())
        feature_edges.push_back({toEigen(m.point(m.from_vertex_handle(m.halfedge_handle(e, 0)))),
                                 toEigen(m.point(m.to_vertex_handle(m.halfedge_handle(e, 0))))});
    silhouette_edges_ = linesActor(s_edges, 0.1, 0.3, 0.9);
    features_ = linesActor(feature_edges, 0.9, 0.6, 0.0);
    renderer_->AddActor(silhouette_edges_);
    renderer_->AddActor(features_);
  }
  update();
}

void ModelView::setShowSilhouetteEdges(bool on) {
  if (silhouette_edges_) silhouette_edges_->SetVisibility(on);
  update();
}

void ModelView::setShowFeatures(bool on) {
  if (features_) features_->SetVisibility(on);
  update();
}

void ModelView::initializeGL() {
  window_->SetReadyForRendering(true);
  window_->InitializeFromCurrentContext();
}

void ModelView::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  interactor_->UpdateSize(static_cast<int>(w * dpr), static_cast<int>(h * dpr));
}

void ModelView::paintGL() {
  window_->Render();
  makeCurrent();
  QOpenGLFunctions* gl = context()->functions();
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  window_->BlitDisplayFramebuffer();
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0, 0, 0, 1);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
}

void ModelView::forward(QMouseEvent* e, unsigned long event) {
  const double dpr = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(static_cast<int>(e->position().x() * dpr), static_cast<int>(e->position().y() * dpr),
                                         (e->modifiers() & Qt::ControlModifier) ? 1 : 0, (e->modifiers() & Qt::ShiftModifier) ? 1 : 0);
  interactor_->InvokeEvent(event, nullptr);
}

void ModelView::mousePressEvent(QMouseEvent* e) {
  forward(e, e->button() == Qt::MiddleButton ? vtkCommand::MiddleButtonPressEvent
             : e->button() == Qt::RightButton ? vtkCommand::RightButtonPressEvent
                                              : vtkCommand::LeftButtonPressEvent);
}

void ModelView::mouseReleaseEvent(QMouseEvent* e) {
  forward(e, e->button() == Qt::MiddleButton ? vtkCommand::MiddleButtonReleaseEvent
             : e->button() == Qt::RightButton ? vtkCommand::RightButtonReleaseEvent
                                              : vtkCommand::LeftButtonReleaseEvent);
}

void ModelView::mouseMoveEvent(QMouseEvent* e) { forward(e, vtkCommand::MouseMoveEvent); }

void ModelView::wheelEvent(QWheelEvent* e) {
  interactor_->InvokeEvent(e->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent, nullptr);
}

}  // namespace sf::gui

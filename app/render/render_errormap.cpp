#include "app/render/render_errormap.h"

#include "app/render/errormap_scene.h"
#include "io/atomic_file.h"
#include "io/write_vtp.h"

#include <X11/Xlib.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <filesystem>
#include <memory>

namespace sf::render {

using namespace io;  // the sheets, colours and writers drawn here are io's

bool displayAvailable() {
  Display* display = XOpenDisplay(nullptr);
  if (!display) return false;
  XCloseDisplay(display);
  return true;
}

bool renderErrorMap(const ModelMesh& model, const Sketch& sketch, const std::vector<double>& defect, double threshold,
                    const std::string& path, Diagnostics& diag) {
  // Held open while VTK renders: an X server resets when its last client leaves and refuses
  // connections meanwhile, and VTK aborts the process on a refused one.
  const std::unique_ptr<Display, int (*)(Display*)> held(XOpenDisplay(nullptr), XCloseDisplay);
  if (!held) {
    diag.warning(Code::ErrorMapNotRendered, "errormap.png not written: no X display can be opened for VTK.");
    return false;
  }
  vtkNew<vtkRenderer> renderer;
  addErrorMapScene(renderer, modelPolyData(model, sketch, defect), threshold);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(1200, 900);
  window->SetMultiSamples(0);  // Mesa's software rasterizer renders 8x multisampling slowly
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->Update();
  const std::string tmp = path + ".saving.png";
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetCompressionLevel(1);  // zlib's fastest: 2x the bytes of level 5 and a tenth of its time
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  // The writers' Code::Io error, reported as this optional output's warning.
  Diagnostics failed;
  if (writer->GetErrorCode() != 0) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    io::cannotWrite(failed, path, "VTK's PNG writer failed");
  } else if (io::replaceWithTemporary(tmp, path, failed)) {
    return true;
  }
  diag.warning(Code::ErrorMapNotRendered, firstMessage(failed));
  return false;
}

}  // namespace sf::render

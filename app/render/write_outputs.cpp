#include "app/render/write_outputs.h"

#include "app/render/render_errormap.h"
#include "app/render/write_pdf.h"
#include "io/cutting_drawing.h"
#include "io/pattern_sheet.h"
#include "io/write_mesh.h"
#include "io/write_patterns.h"
#include "io/write_vtp.h"

#include <filesystem>
#include <future>

namespace sf::render {

using namespace io;  // the sheets, colours and writers drawn here are io's

bool writeRunOutputs(const RunOutputs& run, const std::string& out_dir, Diagnostics& diag) {
  const std::filesystem::path out(out_dir);
  auto file = [&](const char* name) { return (out / name).string(); };
  // The files are written on a second thread while the error map renders on this one (VTK's
  // OpenGL context and X connection stay on the thread that opened them): the render is half
  // of the outputs' time.
  Diagnostics file_diag;  // the writers' own: this thread appends to diag meanwhile
  auto files = std::async(std::launch::async, [&] {
    const PatternSheet sheet = buildPatternSheet(*run.unfolding, *run.defect, run.threshold);
    const PatternSheet cutting = drawCuttingSheet(*run.cutting);
    return writeObj(*run.model, *run.sketch, file("model.obj"), file_diag) &&
           writePly(*run.model, *run.sketch, *run.defect, file("model.ply"), file_diag) &&
           writeVtp(*run.model, *run.sketch, *run.defect, file("model.vtp"), file_diag) &&
           writePatternsSvg(sheet, file("patterns.svg"), file_diag) && writePatternsPdf(sheet, file("patterns.pdf"), file_diag) &&
           writePatternsSvg(cutting, file("cutting.svg"), file_diag) && writePatternsPdf(cutting, file("cutting.pdf"), file_diag) &&
           writeTiledPdf(cutting, Paper::A4, file("cutting-a4.pdf"), file_diag) &&
           writeTiledPdf(cutting, Paper::Letter, file("cutting-letter.pdf"), file_diag) &&
           writePatternsDxf(*run.cutting, file("patterns.dxf"), file_diag);
  });
  if (run.render_errormap) renderErrorMap(*run.model, *run.sketch, *run.defect, run.threshold, file("errormap.png"), diag);
  else diag.warning(Code::ErrorMapNotRendered, "errormap.png not written: " + run.no_render_reason);
  const bool written = files.get();
  diag.append(file_diag);
  return written;
}

}  // namespace sf::render

#include "app/cli/command_support.h"

#include "app/cli/headless_display.h"
#include "app/render/write_outputs.h"

#include <filesystem>
#include <iostream>

namespace sf::cli {

void printDiagnostics(const Diagnostics& diag) {
  for (const auto& e : diag.errors)
    std::cerr << "error [" << codeName(e.code) << "]" << (e.stroke.empty() ? "" : " " + e.stroke) << ": " << e.message << "\n";
  for (const auto& w : diag.warnings)
    std::cerr << "warning [" << codeName(w.code) << "]" << (w.stroke.empty() ? "" : " " + w.stroke) << ": " << w.message << "\n";
}

std::optional<std::string> prepareOutputFolder(const std::string& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << "error: cannot create the output folder '" << out_dir << "': " << ec.message() << "\n";
    return std::nullopt;
  }
  return (std::filesystem::path(out_dir) / "report.json").string();
}

int finishWithReport(const nlohmann::ordered_json& report, const std::string& path, int status) {
  Diagnostics diag;
  if (io::writeReport(report, path, diag)) return status;
  std::cerr << "error: " << firstMessage(diag) << "\n";
  return 1;
}

int exitStatus(const Diagnostics& diag, bool produced) {
  bool internal = false;
  for (const auto& e : diag.errors) internal = internal || e.code == Code::Internal || e.code == Code::Io;
  if (diag.ok() && produced) return 0;
  return internal || diag.ok() ? 1 : 2;
}

void writeModelOutputs(const ModelMesh& model, const Sketch& sketch, const std::vector<double>& defect, const UnfoldResult& unfolding,
                       const CuttingSheet& cutting, double threshold, const std::string& out_dir, Diagnostics& diag) {
  HeadlessDisplay display;
  render::RunOutputs outputs;
  outputs.model = &model;
  outputs.sketch = &sketch;
  outputs.defect = &defect;
  outputs.unfolding = &unfolding;
  outputs.cutting = &cutting;
  outputs.threshold = threshold;
  outputs.render_errormap = display.ensure(outputs.no_render_reason);
  Diagnostics written;
  render::writeRunOutputs(outputs, out_dir, written);
  printDiagnostics(written);
  diag.append(written);
}

}  // namespace sf::cli

#include "app/cli/run_command.h"

#include "app/cli/headless_display.h"
#include "io/project_file.h"
#include "io/write_outputs.h"
#include "io/write_report.h"
#include "pipeline/pipeline.h"

#include <filesystem>
#include <iostream>

namespace sf::cli {
namespace {

void printDiagnostics(const Diagnostics& diag) {
  for (const auto& e : diag.errors)
    std::cerr << "error [" << codeName(e.code) << "]" << (e.stroke.empty() ? "" : " " + e.stroke) << ": " << e.message << "\n";
  for (const auto& w : diag.warnings)
    std::cerr << "warning [" << codeName(w.code) << "]" << (w.stroke.empty() ? "" : " " + w.stroke) << ": " << w.message << "\n";
}

bool hasInternalError(const Diagnostics& diag) {
  for (const auto& e : diag.errors)
    if (e.code == Code::Internal || e.code == Code::Io) return true;
  return false;
}

}  // namespace

int runCommand(const RunArgs& args) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(args.out_dir, ec);
  if (ec) {
    std::cerr << "error: cannot create the output folder '" << args.out_dir << "': " << ec.message() << "\n";
    return 1;
  }
  const std::string report_path = (fs::path(args.out_dir) / "report.json").string();
  std::string io_error;

  io::LoadResult load = io::readProject(args.project);
  if (!load.project) {
    printDiagnostics(load.diag);
    if (!io::writeReport(io::reportJson(load.diag, nullptr, 0), report_path, io_error)) std::cerr << "error: " << io_error << "\n";
    return 2;
  }
  io::checkBackgroundImages(*load.project, args.project, load.diag);

  PipelineOptions options;
  options.target_vertices = args.target_vertices;
  options.max_iterations = args.max_iterations;
  options.threads = args.threads;
  options.time_budget_s = args.time_limit_s;
  if (!args.quiet) options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  PipelineResult result = runPipeline(load.project->sketch, options);
  Diagnostics diag = load.diag;
  diag.append(result.diag);
  printDiagnostics(diag);

  if (result.ok) {
    // Outputs whenever there is a model, also when a panel could not be flattened (an error).
    HeadlessDisplay display;
    io::RunOutputs outputs;
    outputs.model = &result.model;
    outputs.sketch = &load.project->sketch;
    outputs.defect = &result.developability.defect_deg_per_m2;
    outputs.unfolding = &result.unfolding;
    outputs.threshold = load.project->sketch.settings.developable_threshold_deg_per_m2;
    outputs.render_errormap = display.ensure(outputs.no_render_reason);
    Diagnostics written;
    io::writeRunOutputs(outputs, args.out_dir, written);
    printDiagnostics(written);
    diag.append(written);
  }
  const int status = diag.ok() && result.ok ? 0 : (hasInternalError(diag) || diag.ok() ? 1 : 2);
  if (!io::writeReport(io::reportJson(diag, &result, load.project->sketch.settings.developable_threshold_deg_per_m2), report_path, io_error)) {
    std::cerr << "error: " << io_error << "\n";
    return 1;
  }
  return status;
}

int validateCommand(const std::string& project) {
  io::LoadResult load = io::readProject(project);
  if (load.project) io::checkBackgroundImages(*load.project, project, load.diag);
  printDiagnostics(load.diag);
  if (!load.project) return 2;
  std::cout << project << ": valid (" << load.diag.warnings.size() << " warning(s))\n";
  return 0;
}

}  // namespace sf::cli

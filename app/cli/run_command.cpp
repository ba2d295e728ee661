#include "app/cli/run_command.h"

#include "io/project_file.h"
#include "io/write_mesh.h"
#include "io/write_report.h"
#include "io/write_vtp.h"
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
  if (!args.quiet) options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  PipelineResult result = runPipeline(load.project->sketch, options);
  Diagnostics diag = load.diag;
  diag.append(result.diag);
  printDiagnostics(diag);

  int status = result.ok ? 0 : (hasInternalError(diag) ? 1 : 2);
  if (result.ok) {
    const fs::path out(args.out_dir);
    const Sketch& sketch = load.project->sketch;
    const auto& defect = result.developability.defect_deg_per_m2;
    if (!io::writeObj(result.model, sketch, (out / "model.obj").string(), io_error) ||
        !io::writePly(result.model, sketch, defect, (out / "model.ply").string(), io_error) ||
        !io::writeVtp(result.model, sketch, defect, (out / "model.vtp").string(), io_error)) {
      diag.error(Code::Io, io_error);
      std::cerr << "error: " << io_error << "\n";
      status = 1;
    }
  }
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

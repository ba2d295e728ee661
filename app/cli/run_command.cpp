#include "app/cli/run_command.h"

#include "app/cli/command_support.h"
#include "io/project_file.h"
#include "io/write_report.h"
#include "pipeline/memory_use.h"
#include "pipeline/pipeline.h"

#include <iostream>

namespace sf::cli {

int runCommand(const RunArgs& args) {
  const std::optional<std::string> report_path = prepareOutputFolder(args.out_dir);
  if (!report_path) return 1;

  io::LoadResult load = io::readProject(args.project);
  if (!load.project) {
    printDiagnostics(load.diag);
    return finishWithReport(io::reportJson(load.diag, nullptr, 0), *report_path, 2);
  }
  io::checkBackgroundImages(*load.project, args.project, load.diag);

  PipelineOptions options;
  options.target_vertices = args.target_vertices;
  options.max_iterations = args.max_iterations;
  options.threads = args.threads;
  options.polish = args.polish;
  options.time_budget_s = args.time_limit_s;
  options.memory_budget_mb = args.memory_limit_mb;
  if (!args.quiet) options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  PipelineResult result = [&] {
    const AddressSpaceCap cap(args.memory_limit_mb);  // the outputs are written without it
    return runPipeline(load.project->sketch, options);
  }();
  Diagnostics diag = load.diag;
  diag.append(result.diag);
  printDiagnostics(diag);

  // Outputs whenever there is a model, also when a panel could not be flattened (an error).
  if (result.ok)
    writeModelOutputs(result.model, load.project->sketch, result.developability.defect_deg_per_m2, result.unfolding,
                      load.project->sketch.settings.developable_threshold_deg_per_m2, args.out_dir, diag);
  return finishWithReport(io::reportJson(diag, &result, load.project->sketch.settings.developable_threshold_deg_per_m2), *report_path,
                          exitStatus(diag, result.ok));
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

#include "app/cli/flatten_command.h"

#include "app/cli/command_support.h"
#include "io/read_mesh_file.h"
#include "io/write_report.h"
#include "pipeline/flatten_model.h"

#include <iostream>

namespace sf::cli {

int flattenCommand(const FlattenArgs& args) {
  const std::optional<std::string> report_path = prepareOutputFolder(args.out_dir);
  if (!report_path) return 1;
  constexpr double kThreshold = 5;  // deg/m^2, the default of a project's settings
  Diagnostics diag;
  std::optional<ImportedModel> imported;
  if (const std::optional<MeshSoup> soup = io::readMeshFile(args.model, diag)) imported = repairMesh(*soup, diag);
  if (!imported) {
    printDiagnostics(diag);
    return finishWithReport(io::flattenReportJson(diag, nullptr, nullptr, kThreshold), *report_path, 2);
  }
  FlattenOptions options;
  options.optimize = args.optimize;
  options.threshold_deg_per_m2 = kThreshold;
  if (!args.quiet) options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  const FlattenResult result = flattenModel(*imported, options);
  diag.append(result.diag);
  printDiagnostics(diag);
  if (result.ok)
    writeModelOutputs(result.model, imported->sketch, result.developability.defect_deg_per_m2, result.unfolding, kThreshold, args.out_dir, diag);
  return finishWithReport(io::flattenReportJson(diag, &*imported, &result, kThreshold), *report_path, exitStatus(diag, result.ok));
}

}  // namespace sf::cli

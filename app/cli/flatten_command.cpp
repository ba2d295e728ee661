#include "app/cli/flatten_command.h"

#include "app/cli/command_support.h"
#include "io/import_model.h"
#include "io/write_report.h"
#include "pipeline/flatten_model.h"

#include <algorithm>
#include <iostream>

namespace sf::cli {

int flattenCommand(const FlattenArgs& args) {
  const std::optional<std::string> report_path = prepareOutputFolder(args.out_dir);
  if (!report_path) return 1;
  constexpr double kThreshold = kDefaultDevelopableThreshold_deg_per_m2;  // a model file has no settings
  FlattenOptions options;
  options.optimize = args.optimize;
  options.threshold_deg_per_m2 = kThreshold;
  if (!args.quiet) options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  io::ImportedFlattening run = io::importAndFlatten(args.model, options);
  Diagnostics& diag = run.diag;
  if (!run.imported) {
    printDiagnostics(diag);
    return finishWithReport(io::flattenReportJson(diag, nullptr, nullptr, kThreshold), *report_path, 2);
  }
  const std::optional<ImportedModel>& imported = run.imported;
  FlattenResult& result = run.result;
  // Suggested seams; --auto-seams cuts the model along them (no sketch to draw them in: the
  // model file's panels are what the designer has).
  std::optional<CutSuggestions> suggestions;
  nlohmann::ordered_json auto_seams;
  Sketch sketch = imported->sketch;
  if (result.ok && (args.suggest_seams || args.auto_seams)) {
    suggestions = suggestCuts(result.model, result.unfolding, imported->sketch, result.developability.defect_deg_per_m2);
    if (args.auto_seams) {
      auto_seams = {{"suggested", suggestions->cuts.size()}, {"added", suggestions->cuts.size()},
                    {"before", io::piecesFidelityJson(result.unfolding)}};
      result.model = suggestions->model;
      result.unfolding = suggestions->pieces;
      result.cutting = buildCuttingSheet(result.model, result.unfolding, &suggestions->sketch, {});
      sketch = suggestions->sketch;
      // The patterns' fidelity warnings are about the pieces now.
      auto fidelity = [](const Diagnostic& d) {
        return d.code == Code::PatternDistorted || d.code == Code::SeamSidesDiffer || d.code == Code::PatternOverlaps;
      };
      auto& w = diag.warnings;
      w.erase(std::remove_if(w.begin(), w.end(), fidelity), w.end());
      for (const Diagnostic& d : suggestions->pieces.diag.warnings)
        if (fidelity(d)) w.push_back(d);
      auto_seams["after"] = io::piecesFidelityJson(result.unfolding);
    }
  }
  printDiagnostics(diag);
  if (result.ok)
    writeModelOutputs(result.model, sketch, result.developability.defect_deg_per_m2, result.unfolding, result.cutting, kThreshold,
                      args.out_dir, diag);
  nlohmann::ordered_json report = io::flattenReportJson(diag, &*imported, &result, kThreshold);
  if (suggestions) io::addSuggestionsJson(*suggestions, report);
  if (!auto_seams.is_null()) report["auto_seams"] = auto_seams;
  return finishWithReport(report, *report_path, exitStatus(diag, result.ok));
}

}  // namespace sf::cli

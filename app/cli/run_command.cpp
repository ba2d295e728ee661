#include "app/cli/run_command.h"

#include "app/cli/command_support.h"
#include "io/project_file.h"
#include "io/write_report.h"
#include "pipeline/memory_use.h"
#include "pipeline/pipeline.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace sf::cli {
namespace {

// The pipeline's budgets are this command's flags: an error for one says which flag raises it.
void nameBudgetFlags(Diagnostics& diag) {
  for (Diagnostic& d : diag.errors) {
    if (d.code == Code::TimeBudgetExceeded) d.message += " (--time-limit SECONDS)";
    if (d.code == Code::MemoryBudgetExceeded) d.message += " (--memory-limit MB)";
  }
}

namespace fs = std::filesystem;

// The project with the suggested seams added, its background images found from `out_dir`.
io::Project withSeams(const io::Project& project, const std::string& project_path, const std::string& out_dir,
                      const std::vector<SuggestedCut>& cuts) {
  io::Project with = project;
  with.sketch = withSuggestedSeams(project.sketch, cuts);
  std::error_code ec;
  const fs::path from = fs::absolute(fs::path(project_path)).parent_path(), to = fs::absolute(fs::path(out_dir));
  for (View v : kAllViews) {
    auto& background = with.sketch.view(v).background;
    if (!background || background->image.empty() || fs::path(background->image).is_absolute()) continue;
    const fs::path rebased = fs::relative(from / background->image, to, ec);
    if (!ec) background->image = rebased.generic_string();
  }
  return with;
}

}  // namespace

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
  options.refine_iterations = args.refine ? kRefineIterations : 0;
  options.cutting.slit_notches = args.slit_notches;
  options.suggest_seams = args.suggest_seams || args.auto_seams;
  options.time_budget_s = args.time_limit_s;
  options.memory_budget_mb = args.memory_limit_mb;
  if (!args.quiet) options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  auto run = [&](const Sketch& sketch) {
    const AddressSpaceCap cap(args.memory_limit_mb);  // the outputs are written without it
    return runPipeline(sketch, options);
  };
  PipelineResult result = run(load.project->sketch);
  Sketch sketch = load.project->sketch;
  nlohmann::ordered_json auto_seams;
  Diagnostics saving;
  // --auto-seams: the sketch with the suggested seams, saved and run again; its outputs are the
  // run's. A seam laid again can miss what it cut on this model (it is meshed anew); if the
  // run with them has an error this one has not, or its worst piece is no closer to tolerance,
  // it is tried with the first half of them.
  if (args.auto_seams && result.ok && !result.suggestions.cuts.empty()) {
    const CutSuggestions suggested = result.suggestions;
    auto_seams = {{"suggested", suggested.cuts.size()}, {"before", io::piecesFidelityJson(result.unfolding)}};
    options.suggest_seams = false;  // the runs with them report the seams added
    for (size_t count = suggested.cuts.size(); count > 0; count /= 2) {
      const std::vector<SuggestedCut> cuts(suggested.cuts.begin(), suggested.cuts.begin() + static_cast<std::ptrdiff_t>(count));
      const io::Project with = withSeams(*load.project, args.project, args.out_dir, cuts);
      PipelineResult again = run(with.sketch);
      // A panel cut on to a disk (panel-cut) is such a miss too: the seam stops short.
      auto cuts_on = [](const PipelineResult& r) {
        return std::count_if(r.diag.warnings.begin(), r.diag.warnings.end(), [](const Diagnostic& d) { return d.code == Code::PanelCut; });
      };
      // The seams are kept only if the worst piece comes out closer to tolerance: measured on the
      // cut model they can help where, drawn and meshed anew, they do not.
      auto outOfTolerance = [](const UnfoldResult& u) {
        return std::max(u.worst_area_error / kAreaErrorTolerance, u.worst_edge_error_p95 / kEdgeErrorP95Tolerance);
      };
      if (!again.ok || again.diag.errors.size() > result.diag.errors.size() || cuts_on(again) > cuts_on(result) ||
          outOfTolerance(again.unfolding) >= outOfTolerance(result.unfolding))
        continue;
      io::writeProject(with, (fs::path(args.out_dir) / "with-seams.sfold").string(), saving);
      auto_seams["added"] = count;
      auto_seams["project"] = "with-seams.sfold";
      auto_seams["after"] = io::piecesFidelityJson(again.unfolding);
      again.suggestions = suggested;
      again.suggestions.cuts = cuts;  // the report lists the seams that were added
      result = std::move(again);
      sketch = with.sketch;
      break;
    }
    if (!auto_seams.contains("added")) auto_seams["added"] = 0;
  }
  Diagnostics diag = load.diag;
  diag.append(result.diag);
  diag.append(saving);
  nameBudgetFlags(diag);
  printDiagnostics(diag);

  // Outputs whenever there is a model, also when a panel could not be flattened (an error).
  if (result.ok)
    writeModelOutputs(result.model, result.sketch, result.developability.defect_deg_per_m2, result.unfolding, result.cutting,
                      sketch.settings.developable_threshold_deg_per_m2, args.out_dir, diag);
  nlohmann::ordered_json report = io::reportJson(diag, &result, sketch.settings.developable_threshold_deg_per_m2);
  if (!auto_seams.is_null()) report["auto_seams"] = auto_seams;
  return finishWithReport(report, *report_path, exitStatus(diag, result.ok));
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

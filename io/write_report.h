// report.json as docs/report.md defines it. Fields of stages not yet run are left out.
#pragma once

#include "cutting/cutting_pattern.h"
#include "diagnostics/diagnostic.h"
#include "pipeline/flatten_model.h"
#include "pipeline/pipeline.h"

#include <nlohmann/json.hpp>

#include <string>

namespace sf::io {

// The report of a run; `result` is null when the input was rejected before modeling.
// `threshold` is the project's developable_threshold_deg_per_m2.
nlohmann::ordered_json reportJson(const Diagnostics& diag, const PipelineResult* result, double threshold);
// The report of `sketchfold-cli flatten`: the same fields as a run's where they apply, plus
// "import" (the file's panels and what was repaired). Null pointers: rejected before flattening.
nlohmann::ordered_json flattenReportJson(const Diagnostics& diag, const ImportedModel* imported, const FlattenResult* result,
                                         double threshold);
// The pattern fields (stretch, angle_error_deg, patterns, seams, sheet_mm), added to `report`.
void addUnfoldingJson(const UnfoldResult& unfolding, const CuttingSheet& cutting, nlohmann::ordered_json& report);
// The pieces' count, worst |area error| and worst edge p95: the figures `suggested_fidelity`
// and `auto_seams` report before and after cutting.
nlohmann::ordered_json piecesFidelityJson(const UnfoldResult& unfolding);
// `suggested_seams` (the cuts, as seam strokes in their views) and, when there are any,
// `suggested_fidelity` (the figures of the pieces they give), added to `report`.
void addSuggestionsJson(const CutSuggestions& suggestions, nlohmann::ordered_json& report);
// The report as JSON text (what writeReport writes).
std::string reportText(const nlohmann::ordered_json& report);
// False, with a Code::Io error naming the file, on failure; written atomically.
bool writeReport(const nlohmann::ordered_json& report, const std::string& path, Diagnostics& diag);

}  // namespace sf::io

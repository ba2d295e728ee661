// What the CLI's commands share: diagnostics on stderr, the exit status, the output files.
#pragma once

#include "cutting/cutting_pattern.h"
#include "diagnostics/diagnostic.h"
#include "io/write_report.h"
#include "mesh/model_mesh.h"
#include "sketch/sketch.h"
#include "unfold/unfolding.h"

#include <optional>
#include <string>
#include <vector>

namespace sf::cli {

void printDiagnostics(const Diagnostics& diag);

// Creates OUTDIR and returns the path of its report.json (nullopt, with a message, if it cannot).
std::optional<std::string> prepareOutputFolder(const std::string& out_dir);

// Writes the report and returns `status`, or 1 when the report cannot be written.
int finishWithReport(const nlohmann::ordered_json& report, const std::string& path, int status);

// 0 when there are no errors and the command produced its result; 1 for an internal or file
// error (or no result without any error); 2 when the input was rejected.
int exitStatus(const Diagnostics& diag, bool produced);

// Every output file but report.json (render::writeRunOutputs), with a private X server for the error
// map; what happened is appended to diag (and printed).
void writeModelOutputs(const ModelMesh& model, const Sketch& sketch, const std::vector<double>& defect, const UnfoldResult& unfolding,
                       const CuttingSheet& cutting, double threshold, const std::string& out_dir, Diagnostics& diag);

}  // namespace sf::cli

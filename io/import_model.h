// A model file read, repaired into panels and flattened: the one path `sketchfold-cli flatten`,
// the application's File > Import model and bench_flatten share (world mm, as the file's units).
#pragma once

#include "diagnostics/diagnostic.h"
#include "import/mesh_repair.h"
#include "pipeline/flatten_model.h"

#include <optional>
#include <string>

namespace sf::io {

struct ImportedFlattening {
  std::optional<ImportedModel> imported;  // nullopt: the file could not be read or repaired
  FlattenResult result;                   // flattenModel's, when imported
  Diagnostics diag;                       // the reader's, the repair's and the flattening's, in that order
  bool ok() const { return imported && result.ok; }
};

// Never throws: every failure is an error in `diag` (readMeshFile's, repairMesh's, flattenModel's).
ImportedFlattening importAndFlatten(const std::string& path, const FlattenOptions& options);

}  // namespace sf::io

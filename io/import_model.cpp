#include "io/import_model.h"

#include "io/read_mesh_file.h"

namespace sf::io {

ImportedFlattening importAndFlatten(const std::string& path, const FlattenOptions& options) {
  ImportedFlattening out;
  if (const std::optional<MeshSoup> soup = readMeshFile(path, out.diag)) out.imported = repairMesh(*soup, out.diag);
  if (!out.imported) return out;
  out.result = flattenModel(*out.imported, options);
  out.diag.append(out.result.diag);
  return out;
}

}  // namespace sf::io

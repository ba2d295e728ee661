// Reading a 3D model for `sketchfold-cli flatten` and File > Import model: OBJ (with its `g`/`o`
// groups as panels), PLY (ASCII or binary, with a face property `panel`) and ASCII OFF by our
// own readers, since OpenMesh's keep neither groups nor custom face properties of that kind (and
// its OFF reader loops forever on a header without counts); STL through OpenMesh's reader.
// Nothing is repaired here (see import/mesh_repair.h).
#pragma once

#include "diagnostics/diagnostic.h"
#include "import/mesh_soup.h"

#include <optional>
#include <string>

namespace sf::io {

// nullopt with a Code::ModelUnreadable (or NonFiniteCoordinate) error naming the line at fault
// when the file cannot be read, is empty or refers to a vertex it does not have.
std::optional<MeshSoup> readMeshFile(const std::string& path, Diagnostics& diag);

}  // namespace sf::io

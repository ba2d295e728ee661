// libFuzzer target: the model-file readers and the repair of `flatten` on arbitrary bytes, as an
// OBJ, a PLY, an OFF and an STL. They must never crash, hang or throw; a reader returns a mesh
// exactly when it reports no error, and a repaired model is an edge-manifold mesh whose panels
// all have names (tests/fuzz/README.md).
#include "import/mesh_repair.h"
#include "io/read_mesh_file.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("fuzz_model_reader." + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  for (const char* ext : {".obj", ".ply", ".off", ".stl"}) {
    const std::string path = (dir / (std::string("input") + ext)).string();
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    sf::Diagnostics diag;
    const auto soup = sf::io::readMeshFile(path, diag);
    if (soup.has_value() == !diag.errors.empty()) std::abort();
    if (!soup) continue;
    const auto model = sf::repairMesh(*soup, diag);
    if (!model) continue;
    if (!sf::isEdgeManifold(model->model.mesh)) std::abort();
    for (auto f : model->model.mesh.faces())
      if (model->model.panel(f) < 0 || static_cast<size_t>(model->model.panel(f)) >= model->panel_names.size()) std::abort();
  }
  return 0;
}

#include "io/mesh_file_reader.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <fstream>

namespace sf::io::detail {
namespace {

// A binary STL (80-byte header, a triangle count, 50 bytes per triangle) must be as long as its
// count says; OpenMesh would read past the end. An ASCII STL starts with "solid".
bool stlSizeConsistent(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[84] = {};
  in.read(head, sizeof head);
  if (std::string(head, std::min<std::streamsize>(5, in.gcount())) == "solid") return true;
  if (in.gcount() < 84) return false;
  std::uint32_t count = 0;
  std::memcpy(&count, head + 80, 4);
  return 84 + 50.0 * count <= static_cast<double>(std::filesystem::file_size(path));
}

// STL (one panel, no shared vertices) through OpenMesh, once the caller has checked a binary
// file is as long as its header says. Its importer gives a face that would make the mesh
// non-manifold vertices of its own; the repair welds them back and finds the edge.
std::optional<MeshSoup> readStlMesh(const std::string& path, Reader& r) {
  OpenMesh::PolyMesh_ArrayKernelT<> mesh;
  OpenMesh::IO::Options options;
  bool read = false;
  try {  // a broken header can make the reader reserve absurd sizes (std::bad_alloc)
    read = OpenMesh::IO::read_mesh(mesh, path, options);
  } catch (const std::exception&) {
    read = false;
  }
  if (!read) return r.fail("not a mesh OpenMesh can read (broken or truncated?)");
  MeshSoup soup;
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    soup.vertices.emplace_back(p[0], p[1], p[2]);
    if (!soup.vertices.back().allFinite()) return r.nonFinite();
  }
  for (auto f : mesh.faces()) {
    std::vector<int> face;
    for (auto v : mesh.fv_range(f)) face.push_back(v.idx());
    soup.faces.push_back(std::move(face));
    soup.face_panel.push_back(0);
  }
  soup.panel_names = {"panel 0"};
  soup.indexed = false;
  return soup;
}

}  // namespace

std::optional<MeshSoup> readStl(const std::string& path, Reader& r) {
  if (!stlSizeConsistent(path)) return r.fail("a binary STL shorter than its triangle count says (truncated?)");
  return readStlMesh(path, r);
}

}  // namespace sf::io::detail

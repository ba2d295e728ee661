// Repair of an imported model (import/mesh_repair.h) on soups built in code: an STL's loose
// triangles welded into a closed outward cube, polygons triangulated, a turned face turned back,
// groups made panels with a seam stroke between them, and a panel with an edge of three faces
// refused by name while the others go on.
#include "import/mesh_repair.h"

#include <QtTest/QtTest>

using namespace sf;

namespace {

// The unit cube (mm) as 6 quads, outward, corners indexed 0..7 (bit 0: x, bit 1: y, bit 2: z).
MeshSoup cubeQuads() {
  MeshSoup s;
  for (int i = 0; i < 8; ++i) s.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  s.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  s.face_panel.assign(s.faces.size(), 0);
  s.panel_names = {"cube"};
  return s;
}

// The same cube as an STL gives it: triangles, each with its own three corners.
MeshSoup cubeTriangleSoup() {
  const MeshSoup quads = cubeQuads();
  MeshSoup s;
  for (const auto& q : quads.faces)
    for (const std::array<int, 3> t : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      std::vector<int> face;
      for (int corner : t) {
        face.push_back(static_cast<int>(s.vertices.size()));
        s.vertices.push_back(quads.vertices[static_cast<size_t>(corner)]);
      }
      s.faces.push_back(face);
    }
  s.face_panel.assign(s.faces.size(), 0);
  s.panel_names = {"cube"};
  s.indexed = false;
  return s;
}

}  // namespace

class TestMeshRepair : public QObject {
  Q_OBJECT
 private slots:
  void looseTrianglesAreWeldedIntoAClosedCube() {
    Diagnostics diag;
    const auto m = repairMesh(cubeTriangleSoup(), diag);
    QVERIFY(m && diag.ok());
    QCOMPARE(m->model.mesh.n_vertices(), size_t(8));
    QCOMPARE(m->repairs.welded_vertices, 36 - 8);
    QVERIFY(isClosed(m->model.mesh) && isEdgeManifold(m->model.mesh));
    QVERIFY(std::abs(enclosedVolume(m->model.mesh) - 1.0) < 1e-12);  // outward
    QVERIFY(std::abs(surfaceArea(m->model.mesh) - 6.0) < 1e-12);
  }

  void polygonsAreTriangulatedAndATurnedFaceTurnedBack() {
    MeshSoup s = cubeQuads();
    std::reverse(s.faces[3].begin(), s.faces[3].end());
    Diagnostics diag;
    const auto m = repairMesh(s, diag);
    QVERIFY(m && diag.errors.empty());
    QCOMPARE(m->repairs.triangulated_polygons, 6);
    QCOMPARE(m->repairs.flipped_faces, 2);  // the turned quad's two triangles
    QCOMPARE(m->model.mesh.n_faces(), size_t(12));
    QVERIFY(std::abs(enclosedVolume(m->model.mesh) - 1.0) < 1e-12);
    bool reported = false;
    for (const Diagnostic& d : diag.warnings) reported = reported || d.code == Code::ModelRepaired;
    QVERIFY(reported);
  }

  void groupsBecomePanelsWithASeamBetween() {
    MeshSoup s = cubeQuads();
    s.panel_names = {"body", "lid"};
    s.face_panel[1] = 1;  // the top
    Diagnostics diag;
    const auto m = repairMesh(s, diag);
    QVERIFY(m && diag.errors.empty());
    QCOMPARE(m->panel_names.size(), size_t(2));
    const auto seam = findStroke(m->sketch, "body | lid");
    QVERIFY(seam);
    int seam_edges = 0;
    for (auto e : m->model.mesh.edges()) seam_edges += m->model.feature(e).stroke == *seam;
    QCOMPARE(seam_edges, 4);  // the lid's four sides
  }

  void aPanelWithAnEdgeOfThreeFacesIsRefusedByName() {
    // A fin on the cube's bottom edge 0-1 in the cube's panel (that edge then has three of its
    // faces), and a separate square in a panel of its own, which goes on.
    MeshSoup s = cubeQuads();
    s.panel_names = {"cube", "square"};
    s.vertices.emplace_back(0.5, -1, 0);
    s.faces.push_back({0, 1, 8});
    s.face_panel.push_back(0);
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 5), Eigen::Vector3d(1, 0, 5), Eigen::Vector3d(1, 1, 5), Eigen::Vector3d(0, 1, 5)})
      s.vertices.push_back(p);
    s.faces.push_back({9, 10, 11, 12});
    s.face_panel.push_back(1);
    Diagnostics diag;
    const auto m = repairMesh(s, diag);
    QVERIFY(!diag.errors.empty());
    QCOMPARE(diag.errors.front().code, Code::NonManifoldEdge);
    QVERIFY(QString::fromStdString(diag.errors.front().message).contains("cube"));
    QVERIFY(m);
    QCOMPARE(m->repairs.refused_panels, std::vector<std::string>{"cube"});
    QCOMPARE(m->model.mesh.n_faces(), size_t(2));  // the square alone
    QVERIFY(std::abs(surfaceArea(m->model.mesh) - 1.0) < 1e-12);
  }
};

QTEST_APPLESS_MAIN(TestMeshRepair)
#include "test_mesh_repair.moc"

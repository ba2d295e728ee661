// Flattening an existing 3D model: `sketchfold-cli flatten` and the library under it, on model
// files the test writes (a cylinder of radius 40 mm and height 100 mm as a 48-gon prism, 20 rings).
//
// Over 450 lines: one case per model-file format, repair and refusal, sharing the writers of the
// test's model files.
#include "import/mesh_repair.h"
#include "io/read_mesh_file.h"
#include "pipeline/flatten_model.h"
#include "support/time_scale.h"

#include <QtTest/QtTest>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

using namespace sf;
using Json = nlohmann::json;

namespace {

constexpr int kSides = 48, kRings = 20;
constexpr double kRadius = 40, kHeight = 100;
// The unrolled prism: its perimeter by its height.
const double kWidth = 2 * kSides * kRadius * std::sin(M_PI / kSides);

// Grid vertex (i around, j up); `columns` is kSides + 1 for a cylinder cut at angle 0 (the
// last column repeats the first), kSides for a closed one. `bump` pushes the wall out (mm).
struct Cylinder {
  int columns = kSides + 1;
  double bump = 0;
  Eigen::Vector3d vertex(int i, int j) const {
    const double t = 2 * M_PI * (i % (kSides + 1)) / kSides, z = kHeight * j / kRings;
    const double r = kRadius + bump * std::sin(M_PI * j / kRings) * std::sin(M_PI * i / kSides);
    return {r * std::cos(t), r * std::sin(t), z};
  }
  int index(int i, int j) const { return j * columns + (i % columns); }
  // Triangles (0-based) of quad (i, j), and which half of the cylinder it is in.
  void forEachTriangle(const std::function<void(int, int, int, int)>& visit) const {
    for (int j = 0; j < kRings; ++j)
      for (int i = 0; i < kSides; ++i) {
        const int a = index(i, j), b = index(i + 1, j), c = index(i, j + 1), d = index(i + 1, j + 1), half = i < kSides / 2 ? 0 : 1;
        visit(a, b, d, half);
        visit(a, d, c, half);
      }
  }
};

QString writeFile(const QTemporaryDir& dir, const QString& name, const std::string& text) {
  const QString path = dir.filePath(name);
  std::ofstream(path.toStdString()) << text;
  return path;
}

std::string obj(const Cylinder& c, bool groups) {
  std::ostringstream s;
  s.precision(17);
  for (int j = 0; j <= kRings; ++j)
    for (int i = 0; i < c.columns; ++i) s << "v " << c.vertex(i, j).transpose() << "\n";
  std::ostringstream halves[2];
  c.forEachTriangle([&](int a, int b, int d, int half) { halves[groups ? half : 0] << "f " << a + 1 << " " << b + 1 << " " << d + 1 << "\n"; });
  s << (groups ? "g front\n" : "o upper\n") << halves[0].str();
  if (groups) s << "g back\n" << halves[1].str();
  return s.str();
}

std::string off(const Cylinder& c) {
  std::ostringstream s, faces;
  s.precision(17);
  int count = 0;
  c.forEachTriangle([&](int a, int b, int d, int) { faces << "3 " << a << " " << b << " " << d << "\n", ++count; });
  s << "OFF\n" << (kRings + 1) * c.columns << " " << count << " 0\n";
  for (int j = 0; j <= kRings; ++j)
    for (int i = 0; i < c.columns; ++i) s << c.vertex(i, j).transpose() << "\n";
  return s.str() + faces.str();
}

// ASCII STL of the triangles in the front half only (an STL has no shared vertices: a closed
// tube would weld shut, half of one is a disk).
std::string stlHalf(const Cylinder& c) {
  std::ostringstream s;
  s.precision(17);
  s << "solid half\n";
  std::vector<Eigen::Vector3d> p;
  for (int j = 0; j <= kRings; ++j)
    for (int i = 0; i < c.columns; ++i) p.push_back(c.vertex(i, j));
  c.forEachTriangle([&](int a, int b, int d, int half) {
    if (half != 0) return;
    s << "facet normal 0 0 0\nouter loop\n";
    for (int v : {a, b, d}) s << "vertex " << p[static_cast<size_t>(v)].transpose() << "\n";
    s << "endloop\nendfacet\n";
  });
  s << "endsolid half\n";
  return s.str();
}

std::string ply(const Cylinder& c) {
  std::ostringstream body;
  body.precision(17);
  int faces = 0;
  for (int j = 0; j <= kRings; ++j)
    for (int i = 0; i < c.columns; ++i) body << c.vertex(i, j).transpose() << "\n";
  c.forEachTriangle([&](int a, int b, int d, int) { body << "3 " << a << " " << b << " " << d << " 7\n", ++faces; });
  std::ostringstream s;
  s << "ply\nformat ascii 1.0\nelement vertex " << (kRings + 1) * c.columns << "\nproperty double x\nproperty double y\nproperty double z\n"
    << "element face " << faces << "\nproperty list uchar int vertex_indices\nproperty int panel\nend_header\n"
    << body.str();
  return s.str();
}

// The same as a binary PLY: double x, y, z; a uchar count and int indices; an int panel (7).
std::string binaryPly(const Cylinder& c, bool big_endian) {
  std::string body;
  auto put = [&](auto value) {
    char b[sizeof value];
    std::memcpy(b, &value, sizeof value);
    if (big_endian) std::reverse(b, b + sizeof value);
    body.append(b, sizeof value);
  };
  int faces = 0;
  for (int j = 0; j <= kRings; ++j)
    for (int i = 0; i < c.columns; ++i)
      for (int k = 0; k < 3; ++k) put(c.vertex(i, j)[k]);
  c.forEachTriangle([&](int a, int b, int d, int) {
    put(static_cast<unsigned char>(3));
    for (int v : {a, b, d}) put(static_cast<std::int32_t>(v));
    put(static_cast<std::int32_t>(7));
    ++faces;
  });
  std::ostringstream s;
  s << "ply\nformat " << (big_endian ? "binary_big_endian" : "binary_little_endian") << " 1.0\nelement vertex " << (kRings + 1) * c.columns
    << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << faces
    << "\nproperty list uchar int vertex_indices\nproperty int panel\nend_header\n";
  return s.str() + body;
}

// An open tray [-60, 60] x [-40, 40] x [0, 60] mm as an OBJ of five gridded rectangles sharing
// their edges' vertices, facing out: one panel whose bottom corners hold 90 deg each.
std::string trayObj() {
  std::ostringstream vertices, faces;
  vertices.precision(17);
  std::map<std::array<long long, 3>, int> index;
  auto vertex = [&](const Eigen::Vector3d& p) {
    const std::array<long long, 3> key{std::llround(p.x() * 1e6), std::llround(p.y() * 1e6), std::llround(p.z() * 1e6)};
    auto [it, added] = index.emplace(key, static_cast<int>(index.size()) + 1);
    if (added) vertices << "v " << p.transpose() << "\n";
    return it->second;
  };
  auto quad = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b, int n, int m, bool flip) {
    auto at = [&](int i, int j) { return vertex(o + a * (double(i) / n) + b * (double(j) / m)); };
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < n; ++i) {
        const int v00 = at(i, j), v10 = at(i + 1, j), v01 = at(i, j + 1), v11 = at(i + 1, j + 1);
        if (flip) faces << "f " << v00 << " " << v11 << " " << v10 << "\nf " << v00 << " " << v01 << " " << v11 << "\n";
        else faces << "f " << v00 << " " << v10 << " " << v11 << "\nf " << v00 << " " << v11 << " " << v01 << "\n";
      }
  };
  const Eigen::Vector3d o(-60, -40, 0);
  quad(o, {120, 0, 0}, {0, 80, 0}, 20, 14, true);
  quad(o, {120, 0, 0}, {0, 0, 60}, 20, 10, false);
  quad(o + Eigen::Vector3d(0, 80, 0), {120, 0, 0}, {0, 0, 60}, 20, 10, true);
  quad(o, {0, 80, 0}, {0, 0, 60}, 14, 10, true);
  quad(o + Eigen::Vector3d(120, 0, 0), {0, 80, 0}, {0, 0, 60}, 14, 10, false);
  return vertices.str() + faces.str();
}

// The file through the library, as the CLI runs it.
FlattenResult flattenFile(const QString& path, bool optimize = false, ImportedModel* imported_out = nullptr) {
  Diagnostics diag;
  const auto soup = io::readMeshFile(path.toStdString(), diag);
  if (!soup) return {};
  const auto imported = repairMesh(*soup, diag);
  if (!imported) return {};
  if (imported_out) *imported_out = *imported;
  FlattenOptions options;
  options.optimize = optimize;
  return flattenModel(*imported, options);
}

// A rectangle's sides from its area and its diagonal (the farthest two pattern points).
std::pair<double, double> rectangleSides(const Pattern& p) {
  double diagonal = 0;
  for (Eigen::Index a = 0; a < p.uv.rows(); ++a)
    for (Eigen::Index b = a + 1; b < p.uv.rows(); ++b) diagonal = std::max(diagonal, (p.uv.row(a) - p.uv.row(b)).norm());
  const double area = p.figures.area_2d_mm2, s = std::sqrt(diagonal * diagonal + 2 * area), d = std::sqrt(std::max(0.0, diagonal * diagonal - 2 * area));
  return {(s + d) / 2, (s - d) / 2};  // w + h = s, w - h = d
}

int runCli(const QStringList& args) {
  QProcess p;
  p.start(SKETCHFOLD_CLI, args);
  if (!p.waitForFinished(sf::test::waitMs(120000)) || p.exitStatus() != QProcess::NormalExit) return -1;
  return p.exitCode();
}

Json readJson(const QString& path) {
  std::ifstream in(path.toStdString());
  return Json::parse(in);
}

}  // namespace

class TestFlatten : public QObject {
  Q_OBJECT
 private slots:
  void cutCylinderFlattensToItsRectangle_data() {
    // Cut along a wall line (its first and last columns apart), or welded all round, a tube with
    // two rims, which is cut on along the shortest way from rim to rim (a wall line) with the
    // warning panel-cut: the same rectangle either way.
    QTest::addColumn<int>("columns");
    QTest::addColumn<bool>("cut_on");
    QTest::newRow("cut along a seam") << kSides + 1 << false;
    QTest::newRow("seamless tube, cut on") << kSides << true;
  }
  void cutCylinderFlattensToItsRectangle() {
    QFETCH(int, columns);
    QFETCH(bool, cut_on);
    QTemporaryDir dir;
    Cylinder cylinder;
    cylinder.columns = columns;
    const FlattenResult r = flattenFile(writeFile(dir, "cylinder.obj", obj(cylinder, false)));
    QVERIFY(r.ok && r.diag.errors.empty());
    QCOMPARE(r.diag.warnings.size(), size_t(cut_on ? 1 : 0));
    if (cut_on) QCOMPARE(r.diag.warnings[0].code, Code::PanelCut);
    QCOMPARE(r.unfolding.patterns.size(), size_t(1));
    const Pattern& p = r.unfolding.patterns[0];
    QCOMPARE(p.name, std::string("upper"));
    const auto [w, h] = rectangleSides(p);
    qInfo("cut cylinder: pattern %.4f x %.4f mm (expected %.4f x %.4f), L2 %.6f", w, h, kWidth, kHeight, p.figures.l2_stretch);
    QVERIFY(std::abs(w - kWidth) <= 1e-3 * kWidth);
    QVERIFY(std::abs(h - kHeight) <= 1e-3 * kHeight);
    QVERIFY(std::abs(p.figures.area_2d_mm2 - kWidth * kHeight) <= 1e-3 * kWidth * kHeight);
    QCOMPARE(p.figures.flipped_triangles, 0);
    // The cut is a seam of the panel with itself: both sides as long as the wall is high.
    QCOMPARE(r.unfolding.seams.size(), size_t(1));
    QVERIFY(std::abs(r.unfolding.seams[0].length_a_mm - kHeight) <= 1e-3 * kHeight);
    QVERIFY(std::abs(r.unfolding.seams[0].length_b_mm - kHeight) <= 1e-3 * kHeight);
    QCOMPARE(r.developability.percent_developable, 100.0);
  }

  void trayIsWarnedAboutAndCutFlat() {
    // An imported tray cannot lie flat: pattern-distorted names its panel; --suggest-seams lists
    // a dart into each corner; --auto-seams cuts the model so and its one piece unfolds exactly.
    QTemporaryDir dir;
    const QString tray = writeFile(dir, "tray.obj", trayObj());
    QCOMPARE(runCli({"flatten", tray, "-o", dir.filePath("plain"), "--quiet"}), 0);
    const Json plain = readJson(dir.filePath("plain/report.json"));
    bool warned = false;
    for (const auto& w : plain["warnings"]) warned = warned || (w["code"] == "pattern-distorted" && w["panel"] == 0);
    QVERIFY(warned);
    QVERIFY(!plain.contains("suggested_seams"));
    QCOMPARE(runCli({"flatten", tray, "-o", dir.filePath("cut"), "--quiet", "--auto-seams"}), 0);
    const Json r = readJson(dir.filePath("cut/report.json"));
    QCOMPARE(r["suggested_seams"].size(), size_t(4));
    for (const auto& c : r["suggested_seams"]) QCOMPARE(c["kind"].get<std::string>(), std::string("dart"));
    QCOMPARE(r["auto_seams"]["added"].get<int>(), 4);
    QVERIFY2(r["fidelity"]["worst_area_error"].get<double>() < 1e-3, r["fidelity"].dump().c_str());
    QVERIFY2(r["fidelity"]["worst_edge_length_error_p95"].get<double>() < 1e-3, r["fidelity"].dump().c_str());
    for (const auto& w : r["warnings"]) QVERIFY2(w["code"] != "pattern-distorted", w.dump().c_str());
    // The darts are sewn: each is a seam of the piece with itself, both sides 60 mm.
    int darts = 0;
    for (const auto& seam : r["seams"])
      if (seam["id"].get<std::string>().rfind("auto-seam-", 0) == 0) {
        ++darts;
        for (const char* side : {"length_a_mm", "length_b_mm"}) QVERIFY2(std::abs(seam[side].get<double>() - 60) < 0.06, seam.dump().c_str());
      }
    QCOMPARE(darts, 4);
  }

  void plyWithPanelPropertyGivesTheSameResult() {
    QTemporaryDir dir;
    const FlattenResult a = flattenFile(writeFile(dir, "cylinder.obj", obj(Cylinder{}, false)));
    const FlattenResult b = flattenFile(writeFile(dir, "cylinder.ply", ply(Cylinder{})));
    QVERIFY(a.ok && b.ok && b.diag.ok());
    QCOMPARE(b.unfolding.patterns.size(), size_t(1));
    QCOMPARE(b.unfolding.patterns[0].name, std::string("panel 7"));  // the PLY's panel value
    QVERIFY(std::abs(a.unfolding.patterns[0].figures.area_2d_mm2 - b.unfolding.patterns[0].figures.area_2d_mm2) <= 1e-9 * kWidth * kHeight);
    const auto [wa, ha] = rectangleSides(a.unfolding.patterns[0]);
    const auto [wb, hb] = rectangleSides(b.unfolding.patterns[0]);
    QVERIFY(std::abs(wa - wb) <= 1e-9 * kWidth && std::abs(ha - hb) <= 1e-9 * kHeight);
    // Binary PLY, either byte order, with its panel property.
    for (bool big : {false, true}) {
      const FlattenResult c = flattenFile(writeFile(dir, big ? "big.ply" : "little.ply", binaryPly(Cylinder{}, big)));
      QVERIFY(c.ok && c.diag.ok());
      QCOMPARE(c.unfolding.patterns.size(), size_t(1));
      QCOMPARE(c.unfolding.patterns[0].name, std::string("panel 7"));
      QVERIFY(std::abs(c.unfolding.patterns[0].figures.area_2d_mm2 - a.unfolding.patterns[0].figures.area_2d_mm2) <= 1e-9 * kWidth * kHeight);
    }
  }

  void offAndStlReadThroughOpenMesh() {
    QTemporaryDir dir;
    const FlattenResult o = flattenFile(writeFile(dir, "cylinder.off", off(Cylinder{})));
    QVERIFY(o.ok && o.diag.ok());
    const auto [w, h] = rectangleSides(o.unfolding.patterns.at(0));
    QVERIFY(std::abs(w - kWidth) <= 1e-3 * kWidth && std::abs(h - kHeight) <= 1e-3 * kHeight);
    ImportedModel imported;
    const FlattenResult s = flattenFile(writeFile(dir, "half.stl", stlHalf(Cylinder{})), false, &imported);
    QVERIFY(s.ok && s.diag.ok());
    QCOMPARE(imported.repairs.cut_edges, 0);  // an STL has no cuts to keep
    QCOMPARE(s.unfolding.patterns.size(), size_t(1));
    const auto [ws, hs] = rectangleSides(s.unfolding.patterns[0]);
    QVERIFY(std::abs(ws - kWidth / 2) <= 1e-3 * kWidth && std::abs(hs - kHeight) <= 1e-3 * kHeight);
  }

  void twoGroupsGiveTwoPatternsAndTheirSeams() {
    QTemporaryDir dir;
    Cylinder closed;
    closed.columns = kSides;
    const FlattenResult r = flattenFile(writeFile(dir, "halves.obj", obj(closed, true)));
    QVERIFY(r.ok && r.diag.ok());
    QCOMPARE(r.unfolding.patterns.size(), size_t(2));
    // Each half unrolls to half the perimeter by the height; the two vertical edges are seams.
    QCOMPARE(r.unfolding.seams.size(), size_t(2));
    for (const SeamFigures& s : r.unfolding.seams) {
      QCOMPARE(s.id.rfind("front | back", 0), size_t(0));
      QVERIFY(s.panel_a != s.panel_b);
      QVERIFY(std::abs(s.length_3d_mm - kHeight) <= 1e-9);
      QVERIFY(std::abs(s.length_a_mm - kHeight) <= 1e-3 * kHeight && std::abs(s.length_b_mm - kHeight) <= 1e-3 * kHeight);
    }
    for (const Pattern& p : r.unfolding.patterns) QVERIFY(std::abs(p.figures.area_2d_mm2 - kWidth * kHeight / 2) <= 1e-3 * kWidth * kHeight / 2);
  }

  void repairsAreCountedAndReported() {
    // The cut cylinder with: one face listed clockwise, one quad instead of its two triangles, a
    // face listed twice, a degenerate face, and a second piece (a far triangle) in the same group.
    QTemporaryDir dir;
    std::string text = obj(Cylinder{}, false);
    const size_t first = text.find("\nf ") + 1, end = text.find('\n', first);
    std::istringstream face(text.substr(first + 2, end - first - 2));
    int a, b, c;
    face >> a >> b >> c;
    text.replace(first, end - first, "f " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(b));
    text += "f " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(b) + "\n";  // repeated
    text += "f 1 1 2\n";                                                                          // degenerate
    text += "v 500 0 0\nv 510 0 0\nv 510 10 0\nv 500 10 0\nf -4 -3 -2 -1\n";                     // a second piece, a quad
    const QString path = writeFile(dir, "repaired.obj", text);
    ImportedModel imported;
    const FlattenResult r = flattenFile(path, false, &imported);
    QVERIFY(r.ok);
    const ImportRepairs& rep = imported.repairs;
    QCOMPARE(rep.flipped_faces, 1);
    QCOMPARE(rep.duplicate_faces_removed, 1);
    QCOMPARE(rep.degenerate_faces_removed, 1);
    QCOMPARE(rep.triangulated_polygons, 1);
    QCOMPARE(rep.split_panels, 1);
    QCOMPARE(rep.welded_vertices, kRings + 1);
    QCOMPARE(r.unfolding.patterns.size(), size_t(2));
    QCOMPARE(r.unfolding.patterns[1].name, std::string("upper (2)"));
    QVERIFY(std::abs(r.unfolding.patterns[1].figures.area_2d_mm2 - 100) <= 1e-9);
    QCOMPARE(r.unfolding.patterns[0].figures.flipped_triangles, 0);
    // The CLI says so in the report, and succeeds.
    QTemporaryDir out;
    QCOMPARE(runCli({"flatten", path, "-o", out.path(), "--quiet"}), 0);
    const Json report = readJson(out.filePath("report.json"));
    QCOMPARE(report["import"]["flipped_faces"].get<int>(), 1);
    QCOMPARE(report["warnings"][0]["code"].get<std::string>(), std::string("model-repaired"));
    for (const char* file : {"patterns.svg", "patterns.pdf", "patterns.dxf", "model.vtp", "model.obj", "model.ply"}) QVERIFY2(QFile::exists(out.filePath(file)), file);
  }

  void optimizeRaisesDevelopabilityAndKeepsTheSeams() {
    QTemporaryDir dir;
    Cylinder bumped;
    bumped.bump = 4;
    ImportedModel imported;
    const FlattenResult r = flattenFile(writeFile(dir, "bumped.obj", obj(bumped, false)), true, &imported);
    QVERIFY(r.ok);
    qInfo("bumped cylinder: %.1f %% developable as imported, %.1f %% optimized (%d loop iterations, polish %d iterations, kept %d)",
          r.imported_percent_developable, r.developability.percent_developable, r.loop.iterations, r.polish.iterations, r.polish.kept);
    QVERIFY(r.optimized);
    QVERIFY(r.developability.percent_developable > r.imported_percent_developable + 20);
    // Panel boundaries and seams are held: every such vertex is where the file put it.
    for (auto v : r.model.mesh.vertices())
      if (!isPanelInterior(r.model, v)) QCOMPARE(r.model.mesh.point(v), imported.model.mesh.point(v));
  }

  void foundCrashesStayFixed_data() {
    // Inputs that once crashed or hung flatten or broke the repair (tests/data/regression-models/,
    // from fuzzing), and what each gives now: refused as unreadable, naming the file and line, or
    // flattened.
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("refused");  // the error code; empty: flattened
    const std::map<QString, QString> outcome = {{"obj-invalid-utf8-index.obj", "model-unreadable"},
                                                {"off-header-only.off", "model-unreadable"},
                                                {"ply-invalid-utf8-type.ply", "model-unreadable"},
                                                {"stl-fans-meeting-at-a-vertex.stl", ""}};
    // Every file there has its outcome here: a new finding gets a row.
    const QStringList files = QDir(QString(SKETCHFOLD_TEST_DATA) + "/regression-models").entryList(QDir::Files);
    QCOMPARE(static_cast<size_t>(files.size()), outcome.size());
    for (const QString& f : files) {
      QVERIFY2(outcome.count(f), qPrintable(f + " has no row"));
      QTest::newRow(qPrintable(f)) << f << outcome.at(f);
    }
  }
  void foundCrashesStayFixed() {
    QFETCH(QString, file);
    QFETCH(QString, refused);
    const QString path = QString(SKETCHFOLD_TEST_DATA) + "/regression-models/" + file;
    QTemporaryDir out;
    const int status = runCli({"flatten", path, "-o", out.path(), "--quiet"});
    QVERIFY(QFile::exists(out.filePath("report.json")));
    const Json report = readJson(out.filePath("report.json"));
    if (refused.isEmpty()) {
      QCOMPARE(status, 0);
      QVERIFY(report["errors"].empty());
      QVERIFY(!report["patterns"].empty());
    } else {
      QCOMPARE(status, 2);
      QCOMPARE(report["errors"].size(), size_t(1));
      QCOMPARE(QString::fromStdString(report["errors"][0]["code"].get<std::string>()), refused);
      const QString message = QString::fromStdString(report["errors"][0]["message"].get<std::string>());
      QVERIFY2(message.startsWith(file + ", line "), qPrintable(message));
    }
    Diagnostics diag;  // and what the repair makes of any of them is a manifold mesh
    if (const auto soup = io::readMeshFile(path.toStdString(), diag))
      if (const auto model = repairMesh(*soup, diag)) QVERIFY(isEdgeManifold(model->model.mesh));
  }

  void brokenFilesAreRejectedWithTheirReason_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("code");
    QTest::addColumn<QString>("says");
    const std::string cut = obj(Cylinder{}, false);
    size_t line_50 = 0;  // the file cut inside the first number of its line 50, a vertex
    for (int n = 0; n < 49; ++n) line_50 = cut.find('\n', line_50) + 1;
    QTest::newRow("truncated obj") << "t.obj" << QString::fromStdString(cut.substr(0, line_50 + 4)) << "model-unreadable" << "line 50";
    QTest::newRow("nan coordinate") << "n.obj" << "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n" << "non-finite-coordinate" << "line 2";
    QTest::newRow("index out of range") << "i.obj" << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n" << "model-unreadable" << "vertex 4";
    QTest::newRow("non-manifold edge") << "m.obj" << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n"
                                       << "non-manifold-edge" << "3 faces";
    QTest::newRow("empty file") << "e.obj" << "" << "model-unreadable" << "no faces";
    QTest::newRow("truncated ply") << "t.ply"
                                   << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
                                      "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n"
                                   << "model-unreadable" << "2 of its 3";
    QTest::newRow("binary ply cut short") << "b.ply"
                                          << "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nproperty float y\n"
                                             "property float z\nend_header\n0123456789"
                                          << "model-unreadable" << "shorter than its header";
    QTest::newRow("truncated off") << "t.off" << "OFF\n3 1 0\n0 0 0\n1 0 0\n" << "model-unreadable" << "2 of its 3 vertices";
    QTest::newRow("off without counts") << "c.off" << "OFF\n" << "model-unreadable" << "counts";
    QTest::newRow("binary stl cut short") << "b.stl" << QString(84, QChar(1)) << "model-unreadable" << "truncated";
    QTest::newRow("not an stl") << "g.stl" << "garbage\n" << "model-unreadable" << "g.stl";
    QTest::newRow("unknown format") << "m.xyz" << "1 2 3\n" << "model-unreadable" << "unknown model format";
    QTest::newRow("closed, not a disk") << "tetrahedron.obj"
                                        << "o upper\nv 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n"
                                        << "panel-not-disk" << "upper";
  }
  void brokenFilesAreRejectedWithTheirReason() {
    QFETCH(QString, name);
    QFETCH(QString, text);
    QFETCH(QString, code);
    QFETCH(QString, says);
    QTemporaryDir dir, out;
    const QString path = writeFile(dir, name, text.toStdString());
    QCOMPARE(runCli({"flatten", path, "-o", out.path(), "--quiet"}), 2);  // rejected input, not a crash (-1) or 1
    const Json r = readJson(out.filePath("report.json"));
    QCOMPARE(r["status"].get<std::string>(), std::string("error"));
    bool found = false;
    for (const Json& e : r["errors"])
      found = found || (e["code"].get<std::string>() == code.toStdString() && QString::fromStdString(e["message"].get<std::string>()).contains(says));
    QVERIFY2(found, qPrintable(QString::fromStdString(r["errors"].dump())));
  }
};

QTEST_GUILESS_MAIN(TestFlatten)
#include "test_flatten.moc"

// sketchfold-cli as a user runs it: exit codes, report.json and the mesh files.
#include "io/project_file.h"
#include "silhouette/constraint_figures.h"
#include "support/examples.h"
#include "support/time_scale.h"

#include <QImage>
#include <QtTest/QtTest>

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>

using namespace sf;
using namespace sf::test;
using Json = nlohmann::json;

namespace {

int runCli(const QStringList& args, QString* err = nullptr, bool without_display = false) {
  QProcess p;
  if (without_display) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    env.remove("XDG_RUNTIME_DIR");  // a bare server's, where Qt talks of its runtime folder
    p.setProcessEnvironment(env);
  }
  p.start(SKETCHFOLD_CLI, args);
  if (!p.waitForFinished(waitMs(120000))) return -1;
  const QString stderr_text = QString::fromUtf8(p.readAllStandardError());
  if (err) *err = stderr_text;
  if (p.exitStatus() == QProcess::NormalExit) return p.exitCode();
  qWarning("sketchfold-cli %s crashed; its stderr:\n%s", qPrintable(args.join(' ')), qPrintable(stderr_text));
  return -2;
}

Json readJson(const QString& path) {
  std::ifstream in(path.toStdString());
  return Json::parse(in);
}

// Whether a report's constraint figures are within its tolerances, and whether its warnings
// say so: one `constraint-not-met` warning naming a stroke per figure out (the coverage one
// naming the least covered silhouette), none when all are in.
struct ConstraintCheck {
  bool met = false;
  bool reported = false;
};
ConstraintCheck checkConstraints(const Json& r) {
  const Json& c = r["constraints"];
  const bool coverage_out = c["silhouette_coverage"].get<double>() < 1;
  const int out = (c["silhouette_max_dev_mm"].get<double>() > kExactMatch_mm ? 1 : 0) +
                  (c["feature_max_dev_mm"].get<double>() > kExactMatch_mm ? 1 : 0) +
                  (c["silhouette_max_protrusion_mm"].get<double>() > kProtrusionTolerance_mm ? 1 : 0) + (coverage_out ? 1 : 0);
  int warned = 0;
  bool named = true, coverage_named = !coverage_out;
  for (const auto& w : r["warnings"]) {
    if (w["code"] != "constraint-not-met") continue;
    ++warned;
    const std::string stroke = w.value("stroke", std::string());
    named = named && !stroke.empty();
    coverage_named = coverage_named || (stroke == c["least_covered_silhouette"] && w["message"].get<std::string>().find("along only") != std::string::npos);
  }
  ConstraintCheck check;
  check.met = out == 0;
  check.reported = warned == out && named && coverage_named;
  if (!check.reported) qWarning("constraints %s, warnings %s", c.dump().c_str(), r["warnings"].dump().c_str());
  return check;
}

int countLines(const QString& path, const char* prefix) {
  std::ifstream in(path.toStdString());
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

}  // namespace

class TestCli : public QObject {
  Q_OBJECT
 private slots:
  void runWritesReportAndModel_data() {
    QTest::addColumn<QString>("name");
    for (const auto& n : exampleNames()) QTest::newRow(n.c_str()) << QString::fromStdString(n);
  }
  void runWritesReportAndModel() {
    QFETCH(QString, name);
    QTemporaryDir out;
    QString err;
    QCOMPARE(runCli({"run", QString::fromStdString(examplePath(name.toStdString())), "-o", out.path()}, &err), 0);
    QVERIFY(err.contains("initialize"));  // progress lines on stderr
    const Json r = readJson(out.filePath("report.json"));
    QCOMPARE(r["status"].get<std::string>(), std::string("ok"));
    QVERIFY(r["errors"].empty());
    const int vertices = r["mesh"]["vertices"], faces = r["mesh"]["faces"];
    QVERIFY(vertices > 0 && faces > 0);
    QVERIFY(r["timing_s"]["hull"].get<double>() >= 0);
    QVERIFY(r["timing_s"]["total"].get<double>() >= r["timing_s"]["hull"].get<double>());
    QCOMPARE(countLines(out.filePath("model.obj"), "v "), vertices);
    QCOMPARE(countLines(out.filePath("model.obj"), "f "), faces);
    std::ifstream ply(out.filePath("model.ply").toStdString());
    std::string header((std::istreambuf_iterator<char>(ply)), {});
    QVERIFY(header.find("element vertex " + std::to_string(vertices)) != std::string::npos);
    QVERIFY(header.find("property double defect") != std::string::npos);
    QVERIFY(header.find("property int panel") != std::string::npos);
    // VTK XML poly data with the arrays of the contract.
    std::ifstream vtp(out.filePath("model.vtp").toStdString());
    const std::string xml((std::istreambuf_iterator<char>(vtp)), {});
    QVERIFY(xml.find("NumberOfPoints=\"" + std::to_string(vertices) + "\"") != std::string::npos);
    for (const char* array : {"Name=\"defect_deg_per_m2\"", "Name=\"panel\"", "Name=\"feature\""})
      QVERIFY2(xml.find(array) != std::string::npos, array);
    QVERIFY(r["developability"]["percent_developable"].get<double>() >= 0);
    // The loop alone meets every constraint on every example (the Ceres polish is off).
    const ConstraintCheck constraints = checkConstraints(r);
    QVERIFY(constraints.reported);
    QVERIFY2(constraints.met, r["constraints"].dump().c_str());
    QVERIFY(!r["polish"]["ran"].get<bool>());
    // Patterns and the error map.
    for (const char* file : {"patterns.svg", "patterns.pdf", "patterns.dxf", "errormap.png"})
      QVERIFY2(QFileInfo(out.filePath(file)).size() > 0, file);
    QVERIFY(!r["patterns"].empty());
    // L2 stretch is at least 1 (an isometry, as the cylinder's, gives 1 up to rounding).
    QVERIFY(r["stretch"]["l2"].get<double>() >= 1.0 - 1e-9);
    for (const auto& p : r["patterns"]) QCOMPARE(p["flipped_triangles"].get<int>(), 0);
    QVERIFY(r["timing_s"]["unfold"].get<double>() > 0);
    // Fidelity, unscaled: the area error is the two areas' ratio, the fidelity block the worst
    // pattern, and `pattern-distorted` names exactly the panels out of tolerance.
    double worst_area = 0, worst_p95 = 0;
    for (const auto& p : r["patterns"]) {
      const double area_error = p["area_error"], p95 = p["edge_length_error"]["p95"];
      QVERIFY(std::abs(area_error - (p["area_2d_mm2"].get<double>() / p["area_3d_mm2"].get<double>() - 1)) < 1e-9);
      QVERIFY(p["edge_length_error"]["mean"].get<double>() <= p["edge_length_error"]["max"].get<double>());
      QVERIFY(p["curvature_deg"].get<double>() >= 0);
      worst_area = std::max(worst_area, std::abs(area_error));
      worst_p95 = std::max(worst_p95, p95);
      bool warned = false;
      for (const auto& w : r["warnings"]) warned = warned || (w["code"] == "pattern-distorted" && w["panel"] == p["panel"]);
      QCOMPARE(warned, std::abs(area_error) > 0.01 || p95 > 0.02);
    }
    QCOMPARE(r["fidelity"]["worst_area_error"].get<double>(), worst_area);
    QCOMPARE(r["fidelity"]["worst_edge_length_error_p95"].get<double>(), worst_p95);
  }

  void autoSeamsAddsTheSuggestionsAndRunsAgain() {
    // The open tray: --suggest-seams lists darts (strokes in a view, mm; the back corner, which
    // no view sees, as a pair); --auto-seams adds them, saves with-seams.sfold (which reads back
    // with them as seam strokes) and runs it again: one piece, a cross within tolerance.
    QTemporaryDir listed, added;
    const QString tray = QString(SKETCHFOLD_TEST_DATA) + "/open-tray.sfold";  // the box example without its corner seams
    QCOMPARE(runCli({"run", tray, "-o", listed.path(), "--quiet", "--suggest-seams"}), 0);
    const Json suggested = readJson(listed.filePath("report.json"));
    QVERIFY(!suggested["suggested_seams"].empty());
    for (const auto& c : suggested["suggested_seams"]) {
      QVERIFY(c["points"].size() >= 2);
      QVERIFY(c["kind"] == "dart" || c["kind"] == "seam");
      QVERIFY(c["view"] == "front" || c["view"] == "side" || c["view"] == "top");
    }
    QVERIFY(suggested["suggested_fidelity"]["worst_area_error"].get<double>() < suggested["fidelity"]["worst_area_error"].get<double>());
    // Without the option the report has no suggestions (the run stays fast).
    QTemporaryDir plain;
    QCOMPARE(runCli({"run", tray, "-o", plain.path(), "--quiet"}), 0);
    QVERIFY(!readJson(plain.filePath("report.json")).contains("suggested_seams"));

    QCOMPARE(runCli({"run", tray, "-o", added.path(), "--quiet", "--auto-seams"}), 0);
    const Json r = readJson(added.filePath("report.json"));
    const io::LoadResult saved = io::readProject(added.filePath("with-seams.sfold").toStdString());
    QVERIFY(saved.project);
    int seams = 0;
    for (View v : kAllViews)
      for (const Stroke& st : saved.project->sketch.view(v).strokes) seams += st.id.rfind("auto-seam-", 0) == 0 && st.type == StrokeType::Seam;
    QCOMPARE(seams, static_cast<int>(r["suggested_seams"].size()));
    int paired = 0;
    for (const auto& c : r["suggested_seams"]) paired += c.contains("pair") ? 1 : 0;
    QCOMPARE(r["auto_seams"]["added"].get<int>(), seams - paired / 2);  // a pair is one cut
    // The tray's curvature sits on the creases where the front outline's walls meet the side
    // outline's: one seam along the front outline's sides and bottom makes front, back and a
    // strip round the bottom, each flat.
    QCOMPARE(r["auto_seams"]["added"].get<int>(), 1);
    QVERIFY(r["auto_seams"]["added"].get<int>() <= r["auto_seams"]["suggested"].get<int>());
    QCOMPARE(r["auto_seams"]["after"]["pieces"].get<int>(), 3);
    qInfo("box --auto-seams: %d seam(s); worst area error %.2f %% -> %.2f %% (%.2f %% on the model cut), edge p95 %.1f %% -> %.1f %%", seams,
          100 * r["auto_seams"]["before"]["worst_area_error"].get<double>(), 100 * r["auto_seams"]["after"]["worst_area_error"].get<double>(),
          100 * suggested["suggested_fidelity"]["worst_area_error"].get<double>(),
          100 * r["auto_seams"]["before"]["worst_edge_length_error_p95"].get<double>(),
          100 * r["auto_seams"]["after"]["worst_edge_length_error_p95"].get<double>());
    QVERIFY(r["auto_seams"]["after"]["worst_area_error"].get<double>() <= 0.01);
    QVERIFY(r["auto_seams"]["after"]["worst_edge_length_error_p95"].get<double>() <= 0.02);
    for (const auto& w : r["warnings"]) QVERIFY2(w["code"] != "pattern-distorted", w["message"].get<std::string>().c_str());
    QCOMPARE(r["fidelity"]["worst_area_error"], r["auto_seams"]["after"]["worst_area_error"]);
  }

  void errorMapWithoutADisplay() {
    // No DISPLAY (CI, servers): the CLI starts its own Xvfb instead of letting VTK abort.
    QTemporaryDir out;
    QString err;
    QCOMPARE(runCli({"run", QString::fromStdString(examplePath("cylinder")), "-o", out.path(), "--quiet"}, &err, true), 0);
    QVERIFY2(QFileInfo(out.filePath("errormap.png")).size() > 0, qPrintable(err));
    const QImage image(out.filePath("errormap.png"));
    QCOMPARE(image.size(), QSize(1200, 900));
    const Json r = readJson(out.filePath("report.json"));
    QVERIFY(r["warnings"].empty());
    // Quiet and without a warning, it says nothing: no library's chatter reaches the terminal.
    QVERIFY2(err.trimmed().isEmpty(), qPrintable(err));
  }

  void panelThatIsNotADiskIsAnError() {
    // The cylinder without its seam and rims, closed: outputs are written, the report names the
    // panel, exit 2.
    QTemporaryDir out;
    std::ifstream in(examplePath("cylinder"));
    Json project = Json::parse(in);
    auto& strokes = project["views"]["front"]["strokes"];
    for (auto it = strokes.begin(); it != strokes.end();)
      it = (*it)["type"] != "silhouette" ? strokes.erase(it) : it + 1;
    std::ofstream(out.filePath("closed.sfold").toStdString()) << project.dump();
    QCOMPARE(runCli({"run", out.filePath("closed.sfold"), "-o", out.filePath("o"), "--quiet"}), 2);
    const Json r = readJson(out.filePath("o/report.json"));
    QCOMPARE(r["status"].get<std::string>(), std::string("error"));
    QCOMPARE(r["errors"][0]["code"].get<std::string>(), std::string("panel-not-disk"));
    QVERIFY(QFileInfo(out.filePath("o/model.obj")).size() > 0);
  }

  void quietMeansNoProgress() {
    QTemporaryDir out;
    QString err;
    QCOMPARE(runCli({"run", QString::fromStdString(examplePath("box")), "-o", out.path(), "--quiet"}, &err), 0);
    QVERIFY2(!err.contains("initialize"), qPrintable(err));
  }

  void rejectedInputExitsTwoWithAReport() {
    QTemporaryDir out;
    const QString bad = out.filePath("bad.sfold");
    {
      std::ofstream f(bad.toStdString());
      f << R"({"format": "sketchfold", "version": 1, "views": {"front": {"strokes": [
            {"id": "f-sil", "type": "silhouette", "closed": false, "points": [[0,0],[10,0],[10,10]]}]}}})";
    }
    QString err;
    QCOMPARE(runCli({"run", bad, "-o", out.filePath("o")}, &err), 2);
    QVERIFY(err.contains("f-sil"));
    const Json r = readJson(out.filePath("o/report.json"));
    QCOMPARE(r["status"].get<std::string>(), std::string("error"));
    bool named = false;
    for (const auto& e : r["errors"]) named = named || (e["code"] == "silhouette-not-closed" && e["stroke"] == "f-sil");
    QVERIFY(named);
    QCOMPARE(runCli({"validate", bad}), 2);
  }

  void perturbedSketchesDoNotCrash_data() {
    // Inputs that once crashed CGAL's mesher (a feature piece crossing a mesh line where no
    // point joined them), found by jittering the boot's strokes.
    QTest::addColumn<QString>("file");
    QTest::newRow("jittered fold") << "boot-jittered-fold.sfold";
    QTest::newRow("perturbed 2") << "boot-perturbed-2.sfold";
    // The doctor bag drawn through the application before its strokes were simplified: CGAL's
    // mesher used to cascade on one side-view piece (190,000 vertices, or a segfault in
    // star_hole), then stopped at its vertex limit (tessellation-failed); with input conditioning
    // (its side and top views made to span the front's extent) it is modelled.
    QTest::newRow("crowded replayed bag") << "crowded-replayed-bag.sfold";
  }
  void perturbedSketchesDoNotCrash() {
    QFETCH(QString, file);
    QTemporaryDir out;
    const int rc = runCli({"run", QString(SKETCHFOLD_TEST_DATA) + "/regression/" + file, "-o", out.path(), "--max-iterations", "1", "--quiet"});
    QCOMPARE(rc, 0);  // each is modelled now, its patterns written
    const Json r = readJson(out.filePath("report.json"));
    QVERIFY(r["errors"].empty());
    QVERIFY(!r["patterns"].empty());
    std::ifstream in((QString(SKETCHFOLD_TEST_DATA) + "/regression/" + file).toStdString());
    std::set<std::string> ids;
    const Json design = Json::parse(in);
    for (const auto& [name, view] : design["views"].items())
      for (const auto& s : view["strokes"]) ids.insert(s["id"].get<std::string>());
    for (const auto* list : {&r["errors"], &r["warnings"]})
      for (const auto& d : *list)
        if (d.contains("stroke")) QVERIFY2(ids.count(d["stroke"].get<std::string>()), d.dump().c_str());
  }

  void badInputCatalogue_data() {
    // tests/data/bad-input/catalogue.json (written by make_catalogue.py): each file, the code
    // and the stroke the report must name.
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("code");
    QTest::addColumn<QString>("stroke");
    std::ifstream in(std::string(SKETCHFOLD_TEST_DATA) + "/bad-input/catalogue.json");
    for (const auto& c : Json::parse(in))
      QTest::newRow(c["file"].get<std::string>().c_str()) << QString::fromStdString(c["file"].get<std::string>())
                                                         << QString::fromStdString(c["code"].get<std::string>())
                                                         << QString::fromStdString(c["stroke"].get<std::string>());
  }
  void badInputCatalogue() {
    QFETCH(QString, file);
    QFETCH(QString, code);
    QFETCH(QString, stroke);
    QTemporaryDir out;
    QString err;
    QCOMPARE(runCli({"run", QString(SKETCHFOLD_TEST_DATA) + "/bad-input/" + file, "-o", out.path(), "--quiet"}, &err), 2);
    const Json r = readJson(out.filePath("report.json"));
    QCOMPARE(r["status"].get<std::string>(), std::string("error"));
    QVERIFY(!r["errors"].empty());
    const Json& e = r["errors"][0];
    QCOMPARE(QString::fromStdString(e["code"].get<std::string>()), code);
    QCOMPARE(QString::fromStdString(e.value("stroke", std::string())), stroke);
    QVERIFY(!e["message"].get<std::string>().empty());
    QVERIFY2(err.contains(code), qPrintable(err));  // stderr repeats it
  }

  void degenerateGeometryWorksOrSaysWhy_data() {
    // The open tray (box example) drawn in degenerate ways. `must_work`: the run succeeds with
    // every constraint met; otherwise it ends, or is refused with a message naming the stroke or
    // field at fault. Never a crash or a hang.
    QTest::addColumn<QString>("case_name");
    QTest::addColumn<bool>("must_work");
    for (const auto& [name, must] : std::vector<std::pair<const char*, bool>>{{"collinear points", true},
                                                                             {"duplicate points", true},
                                                                             {"seam ends on the outline", true},
                                                                             {"paired borders along hull edges", true},
                                                                             {"points a nanometre apart", true},
                                                                             {"seam along a hull edge", false},
                                                                             {"thin slot", false},
                                                                             {"thin wall", false}})
      QTest::newRow(name) << QString(name) << must;
  }
  void degenerateGeometryWorksOrSaysWhy() {
    QFETCH(QString, case_name);
    QFETCH(bool, must_work);
    io::Project project;
    Sketch& s = project.sketch = boxSketch(60, 40, 60);
    auto& front = s.view(View::Front).strokes;
    auto& side = s.view(View::Side).strokes;
    auto& top = s.view(View::Top).strokes;
    front.push_back(makeStroke("f-top", StrokeType::Border, {{-60, 60}, {60, 60}}, false));
    const std::string c = case_name.toStdString();
    if (c == "collinear points") {
      front[0].points = {{-60, 0}, {-20, 0}, {20, 0}, {60, 0}, {60, 30}, {60, 60}, {0, 60}, {-60, 60}, {-60, 30}};
    } else if (c == "duplicate points") {
      std::vector<Eigen::Vector2d> doubled;
      for (const auto& p : front[0].points) doubled.push_back(p), doubled.push_back(p);
      front[0].points = doubled;
      front.push_back(makeStroke("f-seam", StrokeType::Seam, {{0, 60}, {0, 30}, {0, 30}, {0, 0}}, false));
    } else if (c == "seam ends on the outline") {
      front.push_back(makeStroke("f-seam", StrokeType::Seam, {{0, 60}, {0, 0}}, false));
    } else if (c == "paired borders along hull edges") {
      side.push_back(makeStroke("s-top", StrokeType::Border, {{-40, 60}, {40, 60}}, false));
      front.back().pair = "s-top";
      side.back().pair = "f-top";
    } else if (c == "points a nanometre apart") {
      front[0].points.insert(front[0].points.begin() + 1, Eigen::Vector2d(-60 + 1e-6, 1e-6));
    } else if (c == "seam along a hull edge") {
      front.push_back(makeStroke("f-seam", StrokeType::Seam, {{-60, 60}, {-60, 0}}, false));
    } else if (c == "thin slot") {  // two walls 0.5 mm apart
      top[0].points = {{-60, -40}, {60, -40}, {60, 40}, {0.25, 40}, {0.25, 0}, {-0.25, 0}, {-0.25, 40}, {-60, 40}};
    } else if (c == "thin wall") {  // a wall 0.5 mm thick joining two halves
      top[0].points = {{-60, -40}, {-0.25, -40}, {-0.25, 20}, {0.25, 20}, {0.25, -40}, {60, -40}, {60, 40}, {-60, 40}};
    }
    QTemporaryDir out;
    Diagnostics diag;
    QVERIFY(io::writeProject(project, out.filePath("degenerate.sfold").toStdString(), diag));
    QString err;
    const int status = runCli({"run", out.filePath("degenerate.sfold"), "-o", out.filePath("o"), "--quiet"}, &err);
    QVERIFY2(status == 0 || (!must_work && status == 2), qPrintable(QString("exit %1: %2").arg(status).arg(err)));
    const Json r = readJson(out.filePath("o/report.json"));
    if (status == 2) {
      const Json& e = r["errors"][0];
      QVERIFY(!e["message"].get<std::string>().empty());
      QVERIFY2(!e.value("stroke", std::string()).empty() || !e.value("path", std::string()).empty(), qPrintable(err));
      return;
    }
    QCOMPARE(r["status"].get<std::string>(), std::string("ok"));
    // A run that ends with a figure out of tolerance says so (the thin wall has ended more than
    // 0.05 mm past its outline in ASan's build and within it in the release build).
    const ConstraintCheck check = checkConstraints(r);
    QVERIFY(check.reported);
    if (!must_work) return;
    QVERIFY(check.met);
    for (const auto& p : r["patterns"]) QCOMPARE(p["flipped_triangles"].get<int>(), 0);
  }

  void timeBudgetStopsTheRun() {
    // A budget the boot cannot meet (1 s at a fine mesh): exit 2 with the reason, no hang.
    QTemporaryDir out;
    QCOMPARE(runCli({"run", QString::fromStdString(examplePath("boot")), "-o", out.path(), "--quiet", "--time-limit", "1",
                     "--target-vertices", "60000"}),
             2);
    const Json r = readJson(out.filePath("report.json"));
    QCOMPARE(r["errors"][0]["code"].get<std::string>(), std::string("time-budget-exceeded"));
    QVERIFY(QString::fromStdString(r["errors"][0]["message"].get<std::string>()).endsWith("(--time-limit SECONDS)"));
  }

  void memoryBudgetStopsTheRun() {
    // The boot at 100k vertices needs more than 150 MB: exit 2 with the reason, no crash.
    QTemporaryDir out;
    QString err;
    QCOMPARE(runCli({"run", QString::fromStdString(examplePath("boot")), "-o", out.path(), "--quiet", "--memory-limit", "150",
                     "--target-vertices", "100000"},
                    &err),
             2);
    const Json r = readJson(out.filePath("report.json"));
    QCOMPARE(r["errors"][0]["code"].get<std::string>(), std::string("memory-budget-exceeded"));
    QVERIFY2(err.contains("150 MB") && err.contains("(--memory-limit MB)"), qPrintable(err));
    QCOMPARE(runCli({"run", QString::fromStdString(examplePath("boot")), "-o", out.path(), "--memory-limit", "12"}), 2);  // usage
  }

  void validateAcceptsTheExamples() {
    for (const auto& n : exampleNames()) QCOMPARE(runCli({"validate", QString::fromStdString(examplePath(n))}), 0);
  }

  void usageErrors() {
    QCOMPARE(runCli({}), 2);
    QCOMPARE(runCli({"run", QString::fromStdString(examplePath("box"))}), 2);                 // no -o
    QCOMPARE(runCli({"run", QString::fromStdString(examplePath("box")), "-o", "/tmp/x", "--target-vertices", "many"}), 2);
    QCOMPARE(runCli({"frobnicate"}), 2);
    QCOMPARE(runCli({"--help"}), 0);
    QCOMPARE(runCli({"--version"}), 0);
  }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"

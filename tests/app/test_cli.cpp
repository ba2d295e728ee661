// sketchfold-cli as a user runs it: exit codes, report.json and the mesh files.
#include "support/examples.h"

#include <QtTest/QtTest>

#include <nlohmann/json.hpp>

#include <fstream>

using namespace sf::test;
using Json = nlohmann::json;

namespace {

int runCli(const QStringList& args, QString* err = nullptr) {
  QProcess p;
  p.start(SKETCHFOLD_CLI, args);
  if (!p.waitForFinished(120000)) return -1;
  if (err) *err = QString::fromUtf8(p.readAllStandardError());
  return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
}

Json readJson(const QString& path) {
  std::ifstream in(path.toStdString());
  return Json::parse(in);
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
  }
  void perturbedSketchesDoNotCrash() {
    QFETCH(QString, file);
    QTemporaryDir out;
    const int rc = runCli({"run", QString(SKETCHFOLD_TEST_DATA) + "/regression/" + file, "-o", out.path(), "--max-iterations", "1", "--quiet"});
    QVERIFY2(rc == 0 || rc == 2, qPrintable(QString("exit status %1").arg(rc)));
    QVERIFY(QFile::exists(out.filePath("report.json")));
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

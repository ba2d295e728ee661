// The project file: round trips, unknown fields, and every validation of docs/format.md with its code
// and the stroke id (or JSON path) it names.
#include "io/project_file.h"
#include "support/examples.h"

#include <QtTest/QtTest>

#include <fstream>
#include <functional>

using namespace sf;
using namespace sf::test;
using io::Json;

namespace {

// A valid project: a box in three views with a border, a seam and a paired fold.
Json baseProject() {
  return Json::parse(R"({
    "format": "sketchfold", "version": 1, "name": "test box", "units": "mm",
    "views": {
      "front": { "strokes": [
        { "id": "f-sil", "type": "silhouette", "closed": true, "points": [[-50,0],[50,0],[50,100],[-50,100]] },
        { "id": "f-top", "type": "border", "closed": false, "points": [[-50,100],[50,100]] },
        { "id": "f-fold", "type": "fold", "closed": false, "points": [[-20,50],[20,60]], "pair": "s-fold", "fold": {"bulge": "in"} }
      ]},
      "side": { "strokes": [
        { "id": "s-sil", "type": "silhouette", "closed": true, "points": [[-30,0],[30,0],[30,100],[-30,100]] },
        { "id": "s-fold", "type": "fold", "closed": false, "points": [[-10,50],[10,60]], "pair": "f-fold" },
        { "id": "s-seam", "type": "seam", "closed": false, "points": [[0,0],[0,100]] }
      ]}
    }
  })");
}

Json& strokeOf(Json& project, const char* view, int index) { return project["views"][view]["strokes"][index]; }

struct Case {
  const char* name;
  std::function<void(Json&)> mutate;
  const char* code;
  const char* stroke;  // "" when the error names a JSON path only
  const char* path;    // expected JSON path prefix, or ""
};

const std::vector<Case>& cases() {
  static const std::vector<Case> list{
      {"wrong format", [](Json& j) { j["format"] = "sketchbook"; }, "wrong-format", "", "/format"},
      {"missing format", [](Json& j) { j.erase("format"); }, "wrong-format", "", "/format"},
      {"newer version", [](Json& j) { j["version"] = 2; }, "unsupported-version", "", "/version"},
      {"version as text", [](Json& j) { j["version"] = "1"; }, "wrong-type", "", "/version"},
      {"missing views", [](Json& j) { j.erase("views"); }, "missing-field", "", "/views"},
      {"views not an object", [](Json& j) { j["views"] = Json::array(); }, "wrong-type", "", "/views"},
      {"inches", [](Json& j) { j["units"] = "in"; }, "unsupported-units", "", "/units"},
      {"negative edge length", [](Json& j) { j["settings"]["target_edge_mm"] = -3; }, "bad-value", "", "/settings/target_edge_mm"},
      {"fractional iterations", [](Json& j) { j["settings"]["max_iterations"] = 2.5; }, "bad-value", "", "/settings/max_iterations"},
      {"fold angle 180", [](Json& j) { j["material"]["fold_angle_deg"] = 180; }, "bad-value", "", "/material/fold_angle_deg"},
      {"thickness as text", [](Json& j) { j["material"]["thickness_mm"] = "thin"; }, "wrong-type", "", "/material/thickness_mm"},
      {"one point", [](Json& j) { strokeOf(j, "front", 1)["points"] = Json::parse("[[0,100]]"); }, "too-few-points", "f-top", "/views/front/strokes/1/points"},
      {"coordinate text", [](Json& j) { strokeOf(j, "front", 1)["points"][1][0] = "50"; }, "wrong-type", "f-top", "/views/front/strokes/1/points/1"},
      {"coordinate null", [](Json& j) { strokeOf(j, "side", 2)["points"][0][1] = nullptr; }, "wrong-type", "s-seam", "/views/side/strokes/2/points/0"},
      {"three coordinates", [](Json& j) { strokeOf(j, "side", 2)["points"][0] = Json::parse("[0,0,0]"); }, "wrong-type", "s-seam", "/views/side/strokes/2/points/0"},
      {"infinite coordinate", [](Json& j) { strokeOf(j, "front", 0)["points"][2][0] = "__OVERFLOW__"; }, "non-finite-coordinate", "f-sil", "/views/front/strokes/0/points/2"},
      {"coordinate 1e7 mm", [](Json& j) { strokeOf(j, "front", 0)["points"][2][0] = 1e7; }, "coordinate-out-of-range", "f-sil", "/views/front/strokes/0/points/2"},
      {"duplicate id", [](Json& j) { strokeOf(j, "side", 2)["id"] = "f-top"; }, "duplicate-id", "f-top", "/views/side/strokes/2"},
      {"missing id", [](Json& j) { strokeOf(j, "side", 2).erase("id"); }, "missing-field", "", "/views/side/strokes/2/id"},
      {"unknown type", [](Json& j) { strokeOf(j, "side", 2)["type"] = "stitch"; }, "bad-value", "s-seam", "/views/side/strokes/2/type"},
      {"closed as text", [](Json& j) { strokeOf(j, "side", 2)["closed"] = "yes"; }, "wrong-type", "s-seam", "/views/side/strokes/2/closed"},
      {"bad bulge", [](Json& j) { strokeOf(j, "front", 2)["fold"]["bulge"] = "up"; }, "bad-value", "f-fold", "/views/front/strokes/2/fold/bulge"},
      {"silhouette not closed", [](Json& j) { strokeOf(j, "front", 0)["closed"] = false; }, "silhouette-not-closed", "f-sil", "/views/front/strokes/0"},
      {"silhouette crosses itself", [](Json& j) { strokeOf(j, "front", 0)["points"] = Json::parse("[[-50,0],[50,100],[50,0],[-50,100]]"); }, "silhouette-self-intersecting", "f-sil", "/views/front/strokes/0"},
      {"silhouette zero area", [](Json& j) { strokeOf(j, "front", 0)["points"] = Json::parse("[[-50,0],[0,50],[50,100]]"); }, "silhouette-zero-area", "f-sil", "/views/front/strokes/0"},
      {"one silhouetted view", [](Json& j) { j["views"]["side"]["strokes"].erase(0); j["views"]["side"]["strokes"][0].erase("pair"); j["views"]["front"]["strokes"][2].erase("pair"); }, "too-few-silhouette-views", "", ""},
      {"views disagree", [](Json& j) { strokeOf(j, "side", 0)["points"] = Json::parse("[[-30,0],[30,0],[30,80],[-30,80]]"); }, "views-disagree", "", ""},
      {"pair names nothing", [](Json& j) { strokeOf(j, "front", 2)["pair"] = "s-ghost"; }, "pair-unknown", "f-fold", "/views/front/strokes/2/pair"},
      {"pair in same view", [](Json& j) { strokeOf(j, "front", 2)["pair"] = "f-top"; }, "pair-same-view", "f-fold", "/views/front/strokes/2/pair"},
      {"pair of another type", [](Json& j) { strokeOf(j, "front", 2)["pair"] = "s-seam"; }, "pair-type-mismatch", "f-fold", "/views/front/strokes/2/pair"},
      {"pair not symmetric", [](Json& j) { strokeOf(j, "side", 1).erase("pair"); }, "pair-not-symmetric", "f-fold", "/views/front/strokes/2/pair"},
      {"silhouette paired", [](Json& j) { strokeOf(j, "front", 0)["pair"] = "s-sil"; }, "pair-on-silhouette", "f-sil", "/views/front/strokes/0/pair"},
      {"feature outside", [](Json& j) { strokeOf(j, "side", 2)["points"] = Json::parse("[[100,0],[100,100]]"); }, "feature-outside-silhouette", "s-seam", "/views/side/strokes/2"},
      {"view not an object", [](Json& j) { j["views"]["top"] = 3; }, "wrong-type", "", "/views/top"},
      {"strokes not a list", [](Json& j) { j["views"]["side"]["strokes"] = Json::object(); }, "wrong-type", "", "/views/side/strokes"},
      {"background without image", [](Json& j) { j["views"]["front"]["background"] = Json::parse(R"({"mm_per_px": 0.5})"); }, "missing-field", "", "/views/front/background/image"},
      {"background opacity 2", [](Json& j) { j["views"]["front"]["background"] = Json::parse(R"({"image": "a.png", "opacity": 2})"); }, "bad-value", "", "/views/front/background/opacity"},
  };
  return list;
}

bool sameSketch(const Sketch& a, const Sketch& b) {
  if (a.name != b.name || a.material.thickness_mm != b.material.thickness_mm ||
      a.material.fold_angle_deg != b.material.fold_angle_deg || a.settings.target_edge_mm != b.settings.target_edge_mm ||
      a.settings.max_iterations != b.settings.max_iterations ||
      a.settings.developable_threshold_deg_per_m2 != b.settings.developable_threshold_deg_per_m2)
    return false;
  for (View v : kAllViews) {
    const ViewSketch &x = a.view(v), &y = b.view(v);
    if (x.present != y.present || x.strokes.size() != y.strokes.size() || x.background.has_value() != y.background.has_value())
      return false;
    if (x.background && (x.background->image != y.background->image || x.background->origin_mm != y.background->origin_mm ||
                         x.background->mm_per_px != y.background->mm_per_px || x.background->opacity != y.background->opacity))
      return false;
    for (size_t i = 0; i < x.strokes.size(); ++i) {
      const Stroke &s = x.strokes[i], &t = y.strokes[i];
      if (s.id != t.id || s.type != t.type || s.closed != t.closed || s.points != t.points || s.pair != t.pair || s.bulge != t.bulge)
        return false;
    }
  }
  return true;
}

}  // namespace

class TestProjectFile : public QObject {
  Q_OBJECT
 private slots:
  void baseProjectIsValid() {
    const io::LoadResult r = io::parseProject(baseProject().dump());
    QVERIFY2(r.project.has_value(), r.diag.errors.empty() ? "" : r.diag.errors[0].message.c_str());
    QCOMPARE(r.diag.warnings.size(), size_t(0));
    const Sketch& s = r.project->sketch;
    QCOMPARE(s.material.thickness_mm, 1.4);  // defaults of docs/format.md
    QCOMPARE(s.settings.target_edge_mm, 6.0);
    QCOMPARE(s.settings.max_iterations, 10);
    QCOMPARE(s.view(View::Front).strokes[2].bulge, Bulge::In);
    QCOMPARE(s.view(View::Side).strokes[1].bulge, Bulge::Out);
    QVERIFY(!s.view(View::Top).present);
  }

  void everyValidationNamesItsFault_data() {
    QTest::addColumn<int>("index");
    for (size_t i = 0; i < cases().size(); ++i) QTest::newRow(cases()[i].name) << static_cast<int>(i);
  }
  void everyValidationNamesItsFault() {
    QFETCH(int, index);
    const Case& c = cases()[static_cast<size_t>(index)];
    Json j = baseProject();
    c.mutate(j);
    // JSON has no infinity: a number too large for a double stands for it.
    std::string text = j.dump();
    if (auto at = text.find("\"__OVERFLOW__\""); at != std::string::npos) text.replace(at, 14, "1e999");
    const io::LoadResult r = io::parseProject(text);
    QVERIFY2(!r.project.has_value(), "a faulty file was accepted");
    QVERIFY(!r.diag.errors.empty());
    bool found = false;
    for (const Diagnostic& e : r.diag.errors) {
      if (codeName(e.code) != std::string(c.code)) continue;
      found = true;
      QCOMPARE(e.stroke, std::string(c.stroke));
      QVERIFY2(e.path.rfind(c.path, 0) == 0, qPrintable(QString::fromStdString(e.path)));
      QVERIFY(!e.message.empty());
    }
    QVERIFY2(found, qPrintable(QString("expected %1, got %2: %3").arg(c.code, codeName(r.diag.errors[0].code), r.diag.errors[0].message.c_str())));
  }

  void notJson() {
    for (const char* text : {"", "{", "not json at all", "{\"format\": \"sketchfold\",}", "[1, 2]", "NaN"}) {
      const io::LoadResult r = io::parseProject(text);
      QVERIFY(!r.project);
      QCOMPARE(std::string(codeName(r.diag.errors.at(0).code)), std::string("not-json"));
    }
  }

  void featureOvershootingTheOutlineIsFine() {
    Json j = baseProject();
    strokeOf(j, "front", 1)["points"] = Json::parse("[[-70,90],[70,95]]");  // across the outline
    strokeOf(j, "side", 2)["points"] = Json::parse("[[30,0],[30,100]]");    // exactly on the outline's edge
    const io::LoadResult r = io::parseProject(j.dump());
    QVERIFY2(r.project.has_value(), r.diag.errors.empty() ? "" : r.diag.errors[0].message.c_str());
  }

  void unknownFieldsSurviveARoundTrip() {
    Json j = baseProject();
    j["author"] = "a designer";
    j["settings"] = {{"target_edge_mm", 4}, {"future_knob", {1, 2}}};
    j["views"]["front"]["grid"] = true;
    j["views"]["back"] = {{"strokes", Json::array()}};
    strokeOf(j, "front", 1)["color"] = "#ffcc00";
    strokeOf(j, "front", 2)["fold"]["depth_mm"] = 4;
    j["views"]["front"]["background"] = {{"image", "a.png"}, {"mm_per_px", 0.25}, {"tint", "sepia"}};
    const io::LoadResult r = io::parseProject(j.dump());
    QVERIFY(r.project.has_value());
    QCOMPARE(r.diag.warnings.size(), size_t(7));
    const Json saved = Json::parse(io::serializeProject(*r.project));
    QCOMPARE(saved["author"], Json("a designer"));
    QCOMPARE(saved["settings"]["future_knob"], Json({1, 2}));
    QCOMPARE(saved["settings"]["target_edge_mm"], Json(4.0));
    QCOMPARE(saved["views"]["front"]["grid"], Json(true));
    QCOMPARE(saved["views"]["back"], Json({{"strokes", Json::array()}}));
    QCOMPARE(saved["views"]["front"]["strokes"][1]["color"], Json("#ffcc00"));
    QCOMPARE(saved["views"]["front"]["strokes"][2]["fold"]["depth_mm"], Json(4));
    QCOMPARE(saved["views"]["front"]["strokes"][2]["fold"]["bulge"], Json("in"));
    QCOMPARE(saved["views"]["front"]["background"]["tint"], Json("sepia"));
  }

  void examplesRoundTrip_data() {
    QTest::addColumn<QString>("name");
    for (const auto& n : exampleNames()) QTest::newRow(n.c_str()) << QString::fromStdString(n);
  }
  void examplesRoundTrip() {
    QFETCH(QString, name);
    const io::LoadResult a = io::readProject(examplePath(name.toStdString()));
    QVERIFY(a.project.has_value());
    const std::string text = io::serializeProject(*a.project);
    const io::LoadResult b = io::parseProject(text);
    QVERIFY(b.project.has_value());
    QVERIFY(sameSketch(a.project->sketch, b.project->sketch));
    QCOMPARE(io::serializeProject(*b.project), text);  // saving is stable
    // Saving changes nothing of what the example file says.
    std::ifstream in(examplePath(name.toStdString()));
    const Json original = Json::parse(in);
    const Json saved = Json::parse(text);
    QVERIFY(saved["views"] == original["views"]);  // numbers compare by value (40 == 40.0)
  }

  void saveIsAtomicAndReadable() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("p.sfold").toStdString();
    const io::LoadResult a = io::parseProject(baseProject().dump());
    Diagnostics diag;
    QVERIFY(io::writeProject(*a.project, path, diag));
    QVERIFY(diag.ok());
    QVERIFY(!QFile::exists(QString::fromStdString(path + ".saving")));
    const io::LoadResult b = io::readProject(path);
    QVERIFY(b.project.has_value());
    QVERIFY(sameSketch(a.project->sketch, b.project->sketch));
    const std::string nowhere = dir.filePath("no/such/folder/p.sfold").toStdString();
    QVERIFY(!io::writeProject(*a.project, nowhere, diag));
    QCOMPARE(diag.errors.size(), size_t(1));
    QCOMPARE(diag.errors[0].code, Code::Io);
    QVERIFY2(diag.errors[0].message.find(nowhere) != std::string::npos, diag.errors[0].message.c_str());
    // A target that cannot be replaced (a folder of that name): the temporary file is written
    // and then removed, and the folder stays.
    const QString folder = dir.filePath("taken.sfold");
    QVERIFY(QDir().mkdir(folder));
    QVERIFY(!io::writeProject(*a.project, folder.toStdString(), diag));
    QCOMPARE(diag.errors.size(), size_t(2));
    QVERIFY2(diag.errors[1].message.find(folder.toStdString()) != std::string::npos, diag.errors[1].message.c_str());
    QVERIFY(!QFile::exists(folder + ".saving"));
    QVERIFY(QFileInfo(folder).isDir());
  }

  void missingFileIsAnError() {
    const io::LoadResult r = io::readProject("/nonexistent/x.sfold");
    QVERIFY(!r.project);
    QCOMPARE(std::string(codeName(r.diag.errors.at(0).code)), std::string("io-error"));
  }
};

QTEST_APPLESS_MAIN(TestProjectFile)
#include "test_project_file.moc"

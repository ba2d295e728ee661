// The cutting outputs of a run, read back by readers sketchfold did not write: patterns.dxf by
// ezdxf (one closed cut line per piece on layer 1, its sew line on 14, its notches on 4, the
// grainline on 7, fold lines on 8, the four label texts), cutting.svg by an XML parser, the tiled
// PDFs by pdfinfo (A4 and letter pages, empty tiles left out) and, printed by pdftoppm, each
// page's test square 50 mm wide within 0.5 %.
#include "support/examples.h"

#include <QDir>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest/QtTest>

#include <nlohmann/json.hpp>

#include <fstream>

using namespace sf;
using Json = nlohmann::json;

namespace {

QString run(const QString& program, const QStringList& args, int* exit_code = nullptr) {
  QProcess p;
  p.start(program, args);
  p.waitForFinished(300000);
  if (exit_code) *exit_code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  return QString::fromUtf8(p.readAllStandardOutput());
}

// "Pages:" and "Page size:" of pdfinfo.
std::pair<int, QString> pdfPages(const QString& pdf) {
  const QString info = run("pdfinfo", {pdf});
  const auto pages = QRegularExpression(R"(Pages:\s+(\d+))").match(info);
  const auto size = QRegularExpression(R"(Page size:\s+([^\n]+))").match(info);
  return {pages.hasMatch() ? pages.captured(1).toInt() : -1, size.hasMatch() ? size.captured(1).trimmed() : QString()};
}

}  // namespace

class TestCuttingOutputs : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    // The boot with its pieces named, a size and a material, its sole lasted.
    std::ifstream in(test::examplePath("boot"));
    Json project = Json::parse(in);
    project["size"] = "EU 39";
    project["material"]["name"] = "calf 1.4 mm";
    project["pieces"] = Json::array({{{"name", "vamp"}, {"view", "side"}, {"point", {-100, 30}}, {"quantity", 2}},
                                     {{"name", "quarter"}, {"view", "side"}, {"point", {70, 40}}}});
    for (auto& s : project["views"]["side"]["strokes"])
      if (s["id"] == "s-sole") s["edge"] = "lasting";
    for (auto& [name, view] : project["views"].items()) view.erase("background");
    const QString file = dir_.filePath("boot.sfold");
    std::ofstream(file.toStdString()) << project.dump(1);
    int code = -1;
    run(SKETCHFOLD_CLI, {"run", file, "-o", dir_.filePath("out"), "--quiet"}, &code);
    QCOMPARE(code, 0);
    std::ifstream report(dir_.filePath("out/report.json").toStdString());
    report_ = Json::parse(report);
  }

  void dxfReadsBackWithEzdxf() {
    int code = -1;
    // Debian's own python3, where python3-ezdxf is installed (a python3 earlier on PATH may not see it).
    const QString text = run("/usr/bin/python3", {QString(SKETCHFOLD_TEST_SOURCE) + "/io/read_cutting_outputs.py", dir_.filePath("out")}, &code);
    QVERIFY2(code == 0, "python3-ezdxf could not read patterns.dxf (is python3-ezdxf installed?)");
    outputs_ = Json::parse(text.toStdString());
    const Json& blocks = outputs_["blocks"];
    QCOMPARE(blocks.size(), report_["patterns"].size());
    QCOMPARE(outputs_["inserts"].size(), blocks.size());
    for (const char* layer : {"1", "4", "7", "8", "14"}) QVERIFY2(outputs_["layers"].dump().find(std::string("\"") + layer + "\"") != std::string::npos, layer);
    std::map<std::string, Json> pattern_of;
    for (const Json& p : report_["patterns"]) pattern_of[p["name"].get<std::string>()] = p;
    for (const auto& [name, b] : blocks.items()) {
      QCOMPARE(b["closed_cut"].get<int>(), 1);  // the cut line: one closed POLYLINE
      QVERIFY(b["cut_vertices"].get<int>() >= 3);
      QCOMPARE(b["sew"].get<int>(), 1);
      QCOMPARE(b["grain"].get<int>(), 1);
      const auto& texts = b["texts"];
      QCOMPARE(texts.size(), size_t{4});
      const std::string piece = texts[0].get<std::string>().substr(std::string("Piece Name: ").size());
      QVERIFY2(pattern_of.count(piece), piece.c_str());
      QCOMPARE(b["notches"].get<size_t>(), pattern_of[piece]["notches"].get<size_t>());
      QVERIFY(b["notches"].get<int>() >= 8);  // both seams' ends and every 50 mm
      QCOMPARE(texts[1].get<std::string>(), std::string("Size: EU 39"));
      QCOMPARE(texts[2].get<std::string>(), "Quantity: " + std::to_string(pattern_of[piece]["quantity"].get<int>()));
      QCOMPARE(texts[3].get<std::string>(), std::string("Material: calf 1.4 mm"));
    }
    QVERIFY(pattern_of.count("vamp") && pattern_of.count("quarter"));
    QCOMPARE(pattern_of["vamp"]["quantity"].get<int>(), 2);
    int folds = 0;
    for (const auto& [name, b] : blocks.items()) folds += b["folds"].get<int>();
    QVERIFY(folds >= 1);  // the boot's fold
  }

  void svgParsesAsXml() {
    if (outputs_.is_null()) QSKIP("needs dxfReadsBackWithEzdxf's read");
    const Json& svg = outputs_["svg"];
    QVERIFY(svg["width"].get<std::string>().find("mm") != std::string::npos);
    const Json& classes = svg["classes"];
    QCOMPARE(classes["cut"].get<int>(), static_cast<int>(report_["patterns"].size()));
    QVERIFY(classes["notch"].get<int>() >= 16);
    QVERIFY(classes["sew"].get<int>() >= 2);
    QVERIFY(classes["grain"].get<int>() == static_cast<int>(report_["patterns"].size()));
    QVERIFY(classes.contains("scalebar"));
    QVERIFY(svg["texts"].dump().find("Cut 2") != std::string::npos);
  }

  void tiledPdfsAreA4AndLetterAt100Percent() {
    for (const auto& [file, size] : {std::pair{"cutting-a4.pdf", "595 x 842 pts (A4)"}, std::pair{"cutting-letter.pdf", "612 x 792 pts (letter)"}}) {
      const auto [pages, page_size] = pdfPages(dir_.filePath(QString("out/") + file));
      QVERIFY2(pages >= 2, file);
      QCOMPARE(page_size, QString(size));
      // Empty tiles are left out: fewer pages than the grid over the sheet has tiles.
      const double cw = (std::string(file) == "cutting-a4.pdf" ? 210.0 : 215.9) - 20 - 10;
      const double ch = (std::string(file) == "cutting-a4.pdf" ? 297.0 : 279.4) - 20 - 62 - 10;
      const double w = report_["cutting_sheet_mm"][0].get<double>(), h = report_["cutting_sheet_mm"][1].get<double>();
      const int grid = static_cast<int>(std::ceil((w - 10) / cw) * std::ceil((h - 10) / ch));
      qInfo("%s: %d pages of a %d-tile grid", file, pages, grid);
      QVERIFY(pages < grid);
    }
    // Every A4 page's test square, printed at 254 dpi (10 px per mm): 500 px within 0.5 %.
    const int pages = pdfPages(dir_.filePath("out/cutting-a4.pdf")).first;
    for (int page = 1; page <= pages; ++page) {
      const QString prefix = dir_.filePath(QString("tile-%1").arg(page));
      int code = -1;
      run("pdftoppm", {"-r", "254", "-gray", "-png", "-singlefile", "-f", QString::number(page), "-l", QString::number(page),
                       dir_.filePath("out/cutting-a4.pdf"), prefix}, &code);
      QCOMPARE(code, 0);
      const QImage image(prefix + ".png");
      QVERIFY(!image.isNull());
      // The square's middle row and column: it sits 10 mm in from the left and bottom edges.
      const int row = image.height() - 1 - 350, column = 350;
      // Dark pixels from the left edge along the row, or up from the bottom edge along the column,
      // until a gap of 2 mm: the square's extent.
      auto runLength = [&](bool horizontal) {
        int first = -1, last = -1;
        const int n = horizontal ? image.width() : image.height();
        for (int k = 0; k < n; ++k) {
          const bool dark = qGray(horizontal ? image.pixel(k, row) : image.pixel(column, image.height() - 1 - k)) < 128;
          if (dark && first < 0) first = k;
          if (dark) last = k;
          if (!dark && first >= 0 && k - last > 20) break;  // past the square
        }
        return last - first + 1;
      };
      const double width_mm = runLength(true) / 10.0, height_mm = runLength(false) / 10.0;
      QVERIFY2(std::abs(width_mm - 50) <= 0.25 && std::abs(height_mm - 50) <= 0.25,
               qPrintable(QString("page %1: the test square prints %2 x %3 mm").arg(page).arg(width_mm).arg(height_mm)));
    }
  }

 private:
  QTemporaryDir dir_;
  Json report_, outputs_;
};

QTEST_GUILESS_MAIN(TestCuttingOutputs)
#include "test_cutting_outputs.moc"

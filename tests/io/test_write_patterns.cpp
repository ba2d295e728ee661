// The pattern files read back: the SVG's and the DXF's outlines are the patterns' (lengths to
// 1e-3 mm), both at 1:1 with a 100 mm scale bar; the PDF page is the sheet's size, and its
// scale bar, printed (rasterized by poppler's pdftoppm), is 100 mm long.
#include "io/pattern_sheet.h"
#include "app/render/write_pdf.h"
#include "io/write_patterns.h"
#include "io/write_vtp.h"
#include "support/examples.h"

#include <QGuiApplication>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QtTest/QtTest>

#include <fstream>
#include <map>

using namespace sf;

namespace {

using Outline = std::vector<Eigen::Vector2d>;

double perimeter(const Outline& o) {
  double l = 0;
  for (size_t i = 0; i < o.size(); ++i) l += (o[(i + 1) % o.size()] - o[i]).norm();
  return l;
}

std::string readAll(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Outlines per piece from the SVG's <path class="cut" data-piece=... d="M x y L x y ... Z">.
std::map<std::string, Outline> svgOutlines(const std::string& svg) {
  std::map<std::string, Outline> out;
  const QRegularExpression path(R"re(<path class="cut" data-piece="([^"]+)" d="([^"]+)")re");
  for (auto it = path.globalMatch(QString::fromStdString(svg)); it.hasNext();) {
    const auto m = it.next();
    Outline o;
    const QStringList tokens = m.captured(2).split(' ', Qt::SkipEmptyParts);
    for (int i = 0; i + 1 < tokens.size(); i += 2) {
      QString x = tokens[i];
      if (x == "Z") break;
      if (x.startsWith('M') || x.startsWith('L')) x = x.mid(1);
      o.push_back({x.toDouble(), tokens[i + 1].toDouble()});
    }
    out[m.captured(1).toStdString()] = o;
  }
  return out;
}

// The polylines on `layer` per block from an R12 DXF (the last one per block).
std::map<std::string, Outline> dxfOutlines(const std::string& dxf, const std::string& layer) {
  std::map<std::string, Outline> out;
  std::istringstream in(dxf);
  std::vector<std::pair<int, std::string>> pairs;
  for (std::string code, value; std::getline(in, code) && std::getline(in, value);) pairs.push_back({std::stoi(code), value});
  std::string block;
  bool in_boundary = false;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const auto& [code, value] = pairs[i];
    if (code == 0 && value == "BLOCK") block.clear();
    if (code == 2 && block.empty() && i >= 2 && pairs[i - 2].second == "BLOCK") block = value;  // 0 BLOCK, 8 layer, 2 name
    if (code == 0 && value == "POLYLINE") {
      in_boundary = i + 1 < pairs.size() && pairs[i + 1].second == layer;
      if (in_boundary) out[block].clear();
    }
    if (code == 0 && value == "SEQEND") in_boundary = false;
    if (code == 0 && value == "VERTEX" && in_boundary) {
      Eigen::Vector2d p;
      for (size_t j = i + 1; j < pairs.size() && pairs[j].first != 0; ++j) {
        if (pairs[j].first == 10) p.x() = std::stod(pairs[j].second);
        if (pairs[j].first == 20) p.y() = std::stod(pairs[j].second);
      }
      out[block].push_back(p);
    }
  }
  return out;
}

}  // namespace

class TestWritePatterns : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    const PipelineResult& r = test::exampleResult("boot");
    QVERIFY(r.ok);
    QVERIFY(dir_.isValid());
    sheet_ = io::buildPatternSheet(r.unfolding, r.developability.defect_deg_per_m2, 5);
    Diagnostics diag;
    QVERIFY(io::writePatternsSvg(sheet_, dir_.filePath("p.svg").toStdString(), diag));
    QVERIFY(io::writePatternsDxf(r.cutting, dir_.filePath("p.dxf").toStdString(), diag));
    QVERIFY(render::writePatternsPdf(sheet_, dir_.filePath("p.pdf").toStdString(), diag));
    QVERIFY(diag.errors.empty() && diag.warnings.empty());
  }

  void outlinesReadBackAlike() {
    const PipelineResult& r = test::exampleResult("boot");
    const UnfoldResult& u = r.unfolding;
    const auto svg = svgOutlines(readAll(dir_.filePath("p.svg")));
    const std::string dxf_text = readAll(dir_.filePath("p.dxf"));
    const auto cut = dxfOutlines(dxf_text, "1"), sew = dxfOutlines(dxf_text, "14");
    QCOMPARE(svg.size(), u.patterns.size());
    QCOMPARE(r.cutting.pieces.size(), u.patterns.size());
    QCOMPARE(cut.size(), u.patterns.size());
    QCOMPARE(sew.size(), u.patterns.size());
    for (size_t i = 0; i < r.cutting.pieces.size(); ++i) {
      const CuttingPiece& piece = r.cutting.pieces[i];
      const Pattern& p = u.patterns[static_cast<size_t>(piece.pattern)];
      Outline truth;
      for (int v : p.panel.boundary_loops.at(0)) truth.push_back(p.uv.row(v).transpose());
      const Outline& s = svg.at(p.name);
      QCOMPARE(s.size(), truth.size());
      QVERIFY2(std::abs(perimeter(s) - perimeter(truth)) < 1e-3, qPrintable(QString("svg %1 vs %2").arg(perimeter(s)).arg(perimeter(truth))));
      // The DXF's sew line is the pattern's outline, moved onto the cutting sheet; its cut line is
      // the piece's, point for point, up to 1e-4 mm of rounding.
      const std::string block = std::to_string(i) + "_" + QString::fromStdString(piece.name).replace(' ', '_').toStdString();
      const Outline& d = sew.at("PIECE_" + block);
      QCOMPARE(d.size(), truth.size());
      QVERIFY2(std::abs(perimeter(d) - perimeter(truth)) < 1e-3, qPrintable(QString("dxf %1 vs %2").arg(perimeter(d)).arg(perimeter(truth))));
      for (size_t k = 0; k < d.size(); ++k) QVERIFY((d[k] - piece.sew_line[k]).norm() < 1e-3);
      const Outline& c = cut.at("PIECE_" + block);
      QCOMPARE(c.size(), piece.cut_line.size());
      for (size_t k = 0; k < c.size(); ++k) QVERIFY((c[k] - piece.cut_line[k]).norm() < 1e-3);
    }
  }

  void svgIsOneToOne() {
    const std::string svg = readAll(dir_.filePath("p.svg"));
    const QRegularExpression size(R"svg(width="([0-9.]+)mm" height="([0-9.]+)mm" viewBox="0 0 ([0-9.]+) ([0-9.]+)")svg");
    const auto m = size.match(QString::fromStdString(svg));
    QVERIFY(m.hasMatch());
    QCOMPARE(m.captured(1).toDouble(), m.captured(3).toDouble());  // one user unit is one millimetre
    QCOMPARE(m.captured(2).toDouble(), m.captured(4).toDouble());
    QVERIFY(std::abs(m.captured(1).toDouble() - sheet_.width_mm) < 1e-3);
    // The scale bar: the first scalebar path is 100 mm long.
    const QRegularExpression bar(R"svg(<path class="scalebar" d="M([0-9.]+) ([0-9.]+) L([0-9.]+) ([0-9.]+)")svg");
    const auto b = bar.match(QString::fromStdString(svg));
    QVERIFY(b.hasMatch());
    QVERIFY(std::abs(b.captured(3).toDouble() - b.captured(1).toDouble() - 100.0) < 1e-6);
    QCOMPARE(b.captured(2), b.captured(4));
  }

  void pdfScaleBarPrintsAt100mm() {
    // Rasterized at 254 dpi (10 px per mm), as a printer would. The bar's major ticks (k = 0, 5,
    // 10; 4 mm tall) are the only marks 3 mm above the bar: their centres must be 50 mm apart.
    constexpr double kPxPerMm = 10;
    const QString prefix = dir_.filePath("raster");
    QProcess pdftoppm;
    pdftoppm.start("pdftoppm", {"-r", "254", "-gray", "-png", "-singlefile", dir_.filePath("p.pdf"), prefix});
    QVERIFY2(pdftoppm.waitForFinished(60000) && pdftoppm.exitCode() == 0, "pdftoppm (poppler-utils) failed or is missing");
    const QImage page(prefix + ".png");
    QVERIFY(!page.isNull());
    QVERIFY(std::abs(page.width() / kPxPerMm - sheet_.width_mm) < 0.5);
    // The bar lies 12 mm above the sheet's bottom edge (y up on the sheet, down in the image),
    // from x = 20 mm; its ticks rise from it.
    const int row = static_cast<int>(std::lround((sheet_.height_mm - 12 - 3) * kPxPerMm));
    std::vector<double> centres;
    int run_start = -1;
    for (int x = 0; x <= static_cast<int>(140 * kPxPerMm); ++x) {
      const bool dark = x < page.width() && qGray(page.pixel(x, row)) < 128;
      if (dark && run_start < 0) run_start = x;
      if (!dark && run_start >= 0) {
        centres.push_back(0.5 * (run_start + x - 1) / kPxPerMm);
        run_start = -1;
      }
    }
    QCOMPARE(centres.size(), size_t(3));
    qInfo("PDF scale bar, printed: major ticks at %.2f, %.2f, %.2f mm", centres[0], centres[1], centres[2]);
    QVERIFY2(std::abs(centres[0] - 20) < 0.2, qPrintable(QString::number(centres[0])));
    QVERIFY2(std::abs(centres[2] - centres[0] - 100) < 0.2, qPrintable(QString::number(centres[2] - centres[0])));
    QVERIFY2(std::abs(centres[1] - centres[0] - 50) < 0.2, qPrintable(QString::number(centres[1] - centres[0])));
  }

  void pdfPageIsTheSheet() {
    const std::string pdf = readAll(dir_.filePath("p.pdf"));
    QVERIFY(pdf.rfind("%PDF-", 0) == 0);
    const QRegularExpression box(R"(/MediaBox \[0 0 ([0-9.]+) ([0-9.]+)\])");
    const auto m = box.match(QString::fromLatin1(pdf.data(), static_cast<int>(pdf.size())));
    QVERIFY(m.hasMatch());
    // Points (1/72 inch); Qt rounds the page to whole points, 0.35 mm at most.
    QVERIFY2(std::abs(m.captured(1).toDouble() / 72 * 25.4 - sheet_.width_mm) < 0.36, qPrintable(m.captured(1)));
    QVERIFY2(std::abs(m.captured(2).toDouble() / 72 * 25.4 - sheet_.height_mm) < 0.36, qPrintable(m.captured(2)));
  }

  void aFailedWriteLeavesNoTemporaryFile() {
    // Targets that cannot be replaced (a folder of that name): every writer refuses with a
    // Code::Io error naming the target, and nothing is left beside it.
    const PipelineResult& r = test::exampleResult("boot");
    for (const char* name : {"taken.vtp", "taken.svg", "taken.pdf"}) {
      const QString target = dir_.filePath(name);
      QVERIFY(QDir().mkdir(target));
      Diagnostics diag;
      const std::string path = target.toStdString();
      const bool written = QString(name).endsWith(".vtp") ? io::writeVtp(r.model, r.sketch, r.developability.defect_deg_per_m2, path, diag)
                           : QString(name).endsWith(".svg") ? io::writePatternsSvg(sheet_, path, diag)
                                                            : render::writePatternsPdf(sheet_, path, diag);
      QVERIFY2(!written, name);
      QCOMPARE(diag.errors.size(), size_t(1));
      QCOMPARE(diag.errors[0].code, Code::Io);
      QVERIFY2(diag.errors[0].message.find(path) != std::string::npos, diag.errors[0].message.c_str());
      QVERIFY2(QDir(dir_.path()).entryList({QString(name) + "*"}, QDir::Files | QDir::Hidden).isEmpty(), name);
      QVERIFY(QFileInfo(target).isDir());
    }
  }

 private:
  QTemporaryDir dir_;
  io::PatternSheet sheet_;
};

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");  // the PDF writer needs a QGuiApplication, not a screen
  QGuiApplication app(argc, argv);
  TestWritePatterns t;
  return QTest::qExec(&t, argc, argv);
}
#include "test_write_patterns.moc"

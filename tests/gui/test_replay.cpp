// GUI tests under xvfb-run: the boot and the doctor bag drawn from scratch through real input
// events, and the single editing actions (undo/redo, snapping and pairing, eraser,
// background art, cancel, suggested seams).
//
// Over 450 lines: two whole drawings replayed through real input events and one case per
// editing action, sharing the event helpers and one application window.
#include "app/gui/opengl_format.h"
#include "app/gui/pattern_view.h"
#include "app/gui/sketch_commands.h"
#include "gui/replay_player.h"
#include "sketch/outline.h"
#include "support/examples.h"
#include "support/time_scale.h"

#include <QApplication>
#include <QMenu>
#include <QProcess>
#include <QtTest/QtTest>

#include <cmath>
#include <fstream>
#include <set>

using namespace sf;

namespace {

// The larger of the two one-sided distances between polylines (mm), sampled at their points.
double hausdorff(const Stroke& a, const Stroke& b) {
  double d = 0;
  for (const auto& p : a.points) d = std::max(d, distanceToPolyline(b.points, b.closed, p));
  for (const auto& p : b.points) d = std::max(d, distanceToPolyline(a.points, a.closed, p));
  return d;
}

nlohmann::json cliReport(const QString& project, const QString& out) {
  QProcess p;
  p.start(SKETCHFOLD_CLI, {"run", project, "-o", out, "--quiet"});
  p.waitForFinished(test::waitMs(300000));
  std::ifstream in((out + "/report.json").toStdString());
  return nlohmann::json::parse(in);
}

// Opens the window's Run menu with Alt+R and picks the entry with mnemonic `key`; false if the
// menu did not open.
bool runMenu(QWidget* window, Qt::Key key) {
  QTest::keyClick(window, Qt::Key_R, Qt::AltModifier);
  if (!QTest::qWaitFor([] { return qobject_cast<QMenu*>(QApplication::activePopupWidget()) != nullptr; })) return false;
  QTest::keyClick(QApplication::activePopupWidget(), key);
  return true;
}

}  // namespace

class TestReplay : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    window_ = std::make_unique<gui::MainWindow>();
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    // Xvfb has no window manager to activate the window; shortcuts need an active window.
    QApplication::setActiveWindow(window_.get());
    QVERIFY(dir_.isValid());
  }
  void cleanup() {
    window_->document()->undoStack()->setClean();  // no prompt
    window_.reset();
  }

  void replayExamples_data() {
    QTest::addColumn<QString>("name");
    QTest::newRow("boot") << "boot";
    QTest::newRow("doctor-bag") << "doctor-bag";
    QTest::newRow("tote") << "tote";
  }
  void replayExamples() {
    QFETCH(QString, name);
    test::ReplayPlayer player(window_.get(), dir_.path());
    QString error;
    QVERIFY2(player.play(QString(SKETCHFOLD_TEST_DATA) + "/replay/" + name + ".json", error), qPrintable(error));
    const QString saved = dir_.filePath(name + "-replayed.sfold");
    const io::LoadResult replayed = io::readProject(saved.toStdString());
    QVERIFY2(replayed.project, replayed.diag.errors.empty() ? "" : replayed.diag.errors[0].message.c_str());
    const Sketch example = test::loadExample(name.toStdString());
    const Sketch& drawn = replayed.project->sketch;
    std::map<std::string, std::string> id;  // example id -> drawn id
    for (View v : kAllViews) {
      // Silhouettes were drawn first, then the features: compare in that order.
      std::vector<const Stroke*> want, got;
      for (bool sil : {true, false}) {
        for (const Stroke& s : example.view(v).strokes)
          if ((s.type == StrokeType::Silhouette) == sil) want.push_back(&s);
        for (const Stroke& s : drawn.view(v).strokes)
          if ((s.type == StrokeType::Silhouette) == sil) got.push_back(&s);
      }
      QCOMPARE(got.size(), want.size());
      for (size_t i = 0; i < want.size(); ++i) {
        QCOMPARE(got[i]->type, want[i]->type);
        QCOMPARE(got[i]->closed, want[i]->closed);
        QCOMPARE(got[i]->bulge, want[i]->bulge);
        // The smoothing tolerance: the trace is sampled every 2 px and smoothed (about 0.5 mm per
        // pixel at the replay's zoom); corners are kept, rounded ones a little sharper.
        const double d = hausdorff(*got[i], *want[i]);
        QVERIFY2(d < 2.5, qPrintable(QString("%1: %2 mm from %3").arg(got[i]->id.c_str()).arg(d).arg(want[i]->id.c_str())));
        id[want[i]->id] = got[i]->id;
      }
    }
    for (View v : kAllViews)
      for (const Stroke& s : example.view(v).strokes)
        if (!s.pair.empty()) QCOMPARE(strokeAt(drawn, *findStroke(drawn, id[s.id])).pair, id[s.pair]);
    // The art went with the project.
    for (View v : kAllViews) QCOMPARE(drawn.view(v).background.has_value(), example.view(v).background.has_value());

    // The window's run and the CLI's, on the same file.
    QVERIFY(player.runAndWait());
    const PipelineResult* gui = window_->lastResult();
    QVERIFY(gui);
    QVERIFY2(gui->ok, gui->diag.errors.empty() ? "" : (gui->diag.errors[0].message + " " + gui->diag.errors[0].stroke).c_str());
    // Drawn by hand, the sketch models as its example does: with no warning but the fidelity one
    // its example has too (pattern-distorted, for pieces the drawn seams leave out of tolerance).
    // Rims that missed one view, outlines crossed, seams left untrued all warn.
    for (const Diagnostic& w : gui->diag.warnings) QVERIFY2(w.code == Code::PatternDistorted, w.message.c_str());
    const auto cli = cliReport(saved, dir_.filePath("cli"));
    QCOMPARE(cli["status"].get<std::string>(), std::string(gui->diag.ok() ? "ok" : "error"));
    std::set<int> panels;
    for (auto f : gui->model.mesh.faces()) panels.insert(gui->model.panel(f));
    QCOMPARE(cli["mesh"]["panels"].get<size_t>(), panels.size());
    QCOMPARE(cli["patterns"].size(), gui->unfolding.patterns.size());
    // The tote's U seam, drawn along the front outline, snapped onto it: front, back and gusset.
    if (name == "tote") QCOMPARE(gui->unfolding.patterns.size(), size_t(3));
    // A sketch gives the same model in any process (theSameSketchGivesTheSameDraft), so the
    // window's figures are the CLI's.
    QCOMPARE(cli["mesh"]["vertices"].get<size_t>(), gui->model.mesh.n_vertices());
    QCOMPARE(cli["constraints"]["silhouette_coverage"].get<double>(), gui->constraints.silhouette_coverage);
    QCOMPARE(cli["constraints"]["silhouette_max_protrusion_mm"].get<double>(), gui->constraints.silhouette_max_protrusion_mm);
    QCOMPARE(cli["developability"]["percent_developable"].get<double>(), gui->developability.percent_developable);
    QCOMPARE(cli["stretch"]["l2"].get<double>(), gui->unfolding.l2_stretch);
  }

  void suggestedSeamsAreAcceptedAsOneEdit() {
    // Run > Suggest seams on the open tray looks for its darts in the background and shows them
    // dashed on the canvases; Run > Accept adds them as seam strokes, one undoable edit, and the
    // saved project has them. An edit during the search cancels it.
    QString error;
    // The box example without its corner seams: one piece that cannot lie flat.
    QVERIFY2(window_->openProject(QString(SKETCHFOLD_TEST_DATA) + "/open-tray.sfold", error), qPrintable(error));
    test::ReplayPlayer player(window_.get(), dir_.path());
    QVERIFY(player.runAndWait());
    auto seams = [&] {
      size_t n = 0;
      for (View v : kAllViews)
        for (const Stroke& st : window_->document()->sketch().view(v).strokes) n += st.type == StrokeType::Seam ? 1 : 0;
      return n;
    };
    auto shown = [&] {
      size_t n = 0;
      for (View v : kAllViews) n += window_->canvas(v)->proposals().size();
      return n;
    };
    const size_t before = seams();
    QSignalSpy suggested(window_->proposals(), &gui::SeamProposals::suggested);
    // An edit while the search runs cancels it: no proposal for a drawing that is gone.
    QVERIFY(runMenu(window_.get(), Qt::Key_S));  // Suggest seams: found in a worker thread
    QVERIFY(window_->proposals()->busy());
    window_->document()->undoStack()->push(
        new gui::AddStrokeCommand(window_->document(), View::Front, {"f-fold-probe", StrokeType::Fold, false, {{-20, 30}, {20, 30}}, {}, Bulge::Out}));
    window_->document()->undoStack()->undo();
    QVERIFY(QTest::qWaitFor([&] { return !window_->proposals()->busy(); }, test::waitMs(60000)));
    QTest::qWait(50);  // a late result would have arrived by now
    QCOMPARE(suggested.count(), 0);
    QVERIFY(!window_->proposals()->current().has_value());
    QCOMPARE(shown(), size_t(0));
    // Run again, and this time let the search end.
    QVERIFY(player.runAndWait());
    QVERIFY(runMenu(window_.get(), Qt::Key_S));
    QVERIFY(window_->proposals()->busy());
    QVERIFY(suggested.wait(test::waitMs(60000)));
    QCOMPARE(suggested.count(), 1);
    QCOMPARE(suggested.first().first().toBool(), true);
    QVERIFY(window_->proposals()->current().has_value());
    size_t proposed = 0;  // strokes: a cut no view sees is a pair
    for (const SuggestedCut& c : window_->proposals()->current()->cuts) proposed += seamStrokes(c).size();
    QVERIFY(proposed > 0);
    QCOMPARE(shown(), proposed);
    QCOMPARE(seams(), before);  // proposals are not yet part of the drawing
    QVERIFY(runMenu(window_.get(), Qt::Key_A));  // Accept suggested seams
    QVERIFY(!window_->proposals()->current().has_value());
    QCOMPARE(shown(), size_t(0));
    QCOMPARE(seams(), before + proposed);
    window_->document()->undoStack()->undo();
    QCOMPARE(seams(), before);
    window_->document()->undoStack()->redo();
    QCOMPARE(seams(), before + proposed);
    const QString saved = dir_.filePath("box-with-seams.sfold");
    QVERIFY2(window_->saveProject(saved, error), qPrintable(error));
    const io::LoadResult loaded = io::readProject(saved.toStdString());
    QVERIFY(loaded.project);
    size_t auto_seams = 0;
    for (View v : kAllViews)
      for (const Stroke& st : loaded.project->sketch.view(v).strokes) auto_seams += st.id.rfind("auto-seam-", 0) == 0 ? 1 : 0;
    QCOMPARE(auto_seams, proposed);
    // Suggest again, then Reject: nothing is added.
    QVERIFY(player.runAndWait());
    QVERIFY(runMenu(window_.get(), Qt::Key_S));
    if (window_->proposals()->busy()) QVERIFY(suggested.wait(test::waitMs(60000)));
    if (window_->proposals()->current()) {
      QVERIFY(runMenu(window_.get(), Qt::Key_J));  // Reject suggested seams
      QVERIFY(!window_->proposals()->current().has_value());
    }
    QCOMPARE(seams(), before + proposed);
  }

  void livePreviewFollowsThePen() {
    // A tray (240 x 160 x 120 mm, so that a preview runs long enough to be overtaken) drawn with
    // the pen: a drawing that cannot be modelled yet gets no preview; each
    // edit after that brings a preview of the drawing as it then is, and an edit while one runs
    // cancels it and previews the newer drawing. Previews are not the full result.
    test::ReplayPlayer player(window_.get(), dir_.path());
    gui::LivePreview* preview = window_->preview();
    QSignalSpy shown(window_.get(), &gui::MainWindow::previewFinished);
    auto settled = [&] { return QTest::qWaitFor([&] { return !preview->busy(); }, test::waitMs(60000)); };
    player.clickTool(gui::Tool::Silhouette);
    player.drawStroke(View::Front, test::rectangle(-120, 0, 120, 120));
    QVERIFY(settled());
    QCOMPARE(shown.count(), 0);  // one view: nothing to model
    player.drawStroke(View::Side, test::rectangle(-80, 0, 80, 120));
    QVERIFY(settled());
    QCOMPARE(shown.count(), 1);
    QVERIFY(preview->last() && preview->last()->ok);
    QCOMPARE(boundaryLoopCount(preview->last()->model.mesh), 0);  // a closed box
    qInfo("preview: %zu vertices in %.0f ms", preview->last()->model.mesh.n_vertices(), 1e3 * preview->last()->times.total_s);
    QVERIFY(preview->last()->target_edge_mm == gui::LivePreview::kCoarser * window_->document()->sketch().settings.target_edge_mm);
    QVERIFY(preview->last()->loop.iterations <= gui::LivePreview::kIterations);
    // The open top, then Ctrl+Z while its preview runs: that run is superseded, and the preview
    // on show is the closed box again.
    const int superseded = preview->runsSuperseded(), started = preview->runsStarted();
    player.clickTool(gui::Tool::Border);
    player.drawStroke(View::Front, {{-120, 120}, {120, 120}});
    QVERIFY(QTest::qWaitFor([&] { return preview->running(); }, test::waitMs(10000)));
    player.keys(QKeySequence::Undo);
    QVERIFY(settled());
    QCOMPARE(preview->runsSuperseded(), superseded + 1);
    QCOMPARE(preview->runsStarted(), started + 2);
    QCOMPARE(boundaryLoopCount(preview->last()->model.mesh), 0);
    player.keys(QKeySequence::Redo);
    QVERIFY(settled());
    QCOMPARE(boundaryLoopCount(preview->last()->model.mesh), 1);  // the tray, open at the top
    QVERIFY(!window_->lastResult());
    QVERIFY(player.runAndWait());
    QVERIFY(window_->lastResult() && window_->lastResult()->model.mesh.n_vertices() > 0);
  }

  void bootPreviewAfterPenUp() {
    // The boot example, a fold drawn across its shaft: from the pen lifted to the preview on show
    // (the window's wait for a next edit, the background run, the 3D view and patterns redrawn).
    // A figure for issue 22's 300 ms, printed, not asserted; the preview is of the new drawing.
    QString error;
    QVERIFY2(window_->openProject(QString::fromStdString(test::examplePath("boot")), error), qPrintable(error));
    gui::LivePreview* preview = window_->preview();
    QVERIFY(QTest::qWaitFor([&] { return !preview->busy(); }, test::waitMs(60000)));
    test::ReplayPlayer player(window_.get(), dir_.path());
    QSignalSpy shown(window_.get(), &gui::MainWindow::previewFinished);
    player.clickTool(gui::Tool::Fold);
    player.drawStroke(View::Side, {{-40, 130}, {0, 128}, {40, 130}});
    QElapsedTimer pen_up;
    pen_up.start();
    QVERIFY(shown.wait(test::waitMs(60000)));
    const qint64 ms = pen_up.elapsed();
    QVERIFY(preview->last() && preview->last()->ok);
    QVERIFY(preview->last()->folds.fold_faces > 0);
    qInfo("boot: pen up to preview on show %lld ms (the run itself %.0f ms, %zu vertices)", static_cast<long long>(ms),
          1e3 * preview->last()->times.total_s, preview->last()->model.mesh.n_vertices());
  }

  void importModelShowsItsPatterns() {
    // File > Import model: a cylinder cut along one seam (radius 40 mm, height 100 mm, 24-gon).
    std::ofstream obj(dir_.filePath("tube.obj").toStdString());
    for (int j = 0; j <= 4; ++j)
      for (int i = 0; i <= 24; ++i) obj << "v " << 40 * std::cos(M_PI * i / 12) << " " << 40 * std::sin(M_PI * i / 12) << " " << 25 * j << "\n";
    obj << "g tube\n";
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 24; ++i) {
        const int a = 25 * j + i + 1, b = a + 1, c = a + 25, d = c + 1;
        obj << "f " << a << " " << b << " " << d << "\nf " << a << " " << d << " " << c << "\n";
      }
    obj.close();
    // It runs in the background: the window answers meanwhile, and a second import waits its turn.
    QSignalSpy imported(window_.get(), &gui::MainWindow::importFinished);
    QVERIFY(window_->importModel(dir_.filePath("tube.obj")));
    QVERIFY(!window_->importModel(dir_.filePath("tube.obj")));
    QVERIFY(imported.wait(test::waitMs(60000)));
    QVERIFY2(imported.at(0).at(0).toBool(), qPrintable(imported.at(0).at(1).toString()));
    const FlattenResult* r = window_->lastFlattening();
    QVERIFY(r && r->ok && !window_->lastResult());
    QCOMPARE(r->unfolding.patterns.size(), size_t(1));
    QCOMPARE(r->unfolding.patterns[0].name, std::string("tube"));
    const double width = 2 * 24 * 40 * std::sin(M_PI / 24);
    QVERIFY(std::abs(r->unfolding.patterns[0].figures.area_2d_mm2 - width * 100) <= 1e-3 * width * 100);
    // A broken file is refused with the line at fault, and the shown model stays.
    std::ofstream(dir_.filePath("broken.obj").toStdString()) << "v 0 0 0\nf 1 2 3\n";
    QVERIFY(window_->importModel(dir_.filePath("broken.obj")));
    QVERIFY(imported.wait(test::waitMs(60000)));
    QVERIFY(!imported.at(1).at(0).toBool());
    const QString error = imported.at(1).at(1).toString();
    QVERIFY2(error.contains("line 2"), qPrintable(error));
    QCOMPARE(window_->lastFlattening(), r);
    // A project opened while a model is imported is what stays on show: the import is dropped.
    QVERIFY(window_->importModel(dir_.filePath("tube.obj")));
    QString open_error;
    QVERIFY2(window_->openProject(QString::fromStdString(test::examplePath("box")), open_error), qPrintable(open_error));
    QVERIFY(imported.wait(test::waitMs(60000)));
    QVERIFY(!imported.at(2).at(0).toBool());
    QVERIFY2(imported.at(2).at(1).toString().contains("Another project was opened"), qPrintable(imported.at(2).at(1).toString()));
    QVERIFY(!window_->lastFlattening());
  }

  void undoRedo() {
    test::ReplayPlayer player(window_.get(), dir_.path());
    player.clickTool(gui::Tool::Silhouette);
    player.drawStroke(View::Front, test::rectangle(-40, 0, 40, 80));
    QCOMPARE(window_->document()->sketch().view(View::Front).strokes.size(), size_t(1));
    player.keys(QKeySequence::Undo);
    QCOMPARE(window_->document()->sketch().view(View::Front).strokes.size(), size_t(0));
    player.keys(QKeySequence::Redo);
    QCOMPARE(window_->document()->sketch().view(View::Front).strokes.size(), size_t(1));
    QVERIFY(window_->document()->sketch().view(View::Front).strokes[0].closed);
  }

  void snappingAndPairing() {
    test::ReplayPlayer player(window_.get(), dir_.path());
    player.clickTool(gui::Tool::Border);
    player.drawStroke(View::Front, {{-40, 100}, {40, 100}});
    // In the side view, a border drawn close to z = 100 (within the snap distance) snaps onto it.
    player.drawStroke(View::Side, {{-30, 101.5}, {30, 99.2}});
    // (The front border itself is at 100 mm up to the pixel grid.)
    const double z = window_->document()->sketch().view(View::Front).strokes.at(0).points.front().y();
    QVERIFY(std::abs(z - 100) < 0.5);
    const Stroke side = window_->document()->sketch().view(View::Side).strokes.at(0);
    QCOMPARE(side.points.front().y(), z);
    QCOMPARE(side.points.back().y(), z);
    QVERIFY(player.chooseFromContextMenu(View::Side, {0, 100}, "f-border-1", "Pair with"));
    const Sketch& s = window_->document()->sketch();
    QCOMPARE(s.view(View::Side).strokes[0].pair, std::string("f-border-1"));
    QCOMPARE(s.view(View::Front).strokes[0].pair, std::string("s-border-1"));
    player.keys(QKeySequence::Undo);  // unpairs both
    QVERIFY(window_->document()->sketch().view(View::Front).strokes[0].pair.empty());
  }

  void canvasesShareOneScaleAndTheirAxes() {
    QString error;
    QVERIFY2(window_->openProject(QString::fromStdString(test::examplePath("boot")), error), qPrintable(error));
    auto* front = window_->canvas(View::Front);
    auto* side = window_->canvas(View::Side);
    auto* top = window_->canvas(View::Top);
    auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); };
    QVERIFY(same(front->placement().scale, side->placement().scale) && same(front->placement().scale, top->placement().scale));
    QVERIFY(same(top->placement().center.x(), front->placement().center.x()));   // x
    QVERIFY(same(side->placement().center.y(), front->placement().center.y()));  // z
    // Zooming and panning one canvas moves the others with it.
    front->setFocus();
    QTest::keyClick(front, Qt::Key_Plus);
    QTest::keyClick(front, Qt::Key_Right);
    QTest::keyClick(side, Qt::Key_Up);
    QTest::keyClick(side, Qt::Key_Left);
    QVERIFY(same(front->placement().scale, side->placement().scale) && same(front->placement().scale, top->placement().scale));
    QVERIFY(same(top->placement().center.x(), front->placement().center.x()));
    QVERIFY(same(side->placement().center.y(), front->placement().center.y()));
    QVERIFY(same(top->placement().center.y(), side->placement().center.x()));  // y: the side's u is the top's v
  }

  void pairingAgainUnpairsTheFormerPartner() {
    test::ReplayPlayer player(window_.get(), dir_.path());
    player.clickTool(gui::Tool::Border);
    player.drawStroke(View::Front, {{-40, 100}, {40, 100}});
    player.drawStroke(View::Side, {{-30, 100}, {30, 100}});
    player.drawStroke(View::Top, {{-30, 50}, {30, 50}});
    gui::Document* doc = window_->document();
    auto pairOf = [&](View v) { return doc->sketch().view(v).strokes.at(0).pair; };
    doc->undoStack()->push(new gui::PairStrokesCommand(doc, "f-border-1", "s-border-1", true));
    doc->undoStack()->push(new gui::PairStrokesCommand(doc, "t-border-1", "f-border-1", true));
    QCOMPARE(pairOf(View::Front), std::string("t-border-1"));
    QCOMPARE(pairOf(View::Top), std::string("f-border-1"));
    QVERIFY(pairOf(View::Side).empty());  // no longer points at a stroke paired elsewhere
    doc->undoStack()->undo();
    QCOMPARE(pairOf(View::Front), std::string("s-border-1"));
    QCOMPARE(pairOf(View::Side), std::string("f-border-1"));
    QVERIFY(pairOf(View::Top).empty());
  }

  void selectMovesAPointOrTheStroke() {
    test::ReplayPlayer player(window_.get(), dir_.path());
    player.clickTool(gui::Tool::Seam);
    player.drawStroke(View::Front, {{0, 10}, {0, 90}});
    const Stroke drawn = window_->document()->sketch().view(View::Front).strokes.at(0);
    player.clickTool(gui::Tool::Select);
    // From its last point: only that point moves.
    player.drawStroke(View::Front, {drawn.points.back(), drawn.points.back() + Eigen::Vector2d(20, 0)});
    Stroke s = window_->document()->sketch().view(View::Front).strokes.at(0);
    QVERIFY((s.points.back() - (drawn.points.back() + Eigen::Vector2d(20, 0))).norm() < 1.5);  // the pixel grid
    QCOMPARE(s.points.front(), drawn.points.front());
    // From the middle of the stroke: every point moves by the drag.
    const Eigen::Vector2d middle = 0.5 * (s.points.front() + s.points.back());
    player.drawStroke(View::Front, {middle, middle + Eigen::Vector2d(0, 10)});
    const Stroke t = window_->document()->sketch().view(View::Front).strokes.at(0);
    QVERIFY(((t.points.front() - s.points.front()) - Eigen::Vector2d(0, 10)).norm() < 1.5);
    QVERIFY(((t.points.back() - s.points.back()) - Eigen::Vector2d(0, 10)).norm() < 1.5);
    player.keys(QKeySequence::Undo);
    player.keys(QKeySequence::Undo);
    QCOMPARE(window_->document()->sketch().view(View::Front).strokes.at(0).points, drawn.points);
  }

  void malformedReplayNamesTheAction() {
    // A point that is not two numbers stops the replay at its action; nothing is drawn.
    const QString file = dir_.filePath("bad.json");
    std::ofstream(file.toStdString()) << R"({"actions": [{"do": "tool", "tool": "silhouette"},
      {"do": "stroke", "view": "front", "points": [[0, 0], [10, "a"]]}]})";
    test::ReplayPlayer player(window_.get(), dir_.path());
    QString error;
    QVERIFY(!player.play(file, error));
    QVERIFY2(error.startsWith("action 1 (stroke)"), qPrintable(error));
    QVERIFY(window_->document()->sketch().view(View::Front).strokes.empty());
    std::ofstream(file.toStdString()) << "{ not json";
    QVERIFY(!player.play(file, error));
    QVERIFY2(error.contains("bad.json"), qPrintable(error));
  }

  void eraser() {
    test::ReplayPlayer player(window_.get(), dir_.path());
    player.clickTool(gui::Tool::Seam);
    player.drawStroke(View::Front, {{0, 10}, {0, 90}});
    player.clickTool(gui::Tool::Eraser);
    player.drawStroke(View::Front, {{0.4, 50}});
    QVERIFY(window_->document()->sketch().view(View::Front).strokes.empty());
    player.keys(QKeySequence::Undo);
    QCOMPARE(window_->document()->sketch().view(View::Front).strokes.size(), size_t(1));
  }

  void backgroundArt() {
    test::ReplayPlayer player(window_.get(), dir_.path());
    player.dropImage(View::Front, QString(SKETCHFOLD_EXAMPLES) + "/boot/art/boot-front.png");
    QVERIFY(window_->document()->sketch().view(View::Front).background.has_value());
    QString error;
    QVERIFY(window_->saveProject(dir_.filePath("art.sfold"), error));
    const io::LoadResult r = io::readProject(dir_.filePath("art.sfold").toStdString(), io::SketchCheck::Warn);
    QVERIFY(r.project);
    const QString image = QString::fromStdString(r.project->sketch.view(View::Front).background->image);
    QVERIFY2(QFileInfo(QDir(dir_.path()).filePath(image)).exists(), qPrintable(image));  // relative to the file
    // Select tool: a drag off the strokes moves the art, Ctrl+wheel scales it about the cursor.
    const Background before = *window_->document()->sketch().view(View::Front).background;
    player.clickTool(gui::Tool::Select);
    player.drawStroke(View::Front, {{0, 50}, {20, 40}});
    const Background moved = *window_->document()->sketch().view(View::Front).background;
    QVERIFY(((moved.origin_mm - before.origin_mm) - Eigen::Vector2d(20, -10)).norm() < 1.5);  // up to the pixel grid
    gui::SketchCanvas* canvas = window_->canvas(View::Front);
    const QPointF at = canvas->toWidget({0, 50});
    QWheelEvent wheel(at, canvas->mapToGlobal(at), {}, {0, 120}, Qt::NoButton, Qt::ControlModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(canvas, &wheel);
    const Background scaled = *window_->document()->sketch().view(View::Front).background;
    QVERIFY(scaled.mm_per_px > moved.mm_per_px * 1.1);
    for (int k = 0; k < 3; ++k) player.keys(QKeySequence::Undo);
    QVERIFY(!window_->document()->sketch().view(View::Front).background.has_value());
  }

  void autosaveKeepsTheStrokes() {
    QString error;
    QVERIFY(window_->saveProject(dir_.filePath("work.sfold"), error));
    test::ReplayPlayer player(window_.get(), dir_.path());
    player.clickTool(gui::Tool::Silhouette);
    player.drawStroke(View::Front, test::rectangle(-30, 0, 30, 60));
    window_->autosave();
    const io::LoadResult r = io::readProject(window_->autosavePath().toStdString(), io::SketchCheck::Warn);
    QVERIFY(r.project);
    QCOMPARE(r.project->sketch.view(View::Front).strokes.size(), size_t(1));
    QVERIFY(window_->autosavePath().startsWith(dir_.path()));  // next to the project
    // The project file itself is untouched until saved.
    const io::LoadResult saved = io::readProject(dir_.filePath("work.sfold").toStdString(), io::SketchCheck::Warn);
    QVERIFY(saved.project && saved.project->sketch.view(View::Front).strokes.empty());
  }

  void maximiseACanvas() {
    QTest::mouseDClick(window_->canvas(View::Front), Qt::LeftButton);
    QVERIFY(window_->canvas(View::Top)->isHidden());
    QVERIFY(!window_->canvas(View::Front)->isHidden());
    QTest::mouseDClick(window_->canvas(View::Front), Qt::LeftButton);
    QVERIFY(!window_->canvas(View::Top)->isHidden());
  }

  void problemsShowNextToTheirStroke() {
    // A seam drawn off the object: the run's error is shown on the front canvas, beside that
    // seam, and only there; the next edit of the drawing clears it.
    QString error;
    QVERIFY(window_->openProject(QString(SKETCHFOLD_TEST_DATA) + "/bad-input/seam-outside.sfold", error));
    test::ReplayPlayer player(window_.get(), dir_.path());
    QVERIFY(player.runAndWait());
    const auto& shown = window_->canvas(View::Front)->problems();
    QCOMPARE(shown.size(), size_t(1));
    QCOMPARE(shown[0].diagnostic.stroke, std::string("f-seam-front"));
    QCOMPARE(shown[0].diagnostic.code, Code::FeatureOutsideSilhouette);
    QVERIFY(shown[0].error);
    QVERIFY(window_->canvas(View::Side)->problems().empty() && window_->canvas(View::Top)->problems().empty());
    const QImage before = window_->canvas(View::Front)->grab().toImage();
    player.clickTool(gui::Tool::Silhouette);
    player.drawStroke(View::Front, test::rectangle(-30, 0, 30, 60));
    QVERIFY(window_->canvas(View::Front)->problems().empty());
    QVERIFY(window_->canvas(View::Front)->grab().toImage() != before);
  }

  void cancelStopsTheRun() {
    QString error;
    QVERIFY(window_->openProject(QString::fromStdString(test::examplePath("doctor-bag")), error));
    test::ReplayPlayer player(window_.get(), dir_.path());
    QSignalSpy finished(window_.get(), &gui::MainWindow::runFinished);
    player.keys(QKeySequence(Qt::CTRL | Qt::Key_R));
    player.keys(QKeySequence(Qt::Key_Escape));
    QVERIFY(finished.wait(60000));
    const PipelineResult* r = window_->lastResult();
    QVERIFY(r && !r->ok);
    QCOMPARE(r->diag.errors.back().code, Code::Cancelled);
  }

  void patternsTabShowsTheCuttingSheetAndNamesAPiece() {
    // The Patterns tab shows the sheet as cut (a right-click on a piece names it), the error map
    // a toggle away; naming a piece is one undoable edit of the sketch's `pieces`, and the next
    // run cuts that panel under its name.
    QString error;
    QVERIFY(window_->openProject(QString::fromStdString(test::examplePath("boot")), error));
    QSignalSpy finished(window_.get(), &gui::MainWindow::runFinished);
    window_->runModel();
    QVERIFY(finished.wait(test::waitMs(60000)));
    const PipelineResult* r = window_->lastResult();
    QVERIFY(r && r->ok && r->cutting.pieces.size() == 2);
    gui::PatternView* view = window_->patternView();
    QVERIFY(!view->showsErrorMap());
    view->showErrorMap(true);
    QVERIFY(view->showsErrorMap());
    QVERIFY(!view->pieceAt(view->rect().center()));  // pieces are named on the cutting sheet only
    view->showErrorMap(false);
    // The boot names its two pieces; naming one again replaces its entry.
    const auto before = window_->document()->sketch().pieces;
    QCOMPARE(before.size(), size_t(2));
    const int panel = r->cutting.pieces[1].panel;
    const std::string old_name = r->cutting.pieces[1].name;
    QVERIFY2(window_->namePiece(panel, "back quarter", 2, error), qPrintable(error));
    const auto& pieces = window_->document()->sketch().pieces;
    QCOMPARE(pieces.size(), size_t(2));
    QVERIFY(std::any_of(pieces.begin(), pieces.end(), [](const PieceLabel& p) { return p.name == "back quarter" && p.quantity == 2; }));
    QVERIFY(std::none_of(pieces.begin(), pieces.end(), [&](const PieceLabel& p) { return p.name == old_name; }));
    window_->runModel();
    QVERIFY(finished.wait(test::waitMs(60000)));
    r = window_->lastResult();
    QVERIFY(r && r->ok && r->diag.ok());
    bool named = false;
    for (const CuttingPiece& piece : r->cutting.pieces)
      if (piece.panel == panel) named = piece.name == "back quarter" && piece.quantity == 2;
    QVERIFY(named);
    window_->document()->undoStack()->undo();  // one edit: the names as they were
    QCOMPARE(window_->document()->sketch().pieces.size(), before.size());
    for (size_t k = 0; k < before.size(); ++k) QCOMPARE(window_->document()->sketch().pieces[k].name, before[k].name);
  }

  void symmetricToggleIsOneEdit() {
    // The toolbar's Symmetric sets the project's `symmetry`, undoably; a run then models the
    // boot's side seam on both sides (three pieces, the vamps cut as a pair).
    QString error;
    QVERIFY(window_->openProject(QString::fromStdString(test::examplePath("boot")), error));
    auto* toggle = window_->findChild<QAction*>("symmetric");
    QVERIFY(toggle && !toggle->isChecked());
    toggle->trigger();
    QCOMPARE(window_->document()->sketch().symmetry, Symmetry::X);
    QVERIFY(toggle->isChecked());
    QSignalSpy finished(window_.get(), &gui::MainWindow::runFinished);
    window_->runModel();
    QVERIFY(finished.wait(test::waitMs(60000)));
    const PipelineResult* r = window_->lastResult();
    QVERIFY(r && r->ok);
    QCOMPARE(r->unfolding.patterns.size(), size_t(3));
    QCOMPARE(r->cutting.pieces.size(), size_t(2));
    window_->document()->undoStack()->undo();
    QCOMPARE(window_->document()->sketch().symmetry, Symmetry::None);
    QVERIFY(!toggle->isChecked());
  }

 private:
  std::unique_ptr<gui::MainWindow> window_;
  QTemporaryDir dir_;
};

int main(int argc, char** argv) {
  gui::useVtkSurfaceFormat();
  QApplication app(argc, argv);
  TestReplay t;
  return QTest::qExec(&t, argc, argv);
}
#include "test_replay.moc"

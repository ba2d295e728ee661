// The view <-> world mapping of docs/format.md's table.
#include "sketch/view_frame.h"

#include <QtTest/QtTest>

using namespace sf;

class TestViewFrame : public QObject {
  Q_OBJECT
 private slots:
  void axesFollowTheTable() {
    // (view, u axis, v axis, depth axis, toward-viewer vector)
    const Eigen::Vector3d p(1, 2, 3);
    QCOMPARE(ViewFrame::of(View::Front).toCanvas(p), Eigen::Vector2d(1, 3));
    QCOMPARE(ViewFrame::of(View::Side).toCanvas(p), Eigen::Vector2d(2, 3));
    QCOMPARE(ViewFrame::of(View::Top).toCanvas(p), Eigen::Vector2d(1, 2));
    QCOMPARE(ViewFrame::of(View::Front).towardViewer(), Eigen::Vector3d(0, -1, 0));  // looks along +y
    QCOMPARE(ViewFrame::of(View::Side).towardViewer(), Eigen::Vector3d(1, 0, 0));    // looks along -x
    QCOMPARE(ViewFrame::of(View::Top).towardViewer(), Eigen::Vector3d(0, 0, 1));     // looks along -z
  }
  void roundTrip() {
    for (View v : kAllViews) {
      const ViewFrame f = ViewFrame::of(v);
      const Eigen::Vector3d p(-12.5, 7.25, 1e4);
      QCOMPARE(f.toWorld(f.toCanvas(p), f.depthOf(p)), p);
      QVERIFY(f.u_axis != f.v_axis && f.v_axis != f.depth_axis && f.u_axis != f.depth_axis);
    }
  }
  void sharedAxes() {
    QCOMPARE(sharedAxis(View::Front, View::Side), 2);
    QCOMPARE(sharedAxis(View::Front, View::Top), 0);
    QCOMPARE(sharedAxis(View::Side, View::Top), 1);
    QCOMPARE(sharedAxis(View::Top, View::Side), 1);
    QCOMPARE(sharedAxis(View::Top, View::Top), -1);
  }
};

QTEST_APPLESS_MAIN(TestViewFrame)
#include "test_view_frame.moc"

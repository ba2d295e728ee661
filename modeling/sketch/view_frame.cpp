#include "sketch/view_frame.h"

namespace sf {

ViewFrame ViewFrame::of(View view) {
  switch (view) {
    case View::Front: return {0, 2, 1};
    case View::Side: return {1, 2, 0};
    case View::Top: return {0, 1, 2};
  }
  return {0, 2, 1};
}

Eigen::Vector3d ViewFrame::towardViewer() const {
  Eigen::Vector3d eu = Eigen::Vector3d::Unit(u_axis), ev = Eigen::Vector3d::Unit(v_axis);
  return eu.cross(ev);
}

int sharedAxis(View a, View b) {
  if (a == b) return -1;
  const ViewFrame fa = ViewFrame::of(a), fb = ViewFrame::of(b);
  // The shared axis is the one neither view uses as depth.
  return 3 - fa.depth_axis - fb.depth_axis;
}

}  // namespace sf

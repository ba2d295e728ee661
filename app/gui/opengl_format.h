// The default OpenGL surface format VTK needs inside Qt (shared/notes/dependencies.md): OpenGL
// 3.2 core with depth, stencil and alpha, no multisampling. Call before the QApplication exists.
#pragma once

#include <QSurfaceFormat>

namespace sf::gui {

inline void useVtkSurfaceFormat() {
  QSurfaceFormat format;
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

}  // namespace sf::gui

// Shared by the test suites: how long to wait for a child process (the CLI, pdftoppm).
#pragma once

#include <QtGlobal>

namespace sf::test {

// `ms` scaled by SKETCHFOLD_TEST_TIME_SCALE: the sanitizer build runs several times slower, and
// its ctest environment sets the scale (tests/CMakeLists.txt).
inline int waitMs(int ms) {
  bool ok = false;
  const int scale = qEnvironmentVariableIntValue("SKETCHFOLD_TEST_TIME_SCALE", &ok);
  return ok && scale > 1 ? ms * scale : ms;
}

}  // namespace sf::test

// An X display for VTK's offscreen rendering on machines without one (CI, servers): Debian's
// VTK renders through X only and aborts the process when it cannot connect. If no display
// answers, this starts a private Xvfb (picking a free display number itself, -displayfd) and
// points DISPLAY at it for the life of the object.
#pragma once

#include <string>
#include <sys/types.h>

namespace sf::cli {

class HeadlessDisplay {
 public:
  HeadlessDisplay() = default;
  ~HeadlessDisplay();
  HeadlessDisplay(const HeadlessDisplay&) = delete;
  HeadlessDisplay& operator=(const HeadlessDisplay&) = delete;

  // True when a display can be used; otherwise `why` says what failed.
  bool ensure(std::string& why);

 private:
  pid_t xvfb_ = -1;
};

}  // namespace sf::cli

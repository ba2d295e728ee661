// An X display for VTK's offscreen rendering: Debian's VTK renders through X only and aborts the
// process when it cannot connect. This starts a private Xvfb (picking a free display number
// itself, -displayfd) and points DISPLAY at it for the life of the object; only if that fails
// does it use the display the process was given (a shared server may refuse a connection
// between our check and VTK's, which would abort the run). The private server ends with the
// object, or with the thread that started it if the process dies first (Linux's parent-death
// signal): start it from the thread that outlives the rendering.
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
  bool startPrivateXvfb(std::string& why);
  void stopPrivateXvfb();
  pid_t xvfb_ = -1;
};

}  // namespace sf::cli

#include "app/cli/headless_display.h"

#include "app/render/render_errormap.h"

#include <csignal>
#include <optional>
#include <cstdlib>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace sf::cli {

bool HeadlessDisplay::ensure(std::string& why) {
  // A private server first: a shared one (a desktop's, or xvfb-run's under a parallel test run)
  // can refuse a connection between our check and VTK's own, and VTK then aborts the process.
  std::string private_why;
  if (startPrivateXvfb(private_why)) return true;
  if (render::displayAvailable()) return true;
  why = "no X display, and " + private_why;
  return false;
}

bool HeadlessDisplay::startPrivateXvfb(std::string& why) {
  int fds[2];
  if (pipe(fds) != 0) {
    why = "no pipe to start Xvfb";
    return false;
  }
  const pid_t parent = getpid();
  xvfb_ = fork();
  if (xvfb_ == 0) {
    // A CLI that dies without its destructor (killed, aborted) takes its Xvfb with it.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);  // it died before the line above
    close(fds[0]);
    const std::string fd = std::to_string(fds[1]);
    // Xvfb's own messages would only confuse the CLI's stderr.
    if (freopen("/dev/null", "w", stderr)) {}
    // -noreset: Xvfb would otherwise reset, refusing connections, each time its last client
    // (our check) leaves.
    execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1600x1200x24", "-nolisten", "tcp", "-noreset",
           static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  if (xvfb_ < 0) {
    close(fds[0]);
    why = "Xvfb could not be started";
    return false;
  }
  // Xvfb writes its display number when it is ready; give it 10 s.
  std::string number;
  pollfd p{fds[0], POLLIN, 0};
  char c = 0;
  while (poll(&p, 1, 10000) > 0 && read(fds[0], &c, 1) == 1 && c != '\n') number += c;
  close(fds[0]);
  // Copied: setenv may free the string getenv pointed at.
  const char* given = std::getenv("DISPLAY");
  const std::optional<std::string> previous = given ? std::optional<std::string>(given) : std::nullopt;
  if (!number.empty()) {
    setenv("DISPLAY", (":" + number).c_str(), 1);
    if (render::displayAvailable()) return true;
  }
  why = number.empty() ? "Xvfb (from the xvfb package) did not start" : "the private Xvfb on :" + number + " does not answer";
  if (previous) setenv("DISPLAY", previous->c_str(), 1);
  else unsetenv("DISPLAY");
  stopPrivateXvfb();
  return false;
}

void HeadlessDisplay::stopPrivateXvfb() {
  if (xvfb_ <= 0) return;
  // An Xvfb that does not leave on SIGTERM within 2 s is killed: waited on without a bound, a
  // server stuck in its shutdown held the finished run (a test saw one pass its 120 s limit).
  kill(xvfb_, SIGTERM);
  for (int tick = 0; tick < 200 && waitpid(xvfb_, nullptr, WNOHANG) == 0; ++tick) usleep(10000);
  if (waitpid(xvfb_, nullptr, WNOHANG) == 0) {
    kill(xvfb_, SIGKILL);
    waitpid(xvfb_, nullptr, 0);
  }
  xvfb_ = -1;
}

HeadlessDisplay::~HeadlessDisplay() { stopPrivateXvfb(); }

}  // namespace sf::cli

// The CLI's private X server: started for the rendering, gone with the object, and gone too when
// the process dies without running its destructors (a killed or aborted CLI).
#include "app/cli/headless_display.h"
#include "support/time_scale.h"

#include <QtTest/QtTest>

#include <csignal>
#include <cstdlib>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

using namespace sf;

namespace {

// The socket an X server on DISPLAY `display` (":N") listens on.
QString socketOf(const std::string& display) { return "/tmp/.X11-unix/X" + QString::fromStdString(display.substr(1)); }

// Waits up to `ms` (scaled like every wait of the tests) for the file to be gone.
bool goneWithin(const QString& file, int ms) {
  return QTest::qWaitFor([&] { return !QFile::exists(file); }, test::waitMs(ms));
}

}  // namespace

class TestHeadlessDisplay : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    if (QStandardPaths::findExecutable("Xvfb").isEmpty()) QSKIP("Xvfb is not installed");
  }

  void thePrivateServerEndsWithTheObject() {
    std::string display;
    {
      cli::HeadlessDisplay headless;
      std::string why;
      QVERIFY2(headless.ensure(why), why.c_str());
      display = std::getenv("DISPLAY");
      QVERIFY(QFile::exists(socketOf(display)));
    }
    QVERIFY2(goneWithin(socketOf(display), 3000), display.c_str());
  }

  void thePrivateServerEndsWithAProcessThatDies() {
    // A child starts the server, tells its display, and is killed with its destructors unrun.
    int fds[2];
    QVERIFY(pipe(fds) == 0);
    const pid_t child = fork();
    if (child == 0) {
      close(fds[0]);
      // A server left behind (the failure this tests for) must not hold the test's output open.
      if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr)) _exit(1);
      cli::HeadlessDisplay headless;
      std::string why;
      const std::string display = headless.ensure(why) ? std::getenv("DISPLAY") : "";
      if (write(fds[1], display.c_str(), display.size() + 1) < 0) _exit(1);
      pause();  // until killed
      _exit(0);
    }
    close(fds[1]);
    char buffer[64] = {};
    QVERIFY(read(fds[0], buffer, sizeof buffer - 1) > 0);
    close(fds[0]);
    const std::string display = buffer;
    QVERIFY2(!display.empty() && QFile::exists(socketOf(display)), "the child's server did not start");
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    QVERIFY2(goneWithin(socketOf(display), 5000), display.c_str());
  }
};

QTEST_APPLESS_MAIN(TestHeadlessDisplay)
#include "test_headless_display.moc"

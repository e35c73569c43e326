// The desktop operator end to end under a real X server (issue 6, "Must show"): starts Xvfb,
// runs `bodyfollow sim --mode baseline --operator desktop`, types a scripted key sequence
// into its window with xdotool (XTest: real X key events, as a keyboard makes, not SDL's
// own event queue), and checks the simulated robot moved as those keys ask.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace {

bool have(const char* program) {
  return std::system((std::string("command -v ") + program + " >/dev/null 2>&1").c_str()) == 0;
}

// Starts Xvfb on the first display number without a lock file or socket, and waits for
// its socket to appear.
struct Xvfb {
  pid_t pid = -1;
  std::string display;
  Xvfb() {
    int n = 90;
    char lock[64], socket[64], name[16];
    for (;; ++n) {
      std::snprintf(lock, sizeof lock, "/tmp/.X%d-lock", n);
      std::snprintf(socket, sizeof socket, "/tmp/.X11-unix/X%d", n);
      if (n >= 190 || (access(lock, F_OK) != 0 && access(socket, F_OK) != 0)) break;
    }
    std::snprintf(name, sizeof name, ":%d", n);
    pid = fork();
    if (pid == 0) {
      execlp("Xvfb", "Xvfb", name, "-screen", "0", "1280x720x24", "-nolisten", "tcp",
             static_cast<char*>(nullptr));
      _exit(127);
    }
    for (int i = 0; i < 100; ++i) {
      if (access(socket, F_OK) == 0) {
        display = name;
        return;
      }
      if (waitpid(pid, nullptr, WNOHANG) == pid) {
        pid = -1;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  ~Xvfb() {
    if (pid > 0) {
      kill(pid, SIGTERM);
      waitpid(pid, nullptr, 0);
    }
  }
};

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(DesktopOperatorXvfb, KeysDriveTheSimulatedRobot) {
  if (!have("Xvfb")) GTEST_SKIP() << "Xvfb is not installed (Debian: apt-get install xvfb)";
  ASSERT_TRUE(have("xdotool")) << "xdotool is needed to type into the window "
                                  "(scripts/setup-debian.sh installs it)";
  Xvfb x;
  ASSERT_FALSE(x.display.empty()) << "Xvfb did not start";
  setenv("DISPLAY", x.display.c_str(), 1);

  const std::string out = testing::TempDir() + "desktop_operator_xvfb.txt";
  const pid_t sim = fork();
  if (sim == 0) {
    if (std::freopen(out.c_str(), "w", stdout) == nullptr) _exit(126);
    // In the sanitizer build, LeakSanitizer reports what libdbus (through SDL), fontconfig
    // and Mesa keep at exit; those are not ours, so the child runs without leak detection
    // (AddressSanitizer's other checks stay on; the unit tests check our code for leaks).
    setenv("ASAN_OPTIONS", "detect_leaks=0:abort_on_error=1", 1);
    execl(BODYFOLLOW_BINARY, BODYFOLLOW_BINARY, "sim", "--scene", "training", "--mode", "baseline",
          "--operator", "desktop", "--seconds", "60", static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(sim, 0);
  // Wait for the window, focus it, then: left controller (1), touchpad down held 4 s
  // (baseline: base backward, away from the tables: the sim runs guarded, and the safety layer
  // damps a drive toward the tables 0.24 m ahead to a crawl); right controller (2), grip (arm
  // control on), W held 1.5 s (hand forward); Escape quits.
  const int typed = std::system(
      "wid=$(timeout 30 xdotool search --sync --name 'bodyfollow desktop operator' | head -1) "
      "&& [ -n \"$wid\" ] && xdotool windowfocus --sync \"$wid\" sleep 1 "
      // Keys are held 0.3 s rather than tapped: a tap shorter than one display frame can be
      // missed when the machine is loaded (the window reads key levels once per frame).
      "keydown 1 sleep 0.3 keyup 1 keydown Down sleep 4 keyup Down "
      "keydown 2 sleep 0.3 keyup 2 keydown g sleep 0.3 keyup g sleep 0.5 "
      "keydown w sleep 1.5 keyup w sleep 0.5 key Escape");
  int status = 0;
  for (int i = 0; i < 300 && waitpid(sim, &status, WNOHANG) == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (waitpid(sim, &status, WNOHANG) == 0) {
    kill(sim, SIGKILL);
    waitpid(sim, &status, 0);
    FAIL() << "the sim did not quit on Escape; output:\n" << read_file(out);
  }
  const std::string text = read_file(out);
  ASSERT_EQ(typed, 0) << "xdotool failed; sim output:\n" << text;
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text;

  // The lines the sim prints at exit (apps/bodyfollow/desktop_operator.cpp, cmd_sim.cpp),
  // read with sscanf: std::regex trips GCC 12's -Wmaybe-uninitialized under the sanitizers.
  const auto line_from = [&](const char* marker) {
    const std::size_t at = text.find(marker);
    return at == std::string::npos ? std::string() : text.substr(at);
  };
  double x_base = 0.0, y_base = 0.0;
  ASSERT_EQ(std::sscanf(line_from("base at (").c_str(), "base at (%lf, %lf,", &x_base, &y_base), 2)
      << text;
  // 4 s of the left touchpad fully back: the base drives backward (odometry starts at 0), in
  // slow mode (the scene has no fast region): 0.03 m/s, 0.12 m if the sim keeps the wall
  // clock's pace (under load it lags behind it, so the bound is lower).
  EXPECT_LT(x_base, -0.05) << text;
  EXPECT_LT(std::abs(y_base), -0.5 * x_base) << text;

  double r0[3], r1[3], r_moved = 0.0;
  ASSERT_EQ(
      std::sscanf(line_from("right end effector in base:").c_str(),
                  "right end effector in base: (%lf, %lf, %lf) -> (%lf, %lf, %lf), moved %lf m",
                  &r0[0], &r0[1], &r0[2], &r1[0], &r1[1], &r1[2], &r_moved),
      7)
      << text;
  // 1.5 s of W at 0.25 m/s after the grip: the right hand went forward (the arm follows).
  EXPECT_GT(r1[0] - r0[0], 0.1) << text;
  double l0[3], l1[3], l_moved = 0.0;
  ASSERT_EQ(
      std::sscanf(line_from("left end effector in base:").c_str(),
                  "left end effector in base: (%lf, %lf, %lf) -> (%lf, %lf, %lf), moved %lf m",
                  &l0[0], &l0[1], &l0[2], &l1[0], &l1[1], &l1[2], &l_moved),
      7)
      << text;
  EXPECT_LT(l_moved, 0.02) << "the left arm was never gripped; " << text;
}

}  // namespace

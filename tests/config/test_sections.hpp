#pragma once
// Small configuration structs used only by the tests of the config machinery: every field
// kind, a nested section three levels deep (paths "a.b.c.gain") and a cross-field rule.
#include <array>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "bodyfollow/core/config_schema.hpp"

namespace bodyfollow::config::testing {

enum class Gait { walk, trot, gallop };
inline constexpr std::array<std::string_view, 3> kGaitNames{"walk", "trot", "gallop"};

struct Leaf {
  double gain = 0.5;
  std::array<double, 3> offset{0.1, -0.2, 0.3};

  template <class V>
  void describe(V& v) {
    v.number("gain", gain, "", 0.0, 1.0, "Blend gain.");
    v.numbers("offset", offset, "m", -1.0, 1.0, "Offset of the leaf, x y z.");
  }
};

struct Middle {
  Leaf c;
  int steps = 10;

  template <class V>
  void describe(V& v) {
    v.section("c", c, "The innermost section.");
    v.integer("steps", steps, 1, 100, "Number of steps.");
  }
};

struct Outer {
  double speed = 0.05;
  bool enabled = true;
  Gait gait = Gait::trot;
  std::string name = "rig";
  double min_reach = 0.2;
  double max_reach = 0.8;
  Middle b;

  template <class V>
  void describe(V& v) {
    v.number("speed", speed, "m/s", 0.0, 0.07, "Torso speed.");
    v.flag("enabled", enabled, "Whether the rig moves.");
    v.choice("gait", gait, kGaitNames, "How the rig moves.");
    v.text("name", name, "Name of the rig.");
    v.number("min_reach", min_reach, "m", 0.0, 2.0, "Closest reach.");
    v.number("max_reach", max_reach, "m", 0.0, 2.0, "Farthest reach; above min_reach.");
    v.section("b", b, "The middle section.");
  }

  // Cross-field rule: reported together with bound problems by validate().
  void check(const std::string& path, std::vector<Problem>& out) const {
    if (!(min_reach < max_reach)) {
      out.push_back({detail::join_path(path, "max_reach"),
                     "must be above min_reach (" + detail::format_number(min_reach) + " m)"});
    }
  }
};

struct TestRoot {
  Outer a;
  int rate = 100;

  template <class V>
  void describe(V& v) {
    v.section("a", a, "The outer section.");
    v.integer("rate", rate, "Hz", 10, 1000, "Loop rate.");
  }
};

// Wide bounds, for round trips of arbitrary values.
inline constexpr double kMaxDouble = std::numeric_limits<double>::max();
struct WideSection {
  double x = 0.0;
  std::array<double, 4> xs{0.0, 0.0, 0.0, 0.0};
  long long n = 0;
  unsigned count = 0;
  bool flag = false;
  Gait gait = Gait::walk;
  std::string label = "x";

  template <class V>
  void describe(V& v) {
    v.number("x", x, "", -kMaxDouble, kMaxDouble, "Any finite number.");
    v.numbers("xs", xs, "", -kMaxDouble, kMaxDouble, "Any finite numbers.");
    v.integer("n", n, -9223372036854775807LL - 1, 9223372036854775807LL, "Any integer.");
    v.integer("count", count, 0, 4294967295LL, "Any unsigned.");
    v.flag("flag", flag, "A flag.");
    v.choice("gait", gait, kGaitNames, "A gait.");
    v.text("label", label, "Any non-empty text.");
  }
};

struct WideRoot {
  WideSection wide;
  template <class V>
  void describe(V& v) {
    v.section("wide", wide, "Wide section.");
  }
};

// The TestRoot file with values other than the defaults, so a test can see they were read.
inline constexpr std::string_view kValidYaml = R"(a:
  speed: 0.06
  enabled: false
  gait: gallop
  name: "test rig"
  min_reach: 0.3
  max_reach: 1.5
  b:
    c:
      gain: 0.25
      offset: [0.5, -0.5, 1.0]
    steps: 42
rate: 250
)";

}  // namespace bodyfollow::config::testing

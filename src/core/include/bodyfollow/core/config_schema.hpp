#pragma once
// The one way configuration structs describe themselves.
//
// A configuration section is a plain struct with default member values (the paper's values)
// and a member template
//
//   template <class V> void describe(V& v) {
//     v.number("speed", speed, "m/s", 0.0, 1.0, "Torso speed v_T (eq. 2, 4, 6).");
//     v.integer("steps", steps, 1, 100, "...");
//     v.integer("rate", rate, "Hz", 10, 1000, "...");   // integer with a unit
//     v.flag("enabled", enabled, "...");
//     v.choice("mode", mode, kModeNames, "...");      // enum class, names indexed by value
//     v.numbers("home", home, "rad", -3.2, 3.2, "..."); // std::array<double, N>
//     v.text("urdf", urdf, "...");                      // std::string, must not be empty
//     v.section("head", head, "...");                   // nested section
//   }
//
// Visitors walk that description: the YAML reader (strict: unknown or missing keys are
// errors), the YAML writer, the reference-doc generator, and validate() below. Writing each
// field once keeps the loader, the docs and the bounds from drifting apart.
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace bodyfollow::config {

// One problem found in a configuration: the dotted key path and what is wrong with it.
struct Problem {
  std::string path;     // e.g. "coupling.torso.speed"
  std::string message;  // e.g. "0.2 m/s is above the maximum 0.07 m/s"
  int line = -1;        // 1-based line in the source file, -1 when not from a file
};

// Names of an enum's values, indexed by the underlying value (0, 1, 2, ...).
template <class E>
using EnumNames = std::span<const std::string_view>;

namespace detail {

inline std::string join_path(const std::string& prefix, std::string_view name) {
  return prefix.empty() ? std::string(name) : prefix + "." + std::string(name);
}

inline std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// Checks every bound and collects all problems (does not stop at the first).
class BoundsChecker {
 public:
  explicit BoundsChecker(std::vector<Problem>& out, std::string prefix = {})
      : out_(out), prefix_(std::move(prefix)) {}

  void number(std::string_view name, const double& value, std::string_view unit, double min,
              double max, std::string_view /*doc*/) {
    check(join_path(prefix_, name), value, unit, min, max);
  }
  template <class Int>
  void integer(std::string_view name, const Int& value, long long min, long long max,
               std::string_view doc) {
    integer(name, value, "", min, max, doc);
  }
  template <class Int>
  void integer(std::string_view name, const Int& value, std::string_view unit, long long min,
               long long max, std::string_view /*doc*/) {
    check(join_path(prefix_, name), static_cast<double>(value), unit, static_cast<double>(min),
          static_cast<double>(max));
  }
  void flag(std::string_view, const bool&, std::string_view) {}
  // An empty text is never a useful setting (a path, a name): report it rather than guess.
  void text(std::string_view name, const std::string& value, std::string_view /*doc*/) {
    if (value.empty()) out_.push_back({join_path(prefix_, name), "must not be empty"});
  }
  template <class E>
  void choice(std::string_view name, const E& value, std::span<const std::string_view> names,
              std::string_view) {
    const auto index = static_cast<std::size_t>(value);
    if (index >= names.size()) {
      std::string message = "enum value ";
      message += std::to_string(index);
      message += " has no name (expected one of ";
      message += std::to_string(names.size());
      message += ")";
      out_.push_back({join_path(prefix_, name), std::move(message)});
    }
  }
  template <std::size_t N>
  void numbers(std::string_view name, const std::array<double, N>& values, std::string_view unit,
               double min, double max, std::string_view) {
    for (std::size_t i = 0; i < N; ++i) {
      check(join_path(prefix_, name) + "[" + std::to_string(i) + "]", values[i], unit, min, max);
    }
  }
  template <class S>
  void section(std::string_view name, const S& sub, std::string_view) {
    const std::string path = join_path(prefix_, name);
    BoundsChecker inner(out_, path);
    const_cast<S&>(sub).describe(inner);  // describe() is non-const by design; we only read.
    if constexpr (requires { sub.check(path, out_); }) sub.check(path, out_);
  }

 private:
  void check(const std::string& path, double value, std::string_view unit, double min,
             double max) {
    if (!std::isfinite(value)) {
      out_.push_back({path, "value is not finite"});
    } else if (value < min) {
      out_.push_back(
          {path, with_unit(value, unit) + " is below the minimum " + with_unit(min, unit)});
    } else if (value > max) {
      out_.push_back(
          {path, with_unit(value, unit) + " is above the maximum " + with_unit(max, unit)});
    }
  }
  // Strings here grow by appending: GCC 12 at -O3 warns falsely (-Wrestrict, an error with
  // -Werror) on "literal" + std::string temporaries.
  static std::string with_unit(double x, std::string_view unit) {
    std::string text = format_number(x);
    if (!unit.empty()) {
      text += ' ';
      text += unit;
    }
    return text;
  }

  std::vector<Problem>& out_;
  std::string prefix_;
};

}  // namespace detail

// All bound violations of a configuration section, every one of them (empty when valid).
// Sections may add cross-field rules in a member
//   void check(const std::string& path, std::vector<Problem>& out) const;
// (path is the section's dotted key path, to prefix the problems it reports).
template <class S>
[[nodiscard]] std::vector<Problem> validate(const S& section, const std::string& prefix = {}) {
  std::vector<Problem> problems;
  detail::BoundsChecker checker(problems, prefix);
  const_cast<S&>(section).describe(checker);
  if constexpr (requires { section.check(prefix, problems); }) section.check(prefix, problems);
  return problems;
}

}  // namespace bodyfollow::config

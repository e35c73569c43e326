#pragma once
// Strict YAML into configuration structs (set-up time only; never on the real-time path).
//
//   auto cfg = bodyfollow::config::load<AppConfig>("config/default.yaml");
//
// Every key describe() lists must be present, no other key may be, every value must have the
// field's type, and every value must pass validate() (bounds and cross-field check() rules).
// All problems are collected and thrown together as one ConfigError, each with its key path
// and line. yaml-cpp stays inside the library: this header only forwards to YamlDocument.
#include <cstddef>
#include <filesystem>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "bodyfollow/config/config_error.hpp"
#include "bodyfollow/core/config_schema.hpp"

namespace bodyfollow::config {

namespace detail {

// A parsed YAML document and the cursor of the section being read. Every read_* looks up one
// key of the current section, checks its type, and on success stores the value and returns
// true; on failure it records a problem and leaves the value alone. Problems accumulate
// until finish().
class YamlDocument {
 public:
  YamlDocument(std::string_view text, std::string source);
  ~YamlDocument();
  YamlDocument(const YamlDocument&) = delete;
  YamlDocument& operator=(const YamlDocument&) = delete;

  // keys: the names the section's describe() lists (for messages when it is not a mapping).
  [[nodiscard]] bool enter_root(std::span<const std::string> keys);
  [[nodiscard]] bool enter_section(std::string_view name, std::span<const std::string> keys);
  void leave_section();  // reports the keys of the section that nothing asked for

  [[nodiscard]] bool read_number(std::string_view name, double& out, std::string_view unit,
                                 double min, double max);
  [[nodiscard]] bool read_integer(std::string_view name, long long& out, std::string_view unit,
                                  long long min, long long max, long long type_min,
                                  long long type_max);
  [[nodiscard]] bool read_flag(std::string_view name, bool& out);
  [[nodiscard]] bool read_choice(std::string_view name, std::span<const std::string_view> names,
                                 std::size_t& index);
  [[nodiscard]] bool read_numbers(std::string_view name, std::span<double> out,
                                  std::string_view unit, double min, double max);
  [[nodiscard]] bool read_text(std::string_view name, std::string& out);

  // Adds the validation problems (skipping fields that already failed to read, giving each
  // the line of its key) and throws ConfigError if there is any problem at all.
  void finish(std::vector<Problem> validation);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Visitor that lists the keys of a section (for "expected a section with keys ..." messages).
class KeyLister {
 public:
  template <class... Rest>
  void number(std::string_view name, Rest&&...) {
    keys.emplace_back(name);
  }
  template <class... Rest>
  void integer(std::string_view name, Rest&&...) {
    keys.emplace_back(name);
  }
  template <class... Rest>
  void flag(std::string_view name, Rest&&...) {
    keys.emplace_back(name);
  }
  template <class... Rest>
  void choice(std::string_view name, Rest&&...) {
    keys.emplace_back(name);
  }
  template <class... Rest>
  void numbers(std::string_view name, Rest&&...) {
    keys.emplace_back(name);
  }
  template <class... Rest>
  void text(std::string_view name, Rest&&...) {
    keys.emplace_back(name);
  }
  template <class... Rest>
  void section(std::string_view name, Rest&&...) {
    keys.emplace_back(name);
  }

  std::vector<std::string> keys;
};

template <class S>
[[nodiscard]] std::vector<std::string> keys_of(S& section) {
  KeyLister lister;
  section.describe(lister);
  return lister.keys;
}

// Visitor that fills a section from a YamlDocument.
class YamlReader {
 public:
  explicit YamlReader(YamlDocument& doc) : doc_(doc) {}

  void number(std::string_view name, double& value, std::string_view unit, double min, double max,
              std::string_view /*doc*/) {
    double x = 0.0;
    if (doc_.read_number(name, x, unit, min, max)) value = x;
  }
  template <class Int>
  void integer(std::string_view name, Int& value, long long min, long long max,
               std::string_view doc) {
    integer(name, value, "", min, max, doc);
  }
  template <class Int>
  void integer(std::string_view name, Int& value, std::string_view unit, long long min,
               long long max, std::string_view /*doc*/) {
    static_assert(std::is_integral_v<Int> && !std::is_same_v<Int, bool>, "use v.flag for bool");
    long long x = 0;
    if (doc_.read_integer(name, x, unit, min, max, type_min<Int>(), type_max<Int>())) {
      value = static_cast<Int>(x);
    }
  }
  void flag(std::string_view name, bool& value, std::string_view /*doc*/) {
    bool x = false;
    if (doc_.read_flag(name, x)) value = x;
  }
  template <class E>
  void choice(std::string_view name, E& value, std::span<const std::string_view> names,
              std::string_view /*doc*/) {
    std::size_t index = 0;
    if (doc_.read_choice(name, names, index)) {
      value = static_cast<E>(static_cast<std::underlying_type_t<E>>(index));
    }
  }
  template <std::size_t N>
  void numbers(std::string_view name, std::array<double, N>& values, std::string_view unit,
               double min, double max, std::string_view /*doc*/) {
    std::array<double, N> x = values;
    if (doc_.read_numbers(name, x, unit, min, max)) values = x;
  }
  void text(std::string_view name, std::string& value, std::string_view /*doc*/) {
    std::string x;
    if (doc_.read_text(name, x)) value = std::move(x);
  }
  template <class S>
  void section(std::string_view name, S& sub, std::string_view /*doc*/) {
    if (doc_.enter_section(name, keys_of(sub))) {
      sub.describe(*this);
      doc_.leave_section();
    }
  }

 private:
  template <class Int>
  static constexpr long long type_min() {
    return static_cast<long long>(std::numeric_limits<Int>::min());
  }
  template <class Int>
  static constexpr long long type_max() {
    if constexpr (std::is_unsigned_v<Int> && sizeof(Int) >= sizeof(long long)) {
      return std::numeric_limits<long long>::max();
    } else {
      return static_cast<long long>(std::numeric_limits<Int>::max());
    }
  }

  YamlDocument& doc_;
};

// The whole text of a file; throws ConfigError ("path: cannot read ...") when it cannot.
[[nodiscard]] std::string read_source_file(const std::filesystem::path& path);

}  // namespace detail

// Reads a section struct from YAML text; source_name is used in messages ("file:line: ...").
// Throws ConfigError listing every problem.
template <class S>
[[nodiscard]] S parse(std::string_view yaml_text, std::string source_name = "<text>") {
  S config{};
  detail::YamlDocument doc(yaml_text, std::move(source_name));
  if (doc.enter_root(detail::keys_of(config))) {
    detail::YamlReader reader(doc);
    config.describe(reader);
    doc.leave_section();
  }
  doc.finish(validate(config));
  return config;
}

// Reads a section struct from a YAML file. Throws ConfigError listing every problem.
template <class S>
[[nodiscard]] S load(const std::filesystem::path& path) {
  return parse<S>(detail::read_source_file(path), path.string());
}

}  // namespace bodyfollow::config

#pragma once
// Helpers for the config tests: edit a known-good YAML text, find a line, collect problems.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "bodyfollow/config/yaml_reader.hpp"

namespace bodyfollow::config::testing {

// `text` with its one occurrence of `from` replaced by `to` (fails the test if not exactly one).
inline std::string with(std::string text, std::string_view from, std::string_view to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "not in the text: " << from;
  if (at == std::string::npos) return text;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "more than once in the text: " << from;
  return text.replace(at, from.size(), to);
}

// 1-based line of the first line of `text` that contains `needle`.
inline int line_of(std::string_view text, std::string_view needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string_view::npos) << "not in the text: " << needle;
  int line = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n' ? 1 : 0;
  return line;
}

// The problems parse<S> throws for `yaml` (fails the test when it does not throw).
template <class S>
std::vector<Problem> problems_of(std::string_view yaml, std::string source = "test.yaml") {
  try {
    (void)parse<S>(yaml, std::move(source));
  } catch (const ConfigError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << yaml;
  return {};
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace bodyfollow::config::testing

// Prints problems readably when an assertion on them fails.
namespace bodyfollow::config {
inline void PrintTo(const Problem& p, std::ostream* os) {
  *os << "{line " << p.line << ", " << p.path << ": " << p.message << "}";
}
}  // namespace bodyfollow::config

#pragma once
// The one exception configuration loading throws: every problem of a file, at once.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bodyfollow/core/config_schema.hpp"

namespace bodyfollow::config {

// "file:line: key.path: message" (line and path left out when unknown), the form compilers
// use, so editors and terminals can jump to the place.
[[nodiscard]] std::string format_problem(std::string_view source, const Problem& problem);

// Thrown by load() and parse() when a configuration has problems. what() names the source
// and lists every problem, one format_problem() line each.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string source, std::vector<Problem> problems);

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::string source_;
  std::vector<Problem> problems_;
};

}  // namespace bodyfollow::config

#include "bodyfollow/config/config_error.hpp"

#include <utility>

namespace bodyfollow::config {

namespace {

std::string describe_all(std::string_view source, const std::vector<Problem>& problems) {
  // Appends only: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string temporaries.
  std::string text = std::to_string(problems.size());
  text += problems.size() == 1 ? " problem in " : " problems in ";
  text += source;
  text += ':';
  for (const Problem& p : problems) {
    text += '\n';
    text += format_problem(source, p);
  }
  return text;
}

}  // namespace

std::string format_problem(std::string_view source, const Problem& problem) {
  std::string text(source);
  if (problem.line > 0) {
    text += ':';
    text += std::to_string(problem.line);
  }
  text += ": ";
  if (!problem.path.empty()) {
    text += problem.path;
    text += ": ";
  }
  text += problem.message;
  return text;
}

ConfigError::ConfigError(std::string source, std::vector<Problem> problems)
    : std::runtime_error(describe_all(source, problems)),
      source_(std::move(source)),
      problems_(std::move(problems)) {}

}  // namespace bodyfollow::config

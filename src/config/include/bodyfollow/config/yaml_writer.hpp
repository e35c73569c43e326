#pragma once
// A configuration as a complete, documented YAML file: every key, with a comment above it
// giving its doc, kind, unit and bounds. What it writes loads back to identical values.
#include <string>

#include "bodyfollow/config/schema.hpp"

namespace bodyfollow::config {

[[nodiscard]] std::string write_yaml(const SchemaField& root);

template <class S>
[[nodiscard]] std::string to_yaml(const S& section) {
  return write_yaml(schema_of(section));
}

}  // namespace bodyfollow::config

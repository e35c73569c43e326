#pragma once
// The configuration reference in Markdown: one table per section, with each key's path,
// kind, unit, default, bounds and description. docs/configuration.md is this text for
// AppConfig{} (`bodyfollow config doc`), and a test keeps it so.
#include <string>

#include "bodyfollow/config/schema.hpp"

namespace bodyfollow::config {

// root holds the defaults (schema_of(S{})).
[[nodiscard]] std::string write_markdown_reference(const SchemaField& root);

template <class S>
[[nodiscard]] std::string markdown_reference(const S& defaults) {
  return write_markdown_reference(schema_of(defaults));
}

}  // namespace bodyfollow::config

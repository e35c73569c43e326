#pragma once
// Small text helpers shared by the YAML writer and the Markdown generator.
#include <string>
#include <string_view>
#include <vector>

#include "bodyfollow/config/schema.hpp"

namespace bodyfollow::config::detail {

// Splits text into lines of at most `width` characters at spaces (a longer word gets its own
// line); explicit newlines in the text are kept.
[[nodiscard]] std::vector<std::string> wrap_words(std::string_view text, std::size_t width);

// A YAML double-quoted scalar holding exactly `text`.
[[nodiscard]] std::string yaml_quoted(std::string_view text);

// A field's value as written after `key: ` (sections: empty).
[[nodiscard]] std::string yaml_value(const SchemaField& field);

}  // namespace bodyfollow::config::detail

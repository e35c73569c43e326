#include "text_layout.hpp"

#include <cstdio>

namespace bodyfollow::config::detail {

std::vector<std::string> wrap_words(std::string_view text, std::size_t width) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view paragraph = text.substr(start, end - start);
    std::string line;
    std::size_t word_start = 0;
    while (word_start < paragraph.size()) {
      if (paragraph[word_start] == ' ') {
        ++word_start;
        continue;
      }
      const std::size_t word_end = std::min(paragraph.find(' ', word_start), paragraph.size());
      const std::string_view word = paragraph.substr(word_start, word_end - word_start);
      if (!line.empty() && line.size() + 1 + word.size() > width) {
        lines.push_back(std::move(line));
        line.clear();
      }
      if (!line.empty()) line += ' ';
      line += word;
      word_start = word_end;
    }
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

std::string yaml_quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char escape[8];
          std::snprintf(escape, sizeof escape, "\\x%02x", static_cast<unsigned char>(c));
          out += escape;
        } else {
          out += c;  // UTF-8 bytes pass through unchanged
        }
    }
  }
  return out + "\"";
}

// A field's value as it stands after `key: ` in YAML (also the Markdown default column).
std::string yaml_value(const SchemaField& field) {
  switch (field.kind) {
    case FieldKind::text:
      return yaml_quoted(field.values.front());
    case FieldKind::numbers: {
      std::string text = "[";
      for (std::size_t i = 0; i < field.values.size(); ++i) {
        text += (i > 0 ? ", " : "") + field.values[i];
      }
      return text + "]";
    }
    case FieldKind::section:
      return "";
    default:
      return field.values.front();
  }
}

}  // namespace bodyfollow::config::detail

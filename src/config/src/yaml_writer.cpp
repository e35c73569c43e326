#include "bodyfollow/config/yaml_writer.hpp"

#include "text_layout.hpp"

namespace bodyfollow::config {

namespace {

constexpr std::size_t kLineWidth = 100;

void write_comment(std::string& out, const std::string& indent, std::string_view text) {
  if (text.empty()) return;
  const std::size_t width = kLineWidth - indent.size() - 2;
  for (const std::string& line : detail::wrap_words(text, width)) {
    out += indent + (line.empty() ? "#" : "# " + line) + "\n";
  }
}

// "integer, Hz, 10 .. 1000": what a reader needs to write a valid value.
std::string summary(const SchemaField& field) {
  if (field.kind == FieldKind::choice) return bounds_text(field);
  std::string text = kind_text(field);
  if (!field.unit.empty()) text += ", " + field.unit;
  if (const std::string bounds = bounds_text(field); !bounds.empty()) text += ", " + bounds;
  return text;
}

void write_section(std::string& out, const SchemaField& section, const std::string& indent) {
  bool first = true;
  for (const SchemaField& field : section.fields) {
    if (!first) out += "\n";
    first = false;
    write_comment(out, indent, field.doc);
    if (field.kind == FieldKind::section) {
      if (field.fields.empty()) {
        out += indent + field.name + ": {}\n";  // a bare "name:" would read as no value
        continue;
      }
      out += indent + field.name + ":\n";
      write_section(out, field, indent + "  ");
      continue;
    }
    write_comment(out, indent, summary(field));
    out += indent + field.name + ": " + detail::yaml_value(field) + "\n";
  }
}

}  // namespace

std::string write_yaml(const SchemaField& root) {
  std::string out =
      "# bodyfollow configuration, written by `bodyfollow config show`.\n"
      "# Every key is required; each is described above it and in docs/configuration.md.\n"
      "# Check a file with `bodyfollow config check FILE`.\n"
      "\n";
  write_section(out, root, "");
  return out;
}

}  // namespace bodyfollow::config

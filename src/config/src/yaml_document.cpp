// The strict YAML reader behind parse()/load(): yaml-cpp is used only in this file.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <limits>
#include <map>
#include <optional>
#include <system_error>
#include <utility>

#include "bodyfollow/config/schema.hpp"
#include "bodyfollow/config/yaml_reader.hpp"

namespace bodyfollow::config::detail {

namespace {

// One key of a YAML mapping, as found in the file.
struct Entry {
  std::string key;
  int line = -1;
  YAML::Node value;
  bool used = false;  // asked for by describe(), or already reported (duplicate)
};

// A mapping being read: its entries and the keys describe() asked for so far.
struct Frame {
  std::string path;
  int line = -1;
  std::vector<Entry> entries;
  std::vector<std::string> asked;
};

int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : -1;
}

// yaml-cpp tags a quoted scalar "!" and a plain one "?".
bool is_quoted(const YAML::Node& node) {
  return node.Tag() == "!";
}

std::string quote(std::string_view text) {
  constexpr std::size_t kMaxShown = 60;
  if (text.size() > kMaxShown) return "\"" + std::string(text.substr(0, kMaxShown)) + "...\"";
  return "\"" + std::string(text) + "\"";
}

std::string describe_node(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return is_quoted(node) ? "the quoted text " + quote(node.Scalar()) : quote(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size()) + (node.size() == 1 ? " item" : " items");
    case YAML::NodeType::Map:
      return "a section (mapping)";
  }
  return "something else";
}

std::string join(std::span<const std::string> items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

std::string with_unit_and_range(std::string what, std::string_view unit, std::string range) {
  if (!unit.empty()) what += " in " + std::string(unit);
  if (range != "any") what += ", " + range;
  return what;
}

// YAML 1.2 core-schema floats: decimal notation, or .inf / .nan in their three spellings.
std::optional<double> parse_double(std::string_view text) {
  bool negative = false;
  std::string_view body = text;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  if (body == ".inf" || body == ".Inf" || body == ".INF") {
    return negative ? -std::numeric_limits<double>::infinity()
                    : std::numeric_limits<double>::infinity();
  }
  if (text == ".nan" || text == ".NaN" || text == ".NAN") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  // from_chars also takes "inf" and "nan", which YAML does not: allow digits and exponents only.
  if (body.empty() || body.find_first_not_of("0123456789.eE+-") != std::string_view::npos) {
    return std::nullopt;
  }
  if (text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

enum class IntegerParse { ok, not_an_integer, too_large };

// YAML 1.2 core-schema decimal integers (no octal or hexadecimal: a leading 0 is decimal).
IntegerParse parse_integer(std::string_view text, long long& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return IntegerParse::not_an_integer;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range) return IntegerParse::too_large;
  if (error != std::errc() || end != text.data() + text.size()) {
    return IntegerParse::not_an_integer;
  }
  return IntegerParse::ok;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::string unknown_key_message(const std::string& key, const std::vector<std::string>& valid) {
  if (valid.empty()) return "unknown key (this section has no keys)";
  const auto closest = std::min_element(
      valid.begin(), valid.end(),
      [&](const auto& a, const auto& b) { return edit_distance(key, a) < edit_distance(key, b); });
  const std::size_t distance = edit_distance(key, *closest);
  if (distance <= 2 && distance < key.size()) {
    return "unknown key (did you mean " + quote(*closest) + "?)";
  }
  return "unknown key (keys here: " + join(valid) + ")";
}

}  // namespace

struct YamlDocument::Impl {
  std::string source;
  std::vector<Problem> problems;
  std::vector<std::string> unread;   // paths whose values were not read (missing or bad)
  std::map<std::string, int> lines;  // key path -> line of the key
  YAML::Node root;
  bool parsed = false;
  std::vector<Frame> frames;

  void report(const std::string& path, int line, std::string message) {
    problems.push_back({path, std::move(message), line});
  }
  void report_unread(const std::string& path, int line, std::string message) {
    report(path, line, std::move(message));
    unread.push_back(path);
  }

  Frame make_frame(std::string path, int line, const YAML::Node& map) {
    Frame frame{std::move(path), line, {}, {}};
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;  // a copy: `it->` yields a temporary pair
      const int key_line = line_of(key);
      if (!key.IsScalar()) {
        report(frame.path, key_line, "a key must be plain text, got " + describe_node(key));
        continue;
      }
      const auto first = std::find_if(frame.entries.begin(), frame.entries.end(),
                                      [&](const Entry& e) { return e.key == key.Scalar(); });
      if (first != frame.entries.end()) {
        report(join_path(frame.path, key.Scalar()), key_line,
               "duplicate key (first given on line " + std::to_string(first->line) + ")");
        continue;
      }
      frame.entries.push_back({key.Scalar(), key_line, it->second});
    }
    return frame;
  }

  // The entry for `name` in the current section, or nullopt after reporting it missing.
  std::optional<Entry> find(std::string_view name, const std::string& expected) {
    Frame& frame = frames.back();
    frame.asked.emplace_back(name);
    const std::string path = join_path(frame.path, name);
    for (Entry& entry : frame.entries) {
      if (entry.key == name) {
        entry.used = true;
        lines[path] = entry.line;
        return entry;
      }
    }
    report_unread(path, frame.line, "missing key (expected " + expected + ")");
    return std::nullopt;
  }

  std::string path_of(std::string_view name) const { return join_path(frames.back().path, name); }

  void type_error(std::string_view name, const Entry& entry, const std::string& expected) {
    report_unread(path_of(name), entry.line,
                  "expected " + expected + ", got " + describe_node(entry.value));
  }

  // True when a validation problem is about a value that was never read (it still holds the
  // default, and the reason it was not read is already reported).
  bool is_unread(const std::string& path) const {
    return std::any_of(unread.begin(), unread.end(), [&](const std::string& u) {
      if (u.empty() || path == u) return true;
      return path.size() > u.size() && path.compare(0, u.size(), u) == 0 &&
             (path[u.size()] == '.' || path[u.size()] == '[');
    });
  }

  // The line of the key at path, or of the closest enclosing key that has one.
  int line_for(std::string path) const {
    while (true) {
      if (const auto it = lines.find(path); it != lines.end()) return it->second;
      const auto cut = path.find_last_of(".[");
      if (path.empty()) return -1;
      path = cut == std::string::npos ? "" : path.substr(0, cut);
    }
  }
};

YamlDocument::YamlDocument(std::string_view text, std::string source)
    : impl_(std::make_unique<Impl>()) {
  impl_->source = std::move(source);
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(std::string(text));
    if (documents.size() > 1) {
      impl_->report(
          "", line_of(documents[1]),
          "the file holds " + std::to_string(documents.size()) + " YAML documents; expected one");
    }
    impl_->root = documents.empty() ? YAML::Node() : documents.front();
    impl_->parsed = true;
  } catch (const YAML::Exception& e) {
    impl_->report("", e.mark.line >= 0 ? e.mark.line + 1 : -1, "YAML syntax error: " + e.msg);
  }
}

YamlDocument::~YamlDocument() = default;

bool YamlDocument::enter_root(std::span<const std::string> keys) {
  if (!impl_->parsed) return false;
  const YAML::Node& root = impl_->root;
  if (!root.IsMap()) {
    impl_->report_unread(
        "", root.IsNull() ? 1 : line_of(root),
        root.IsNull()
            ? "the file is empty; expected a mapping with keys: " + join(keys)
            : "expected a mapping with keys: " + join(keys) + ", got " + describe_node(root));
    return false;
  }
  impl_->lines[""] = line_of(root);
  impl_->frames.push_back(impl_->make_frame("", line_of(root), root));
  return true;
}

bool YamlDocument::enter_section(std::string_view name, std::span<const std::string> keys) {
  const std::string expected = "a section with keys: " + join(keys);
  const std::optional<Entry> entry = impl_->find(name, expected);
  if (!entry) return false;
  if (!entry->value.IsMap()) {
    impl_->type_error(name, *entry, expected);
    return false;
  }
  impl_->frames.push_back(impl_->make_frame(impl_->path_of(name), entry->line, entry->value));
  return true;
}

void YamlDocument::leave_section() {
  const Frame frame = std::move(impl_->frames.back());
  impl_->frames.pop_back();
  for (const Entry& entry : frame.entries) {
    if (!entry.used) {
      impl_->report(join_path(frame.path, entry.key), entry.line,
                    unknown_key_message(entry.key, frame.asked));
    }
  }
}

bool YamlDocument::read_number(std::string_view name, double& out, std::string_view unit,
                               double min, double max) {
  const std::string expected = with_unit_and_range("a number", unit, format_range(min, max));
  const std::optional<Entry> entry = impl_->find(name, expected);
  if (!entry) return false;
  std::optional<double> value;
  if (entry->value.IsScalar() && !is_quoted(entry->value)) {
    value = parse_double(entry->value.Scalar());
  }
  if (!value) {
    impl_->type_error(name, *entry, expected);
    return false;
  }
  out = *value;
  return true;
}

bool YamlDocument::read_integer(std::string_view name, long long& out, std::string_view unit,
                                long long min, long long max, long long type_min,
                                long long type_max) {
  const std::string expected =
      with_unit_and_range("an integer", unit, std::to_string(min) + " .. " + std::to_string(max));
  const std::optional<Entry> entry = impl_->find(name, expected);
  if (!entry) return false;
  if (!entry->value.IsScalar() || is_quoted(entry->value)) {
    impl_->type_error(name, *entry, expected);
    return false;
  }
  const std::string& text = entry->value.Scalar();
  long long value = 0;
  const IntegerParse parsed = parse_integer(text, value);
  if (parsed == IntegerParse::not_an_integer) {
    impl_->type_error(name, *entry, expected);
    return false;
  }
  // Too large for the field's type: report it as the bound it breaks (validate()'s wording).
  const std::string u = unit.empty() ? "" : " " + std::string(unit);
  const bool negative = !text.empty() && text.front() == '-';
  if (parsed == IntegerParse::too_large || value < type_min || value > type_max) {
    impl_->report_unread(impl_->path_of(name), entry->line,
                         negative ? text + u + " is below the minimum " + std::to_string(min) + u
                                  : text + u + " is above the maximum " + std::to_string(max) + u);
    return false;
  }
  out = value;
  return true;
}

bool YamlDocument::read_flag(std::string_view name, bool& out) {
  const std::string expected = "true or false";
  const std::optional<Entry> entry = impl_->find(name, expected);
  if (!entry) return false;
  // YAML 1.2 booleans only: yes/no/on/off are text there, and a typo for a flag is common.
  const YAML::Node& node = entry->value;
  const std::string text = node.IsScalar() && !is_quoted(node) ? node.Scalar() : "";
  if (text == "true" || text == "True" || text == "TRUE") {
    out = true;
  } else if (text == "false" || text == "False" || text == "FALSE") {
    out = false;
  } else {
    impl_->type_error(name, *entry, expected);
    return false;
  }
  return true;
}

bool YamlDocument::read_choice(std::string_view name, std::span<const std::string_view> names,
                               std::size_t& index) {
  std::vector<std::string> valid(names.begin(), names.end());
  const std::string expected = "one of: " + join(valid);
  const std::optional<Entry> entry = impl_->find(name, expected);
  if (!entry) return false;
  if (!entry->value.IsScalar()) {
    impl_->type_error(name, *entry, expected);
    return false;
  }
  const std::string& text = entry->value.Scalar();
  const auto found = std::find(names.begin(), names.end(), text);
  if (found == names.end()) {
    impl_->report_unread(impl_->path_of(name), entry->line,
                         "unknown name " + quote(text) + "; expected " + expected);
    return false;
  }
  index = static_cast<std::size_t>(found - names.begin());
  return true;
}

bool YamlDocument::read_numbers(std::string_view name, std::span<double> out, std::string_view unit,
                                double min, double max) {
  const std::string count = std::to_string(out.size());
  const std::string expected = with_unit_and_range("a list of " + count + " numbers", unit,
                                                   "each " + format_range(min, max));
  const std::optional<Entry> entry = impl_->find(name, expected);
  if (!entry) return false;
  const YAML::Node& list = entry->value;
  if (!list.IsSequence() || list.size() != out.size()) {
    impl_->type_error(name, *entry, expected);
    return false;
  }
  // Read every element that is a number, so bound problems of the others still show.
  const std::string path = impl_->path_of(name);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const YAML::Node element = list[i];
    const std::string element_path = path + "[" + std::to_string(i) + "]";
    const int line = line_of(element) > 0 ? line_of(element) : entry->line;
    impl_->lines[element_path] = line;
    std::optional<double> value;
    if (element.IsScalar() && !is_quoted(element)) value = parse_double(element.Scalar());
    if (value) {
      out[i] = *value;
    } else {
      impl_->report_unread(element_path, line, "expected a number, got " + describe_node(element));
    }
  }
  return true;
}

bool YamlDocument::read_text(std::string_view name, std::string& out) {
  const std::string expected = "text";
  const std::optional<Entry> entry = impl_->find(name, expected);
  if (!entry) return false;
  if (!entry->value.IsScalar()) {
    impl_->type_error(name, *entry, expected);
    return false;
  }
  out = entry->value.Scalar();
  return true;
}

void YamlDocument::finish(std::vector<Problem> validation) {
  for (Problem& problem : validation) {
    if (impl_->is_unread(problem.path)) continue;
    if (problem.line < 0) problem.line = impl_->line_for(problem.path);
    impl_->problems.push_back(std::move(problem));
  }
  if (impl_->problems.empty()) return;
  // File order reads best; problems without a line go last.
  std::stable_sort(impl_->problems.begin(), impl_->problems.end(),
                   [](const Problem& a, const Problem& b) {
                     return (a.line < 0 ? INT_MAX : a.line) < (b.line < 0 ? INT_MAX : b.line);
                   });
  throw ConfigError(impl_->source, std::move(impl_->problems));
}

}  // namespace bodyfollow::config::detail

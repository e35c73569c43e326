#include "bodyfollow/config/schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace bodyfollow::config {

std::string format_double(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);  // shortest exact form
  std::string text(buffer, result.ptr);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string format_range(double min, double max) {
  const bool has_min = min > -std::numeric_limits<double>::infinity();
  const bool has_max = max < std::numeric_limits<double>::infinity();
  if (has_min && has_max) return format_double(min) + " .. " + format_double(max);
  if (has_min) return ">= " + format_double(min);
  if (has_max) return "<= " + format_double(max);
  return "any";
}

namespace {

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += separator;
    text += items[i];
  }
  return text;
}

void collect_differences(const SchemaField& a, const SchemaField& b,
                         std::vector<std::string>& out) {
  if (a.kind == FieldKind::section) {
    for (std::size_t i = 0; i < a.fields.size() && i < b.fields.size(); ++i) {
      collect_differences(a.fields[i], b.fields[i], out);
    }
    return;
  }
  // Numbers by value, not by their text, so this does not trust the formatter it checks.
  const auto same_number = [](double x, double y) {
    return x == y || (std::isnan(x) && std::isnan(y));
  };
  const bool numbers_differ =
      a.numbers.size() != b.numbers.size() ||
      !std::equal(a.numbers.begin(), a.numbers.end(), b.numbers.begin(), same_number);
  if (numbers_differ || a.values != b.values) {
    out.push_back(a.path + ": " + join(a.values, ", ") + " vs " + join(b.values, ", "));
  }
}

}  // namespace

std::string kind_text(const SchemaField& field) {
  switch (field.kind) {
    case FieldKind::number:
      return "number";
    case FieldKind::integer:
      return "integer";
    case FieldKind::flag:
      return "true/false";
    case FieldKind::choice:
      return "choice";
    case FieldKind::numbers:
      return std::to_string(field.values.size()) + " numbers";
    case FieldKind::text:
      return "text";
    case FieldKind::section:
      return "section";
  }
  return "?";
}

std::string bounds_text(const SchemaField& field) {
  switch (field.kind) {
    case FieldKind::number:
      return format_range(field.min, field.max);
    case FieldKind::integer:
      return std::to_string(field.integer_min) + " .. " + std::to_string(field.integer_max);
    case FieldKind::numbers:
      return "each " + format_range(field.min, field.max);
    case FieldKind::choice:
      return "one of: " + join(field.choices, ", ");
    case FieldKind::text:
      return "not empty";
    case FieldKind::flag:
    case FieldKind::section:
      return "";
  }
  return "";
}

std::vector<std::string> differences(const SchemaField& a, const SchemaField& b) {
  std::vector<std::string> out;
  collect_differences(a, b, out);
  return out;
}

namespace detail {

SchemaField& SchemaBuilder::add(FieldKind kind, std::string_view name, std::string_view doc) {
  SchemaField& field = section_.fields.emplace_back();
  field.kind = kind;
  field.name = std::string(name);
  field.path = section_.path.empty() ? field.name : section_.path + "." + field.name;
  field.doc = std::string(doc);
  return field;
}

void SchemaBuilder::number(std::string_view name, const double& value, std::string_view unit,
                           double min, double max, std::string_view doc) {
  SchemaField& field = add(FieldKind::number, name, doc);
  field.unit = std::string(unit);
  field.min = min;
  field.max = max;
  field.values = {format_double(value)};
  field.numbers = {value};
}

void SchemaBuilder::add_integer(std::string_view name, std::string value, std::string_view unit,
                                long long min, long long max, std::string_view doc) {
  SchemaField& field = add(FieldKind::integer, name, doc);
  field.unit = std::string(unit);
  field.integer_min = min;
  field.integer_max = max;
  field.values = {std::move(value)};
}

void SchemaBuilder::flag(std::string_view name, const bool& value, std::string_view doc) {
  add(FieldKind::flag, name, doc).values = {value ? "true" : "false"};
}

void SchemaBuilder::add_choice(std::string_view name, std::size_t index,
                               std::span<const std::string_view> names, std::string_view doc) {
  SchemaField& field = add(FieldKind::choice, name, doc);
  for (std::string_view n : names) field.choices.emplace_back(n);
  // An index without a name is a bug in the struct; write it so that loading it fails loudly.
  field.values = {index < names.size() ? std::string(names[index])
                                       : "<no name for value " + std::to_string(index) + ">"};
}

void SchemaBuilder::add_numbers(std::string_view name, std::span<const double> values,
                                std::string_view unit, double min, double max,
                                std::string_view doc) {
  SchemaField& field = add(FieldKind::numbers, name, doc);
  field.unit = std::string(unit);
  field.min = min;
  field.max = max;
  for (double x : values) field.values.push_back(format_double(x));
  field.numbers.assign(values.begin(), values.end());
}

void SchemaBuilder::text(std::string_view name, const std::string& value, std::string_view doc) {
  add(FieldKind::text, name, doc).values = {value};
}

}  // namespace detail

}  // namespace bodyfollow::config

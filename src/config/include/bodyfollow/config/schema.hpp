#pragma once
// A configuration's description as data: the tree describe() lists, with each field's
// current value written as YAML text. The YAML writer and the reference-doc generator are
// plain functions over this tree, so they need no templates and cannot disagree.
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "bodyfollow/core/config_schema.hpp"

namespace bodyfollow::config {

enum class FieldKind { number, integer, flag, choice, numbers, text, section };

struct SchemaField {
  FieldKind kind = FieldKind::section;
  std::string name;  // key in its section ("" for the root)
  std::string path;  // dotted key path from the root
  std::string doc;
  std::string unit;  // number, numbers, integer ("" when unitless)
  double min = 0.0;  // number, numbers: inclusive bounds
  double max = 0.0;
  long long integer_min = 0;  // integer: inclusive bounds
  long long integer_max = 0;
  std::vector<std::string> choices;  // choice: the valid names
  std::vector<std::string> values;   // one YAML scalar per value (numbers: N); text unquoted
  std::vector<double> numbers;       // number, numbers: the exact values (for differences())
  std::vector<SchemaField> fields;   // section: its keys, in describe() order
};

// Shortest decimal text that reads back to exactly x; integral values keep a ".0" so the
// text still reads as a number, not an integer. Non-finite values use YAML's .inf / .nan.
[[nodiscard]] std::string format_double(double x);
// The bounds as text: "10 .. 1000", ">= 0", "<= 5", or "any" when both are infinite.
[[nodiscard]] std::string format_range(double min, double max);
// The field's kind as a reader sees it: "number", "integer", "true/false", "3 numbers", ...
[[nodiscard]] std::string kind_text(const SchemaField& field);
// The field's allowed values: "10 .. 1000", "one of: a, b", "not empty", "" for flags.
[[nodiscard]] std::string bounds_text(const SchemaField& field);
// One line each "path: a vs b" where two trees of the same struct type hold different values.
[[nodiscard]] std::vector<std::string> differences(const SchemaField& a, const SchemaField& b);

namespace detail {

// Visitor that records describe() into a SchemaField tree.
class SchemaBuilder {
 public:
  explicit SchemaBuilder(SchemaField& section) : section_(section) {}

  void number(std::string_view name, const double& value, std::string_view unit, double min,
              double max, std::string_view doc);
  template <class Int>
  void integer(std::string_view name, const Int& value, long long min, long long max,
               std::string_view doc) {
    integer(name, value, "", min, max, doc);
  }
  template <class Int>
  void integer(std::string_view name, const Int& value, std::string_view unit, long long min,
               long long max, std::string_view doc) {
    static_assert(std::is_integral_v<Int> && !std::is_same_v<Int, bool>, "use v.flag for bool");
    add_integer(name, std::to_string(value), unit, min, max, doc);
  }
  void flag(std::string_view name, const bool& value, std::string_view doc);
  template <class E>
  void choice(std::string_view name, const E& value, std::span<const std::string_view> names,
              std::string_view doc) {
    add_choice(name, static_cast<std::size_t>(value), names, doc);
  }
  template <std::size_t N>
  void numbers(std::string_view name, const std::array<double, N>& values, std::string_view unit,
               double min, double max, std::string_view doc) {
    add_numbers(name, values, unit, min, max, doc);
  }
  void text(std::string_view name, const std::string& value, std::string_view doc);
  template <class S>
  void section(std::string_view name, const S& sub, std::string_view doc) {
    SchemaBuilder inner(add(FieldKind::section, name, doc));
    const_cast<S&>(sub).describe(inner);  // describe() is non-const by design; we only read.
  }

 private:
  SchemaField& add(FieldKind kind, std::string_view name, std::string_view doc);
  void add_integer(std::string_view name, std::string value, std::string_view unit, long long min,
                   long long max, std::string_view doc);
  void add_choice(std::string_view name, std::size_t index, std::span<const std::string_view> names,
                  std::string_view doc);
  void add_numbers(std::string_view name, std::span<const double> values, std::string_view unit,
                   double min, double max, std::string_view doc);

  SchemaField& section_;
};

}  // namespace detail

// The description of a configuration section, holding its current values.
template <class S>
[[nodiscard]] SchemaField schema_of(const S& section) {
  SchemaField root;
  detail::SchemaBuilder builder(root);
  const_cast<S&>(section).describe(builder);  // describe() is non-const by design; we only read.
  return root;
}

// Every field where a and b differ, as "path: a vs b" (empty when equal). Compares numbers
// exactly and everything else by its YAML text, so it needs no operator== on the structs.
template <class S>
[[nodiscard]] std::vector<std::string> differences(const S& a, const S& b) {
  return differences(schema_of(a), schema_of(b));
}

}  // namespace bodyfollow::config

#pragma once
// TickRecords as a flat table: the field list (`bodyfollow log schema`), CSV export
// (`bodyfollow log csv`, one row per tick, one column per field) and named field values for
// the replay comparison. Column names are the dotted field paths of tick_fields.hpp, in
// payload order; docs/measures.md explains them.
#include <cstddef>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "bodyfollow/core/controller.hpp"
#include "bodyfollow/eval/tick_record.hpp"

namespace bodyfollow::eval {

struct FieldInfo {
  std::string name;    // dotted path, e.g. "result.commands.base.vx"
  std::string type;    // f64, bool, u8, i32, or "enum: name0/name1/..."
  std::size_t offset;  // byte offset in the payload (after the 2-byte version: 2)
};
[[nodiscard]] std::vector<FieldInfo> tick_schema();
// The field list as Markdown (docs/log_schema.md is this text; a test keeps it so).
[[nodiscard]] std::string tick_schema_markdown();

// Header row, then one row per record. Doubles print with 17 significant digits (they read
// back to the same bits); NaN and infinities as NaN, Inf, -Inf; enums by name.
void write_csv(std::ostream& out, const std::vector<TickRecord>& records);

// (field path, value as text) of every field of a step result, prefixed "result.".
[[nodiscard]] std::vector<std::pair<std::string, std::string>> named_values(
    const core::StepResult& result);

}  // namespace bodyfollow::eval

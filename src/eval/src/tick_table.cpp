#include "bodyfollow/eval/tick_table.hpp"

#include <cmath>
#include <cstdio>

#include "tick_fields.hpp"

namespace bodyfollow::eval {
namespace detail {
namespace {

template <class T>
std::string type_name() {
  if constexpr (std::is_same_v<T, double>) {
    return "f64";
  } else if constexpr (std::is_same_v<T, bool>) {
    return "bool";
  } else if constexpr (std::is_enum_v<T>) {
    std::string s = "enum:";
    for (int i = 0; i <= enum_max<T>(); ++i) {
      s += i == 0 ? " " : "|";
      s += enum_name(static_cast<T>(i));
    }
    return s;
  } else if constexpr (sizeof(T) == 1) {
    return "u8";
  } else {
    return "i32";
  }
}

template <class T>
std::size_t wire(const T&) {
  if constexpr (std::is_same_v<T, double>) return 8;
  if constexpr (std::is_same_v<T, bool> || std::is_enum_v<T>) return 1;
  return sizeof(T);
}

void append_value(std::string& out, double x) {
  if (std::isnan(x)) {
    out += "NaN";
  } else if (std::isinf(x)) {
    out += x > 0 ? "Inf" : "-Inf";
  } else {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    out += buf;
  }
}
template <class T>
void append_value(std::string& out, const T& x) {
  if constexpr (std::is_same_v<T, bool>) {
    out += x ? '1' : '0';
  } else if constexpr (std::is_enum_v<T>) {
    out += enum_name(x);
  } else {
    out += std::to_string(static_cast<long long>(x));
  }
}

class SchemaLister : public NamedWalker<SchemaLister> {
 public:
  template <class T>
  void scalar(T& x) {
    out.push_back({path(), type_name<T>(), offset});
    offset += wire(x);
  }
  std::vector<FieldInfo> out;
  std::size_t offset = 2;
};

// Appends values separated by commas (no names: a row).
class RowWriter : public NamelessWalker<RowWriter> {
 public:
  explicit RowWriter(std::string& out) : out_(out) {}
  template <class T>
  void scalar(T& x) {
    if (!first_) out_ += ',';
    first_ = false;
    append_value(out_, x);
  }

 private:
  std::string& out_;
  bool first_ = true;
};

class ValueNamer : public NamedWalker<ValueNamer> {
 public:
  template <class T>
  void scalar(T& x) {
    std::string v;
    append_value(v, x);
    out.emplace_back(path(), std::move(v));
  }
  std::vector<std::pair<std::string, std::string>> out;
};

}  // namespace
}  // namespace detail

std::vector<FieldInfo> tick_schema() {
  TickRecord r;
  detail::SchemaLister lister;
  detail::fields(lister, r);
  return std::move(lister.out);
}

void write_csv(std::ostream& out, const std::vector<TickRecord>& records) {
  std::string line;
  for (const FieldInfo& f : tick_schema()) {
    if (!line.empty()) line += ',';
    line += f.name;
  }
  out << line << '\n';
  for (const TickRecord& r : records) {
    line.clear();
    detail::RowWriter row(line);
    detail::fields(row, const_cast<TickRecord&>(r));  // reads only
    out << line << '\n';
  }
}

std::vector<std::pair<std::string, std::string>> named_values(const core::StepResult& result) {
  detail::ValueNamer namer;
  namer.item("result", const_cast<core::StepResult&>(result));  // reads only
  return std::move(namer.out);
}

}  // namespace bodyfollow::eval

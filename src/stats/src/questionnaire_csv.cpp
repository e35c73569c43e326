#include "bodyfollow/stats/questionnaire_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <string_view>
#include <utility>

namespace bodyfollow::stats {

namespace {

constexpr std::string_view kLikertColumns[] = {"ease_of_use", "ease_of_learning", "confidence",
                                               "preference"};

std::string weight_column(TlxSubscale s) {
  return "w_" + std::string(to_string(s));
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

std::string format_message(const std::string& source, std::size_t row, const std::string& column,
                           const std::string& message) {
  std::string text = source;
  text += ':';
  text += std::to_string(row);
  text += ": ";
  if (!column.empty()) {
    text += "column '";
    text += column;
    text += "': ";
  }
  text += message;
  return text;
}

// Reads one file's rows against its header.
class Reader {
 public:
  Reader(const std::string& source, const QuestionnaireOptions& options)
      : source_(source), options_(options) {}

  void header(std::string_view line, std::size_t row) {
    const std::vector<std::string_view> names = split(line);
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string name(names[i]);
      if (name.empty()) fail(row, "", "column " + std::to_string(i + 1) + " has no name");
      if (!is_known(name)) fail(row, name, "unknown column (layout: docs/statistics.md)");
      if (!columns_.emplace(name, i).second) fail(row, name, "column given twice");
    }
    for (const std::string& required : required_columns())
      if (!columns_.contains(required)) fail(row, required, "missing column in the header");
    std::size_t weights = 0;
    for (TlxSubscale s : all_tlx_subscales()) weights += columns_.contains(weight_column(s));
    if (weights != 0 && weights != kTlxSubscales)
      for (TlxSubscale s : all_tlx_subscales())
        if (!columns_.contains(weight_column(s)))
          fail(row, weight_column(s),
               "missing column in the header: give all six w_* weight columns or none");
    own_weights_ = weights == kTlxSubscales;
    width_ = names.size();
  }

  QuestionnaireResponse record(std::string_view line, std::size_t row) {
    fields_ = split(line);
    if (fields_.size() != width_)
      fail(row, "",
           std::to_string(fields_.size()) + " fields, the header has " + std::to_string(width_));
    QuestionnaireResponse r;
    r.row = row;
    r.participant = text(row, "participant");
    r.condition = text(row, "condition");
    for (std::size_t i = 0; i < kTlxSubscales; ++i) {
      const std::string column(to_string(all_tlx_subscales()[i]));
      const double v = number(row, column);
      if (!(v >= 0.0 && v <= 100.0))
        fail(row, column, "rating " + std::string(field(row, column)) + " is outside 0..100");
      r.tlx.values[i] = v;
    }
    int* likert[] = {&r.ease_of_use, &r.ease_of_learning, &r.confidence, &r.preference};
    for (std::size_t i = 0; i < std::size(kLikertColumns); ++i) {
      const std::string column(kLikertColumns[i]);
      *likert[i] = integer(row, column, options_.likert.lowest, options_.likert.highest);
    }
    r.own_weights = own_weights_;
    r.weights = options_.default_weights;
    if (own_weights_) {
      int total = 0;
      for (std::size_t i = 0; i < kTlxSubscales; ++i) {
        r.weights.tallies[i] = integer(row, weight_column(all_tlx_subscales()[i]), 0, 5);
        total += r.weights.tallies[i];
      }
      if (total != 15)
        fail(row, "w_mental..w_frustration",
             "weights sum to " + std::to_string(total) + ", must be 15");
    }
    const auto key = std::make_pair(r.participant, r.condition);
    const auto [it, fresh] = seen_.emplace(key, row);
    if (!fresh)
      fail(row, "participant",
           "participant '" + r.participant + "' with condition '" + r.condition +
               "' is already given in row " + std::to_string(it->second));
    return r;
  }

  [[noreturn]] void fail(std::size_t row, const std::string& column,
                         const std::string& message) const {
    throw QuestionnaireError(source_, row, column, message);
  }

 private:
  static std::vector<std::string> required_columns() {
    std::vector<std::string> names{"participant", "condition"};
    for (TlxSubscale s : all_tlx_subscales()) names.emplace_back(to_string(s));
    for (std::string_view c : kLikertColumns) names.emplace_back(c);
    return names;
  }

  static bool is_known(const std::string& name) {
    for (const std::string& r : required_columns())
      if (r == name) return true;
    for (TlxSubscale s : all_tlx_subscales())
      if (weight_column(s) == name) return true;
    return false;
  }

  std::string_view field(std::size_t row, const std::string& column) const {
    const std::string_view v = fields_[columns_.at(column)];
    if (v.empty()) fail(row, column, "empty value");
    return v;
  }

  std::string text(std::size_t row, const std::string& column) const {
    const std::string_view v = field(row, column);
    if (v.find('"') != std::string_view::npos) fail(row, column, "quoted values are not supported");
    return std::string(v);
  }

  double number(std::size_t row, const std::string& column) const {
    const std::string_view v = field(row, column);
    double out = 0.0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    if (ec != std::errc() || end != v.data() + v.size() || !std::isfinite(out))
      fail(row, column, "'" + std::string(v) + "' is not a number");
    return out;
  }

  int integer(std::size_t row, const std::string& column, int lowest, int highest) const {
    const std::string_view v = field(row, column);
    int out = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    if (ec != std::errc() || end != v.data() + v.size())
      fail(row, column, "'" + std::string(v) + "' is not a whole number");
    if (out < lowest || out > highest)
      fail(row, column,
           "score " + std::to_string(out) + " is outside " + std::to_string(lowest) + ".." +
               std::to_string(highest));
    return out;
  }

  const std::string& source_;
  const QuestionnaireOptions& options_;
  std::map<std::string, std::size_t> columns_;
  std::map<std::pair<std::string, std::string>, std::size_t> seen_;
  std::vector<std::string_view> fields_;
  std::size_t width_ = 0;
  bool own_weights_ = false;
};

bool skipped(std::string_view line) {
  const std::string_view t = trim(line);
  return t.empty() || t.front() == '#';
}

}  // namespace

double QuestionnaireResponse::raw_tlx() const {
  return stats::raw_tlx(tlx);
}

double QuestionnaireResponse::weighted_tlx() const {
  return stats::weighted_tlx(tlx, weights);
}

QuestionnaireError::QuestionnaireError(std::string source, std::size_t row, std::string column,
                                       const std::string& message)
    : std::runtime_error(format_message(source, row, column, message)),
      source_(std::move(source)),
      row_(row),
      column_(std::move(column)) {}

std::vector<QuestionnaireResponse> parse_questionnaire(std::istream& in, const std::string& source,
                                                       const QuestionnaireOptions& options) {
  try {
    validate(options.default_weights);
  } catch (const std::invalid_argument& e) {
    throw QuestionnaireError(source, 0, "", std::string("default weights: ") + e.what());
  }
  Reader reader(source, options);
  std::vector<QuestionnaireResponse> rows;
  std::string line;
  std::size_t row = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++row;
    if (skipped(line)) continue;
    if (!have_header) {
      reader.header(line, row);
      have_header = true;
    } else {
      rows.push_back(reader.record(line, row));
    }
  }
  if (!have_header) reader.fail(row, "", "no header line");
  return rows;
}

std::vector<QuestionnaireResponse> read_questionnaire(const std::filesystem::path& file,
                                                      const QuestionnaireOptions& options) {
  std::ifstream in(file);
  if (!in) throw QuestionnaireError(file.string(), 0, "", "cannot open the file");
  return parse_questionnaire(in, file.string(), options);
}

}  // namespace bodyfollow::stats

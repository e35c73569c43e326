#include "reference_values.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace bodyfollow::stats::testing {

namespace {

std::string path_of(const std::string& relative) {
  return std::string(BODYFOLLOW_SOURCE_DIR) + "/tests/stats/" + relative;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(field);
  return out;
}

std::map<std::string, double> load_reference() {
  std::ifstream in(path_of("reference/reference_values.csv"));
  if (!in) throw std::runtime_error("cannot open reference_values.csv");
  std::map<std::string, double> values;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line == "key,value") continue;
    const auto fields = split(line);
    if (fields.size() != 2) throw std::runtime_error("bad reference line: " + line);
    values[fields[0]] = std::stod(fields[1]);
  }
  return values;
}

}  // namespace

double relative_tolerance() {
  static const double tolerance = [] {
    const char* text = std::getenv("BODYFOLLOW_STATS_TOLERANCE");
    return text != nullptr ? std::stod(text) : 1e-6;
  }();
  return tolerance;
}

double reference(const std::string& key) {
  static const std::map<std::string, double> values = load_reference();
  const auto it = values.find(key);
  if (it == values.end()) throw std::runtime_error("no reference value '" + key + "'");
  return it->second;
}

DataFile::DataFile(const std::string& name) {
  std::ifstream in(path_of("data/" + name));
  if (!in) throw std::runtime_error("cannot open data file " + name);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = split(line);
    if (fields.size() != header.size()) throw std::runtime_error("ragged row in " + name);
    for (std::size_t i = 0; i < header.size(); ++i) columns_[header[i]].push_back(fields[i]);
  }
}

const std::vector<std::string>& DataFile::text(const std::string& column) const {
  return columns_.at(column);
}

std::vector<double> DataFile::numbers(const std::string& column) const {
  std::vector<double> out;
  for (const std::string& s : text(column)) out.push_back(std::stod(s));
  return out;
}

std::vector<double> DataFile::numbers_where(const std::string& column,
                                            const std::string& key_column,
                                            const std::string& key) const {
  const std::vector<std::string>& keys = text(key_column);
  const std::vector<double> all = numbers(column);
  std::vector<double> out;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (keys[i] == key) out.push_back(all[i]);
  return out;
}

}  // namespace bodyfollow::stats::testing

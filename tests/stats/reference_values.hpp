#pragma once
// Test support: the R reference values (reference/reference_values.csv, written by
// reference/make_reference.R) and the golden datasets' columns (data/*.csv).
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace bodyfollow::stats::testing {

// Golden tolerance: relative, |actual - expected| <= 1e-6 |expected| (docs/statistics.md).
// BODYFOLLOW_STATS_TOLERANCE overrides it, e.g. 1e-15 to print every difference.
[[nodiscard]] double relative_tolerance();

// Value of key in reference_values.csv; a missing key fails the calling test (throws).
[[nodiscard]] double reference(const std::string& key);

// A CSV of tests/stats/data/ as named columns of text.
class DataFile {
 public:
  explicit DataFile(const std::string& name);
  [[nodiscard]] std::vector<double> numbers(const std::string& column) const;
  [[nodiscard]] const std::vector<std::string>& text(const std::string& column) const;
  // Numbers of `column` on the rows where `key_column` equals `key`.
  [[nodiscard]] std::vector<double> numbers_where(const std::string& column,
                                                  const std::string& key_column,
                                                  const std::string& key) const;

 private:
  std::map<std::string, std::vector<std::string>> columns_;
};

}  // namespace bodyfollow::stats::testing

// EXPECT that actual is within the golden tolerance of the reference value `key`.
#define EXPECT_MATCHES_R(actual, key)                                                      \
  do {                                                                                     \
    const double expected_ = ::bodyfollow::stats::testing::reference(key);                 \
    EXPECT_NEAR((actual), expected_,                                                       \
                ::bodyfollow::stats::testing::relative_tolerance() * std::fabs(expected_)) \
        << "reference key " << (key);                                                      \
  } while (false)

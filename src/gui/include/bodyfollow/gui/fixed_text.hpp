#pragma once
// A short text stored inline (no heap), so snapshots holding it copy without allocating.
#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>

namespace bodyfollow::gui {

template <std::size_t N>
struct FixedText {
  static_assert(N >= 2);
  std::array<char, N> chars{};  // always null-terminated

  FixedText() = default;
  explicit FixedText(std::string_view text) { assign(text); }
  FixedText& operator=(std::string_view text) noexcept {
    assign(text);
    return *this;
  }

  // Copies text, truncated to N - 1 characters (a display line, not data).
  void assign(std::string_view text) noexcept {
    const std::size_t n = std::min(text.size(), N - 1);
    std::copy_n(text.data(), n, chars.data());
    chars[n] = '\0';
  }
  [[nodiscard]] std::string_view view() const noexcept { return std::string_view(chars.data()); }
  [[nodiscard]] const char* c_str() const noexcept { return chars.data(); }
  [[nodiscard]] bool empty() const noexcept { return chars[0] == '\0'; }
};

}  // namespace bodyfollow::gui

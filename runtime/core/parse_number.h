#pragma once
// Strict number parsing for command lines: the whole text must be the number, and floating
// values must be finite (so "nan" and "inf" are refused like any other typo).

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <type_traits>

namespace tarn {

template <typename T>
std::optional<T> parse_number(const std::string& text) {
  T value{};
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) return std::nullopt;
  }
  return value;
}

}  // namespace tarn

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

// "WxH" (like 1280x720) as width and height, each in [16, 8192] pixels.
struct PixelSize {
  int width = 0;
  int height = 0;
};
inline std::optional<PixelSize> parse_pixel_size(const std::string& text) {
  const size_t x = text.find('x');
  if (x == std::string::npos) return std::nullopt;
  auto w = parse_number<int>(text.substr(0, x));
  auto h = parse_number<int>(text.substr(x + 1));
  if (!w || !h || *w < 16 || *h < 16 || *w > 8192 || *h > 8192) return std::nullopt;
  return PixelSize{*w, *h};
}

}  // namespace tarn

#pragma once
// Screenshots as PNG through OpenImageIO, written to a temporary file and renamed, so a
// reader never sees half an image.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/error.h"

namespace tarn::render {

// `rgb` is width*height*3 bytes, top row first.
Status write_png_rgb8(const std::filesystem::path& path, int width, int height,
                      const std::vector<uint8_t>& rgb);

}  // namespace tarn::render

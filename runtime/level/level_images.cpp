#include "level/level_images.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <optional>

#include <OpenImageIO/imageio.h>

#include "level/level_io.h"

namespace tarn {

namespace fs = std::filesystem;

namespace {

// libpng prints "libpng error: ..." straight to stderr before OpenImageIO reports the same
// failure as an error string; the one-line error contract needs that noise kept off the
// terminal, so stderr points at /dev/null while an image is decoded. (Loading is not
// concurrent with other output that matters.)
class QuietStderr {
 public:
  QuietStderr() : saved_(::dup(STDERR_FILENO)) {
    const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null_fd >= 0) {
      std::fflush(stderr);
      ::dup2(null_fd, STDERR_FILENO);
    }
    if (null_fd >= 0) ::close(null_fd);
  }
  ~QuietStderr() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_;
};

// OIIO messages can span lines; the contract is one line per error.
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ')
    text.pop_back();
  return text.empty() ? "unknown image error" : text;
}

std::optional<SampleFormat> sample_format_of(OIIO::TypeDesc type) {
  if (type == OIIO::TypeDesc::UINT8) return SampleFormat::kUint8;
  if (type == OIIO::TypeDesc::UINT16) return SampleFormat::kUint16;
  if (type == OIIO::TypeDesc::HALF) return SampleFormat::kHalf;
  if (type == OIIO::TypeDesc::FLOAT) return SampleFormat::kFloat;
  return std::nullopt;
}

OIIO::TypeDesc type_of(SampleFormat format) {
  switch (format) {
    case SampleFormat::kUint8:
      return OIIO::TypeDesc::UINT8;
    case SampleFormat::kUint16:
      return OIIO::TypeDesc::UINT16;
    case SampleFormat::kHalf:
      return OIIO::TypeDesc::HALF;
    case SampleFormat::kFloat:
      return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::FLOAT;
}

// Opens the image and checks its header; nothing is allocated for pixels yet.
Result<std::unique_ptr<OIIO::ImageInput>> open_checked(const fs::path& path,
                                                       const std::string& shown) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return Error{shown, "file", "not found"};
  if (fs::is_directory(path, ec)) return Error{shown, "file", "is a folder, not an image"};
  // A FIFO or device would block the reader: only plain files are opened.
  if (!fs::is_regular_file(path, ec)) return Error{shown, "file", "is not a regular file"};
  if (fs::file_size(path, ec) == 0) return Error{shown, "file", "is empty"};
  std::unique_ptr<OIIO::ImageInput> in;
  {
    QuietStderr quiet;
    in = OIIO::ImageInput::open(path.string());
  }
  if (!in) return Error{shown, "image", one_line(OIIO::geterror())};
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.depth != 1) return Error{shown, "image", "volume images are not supported"};
  if (spec.width > kMaxImageSide || spec.height > kMaxImageSide) {
    return Error{shown, "image size",
                 std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                     " is over the limit of " + std::to_string(kMaxImageSide) + " per side"};
  }
  if (spec.width < kMinImageSide || spec.height < kMinImageSide) {
    return Error{shown, "image size",
                 std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                     " is too small (at least " + std::to_string(kMinImageSide) + " per side)"};
  }
  return Result<std::unique_ptr<OIIO::ImageInput>>(std::move(in));
}

Status write_image(const fs::path& temp, const std::string& final_name, OIIO::ImageSpec spec,
                   OIIO::TypeDesc data_type, const void* data) {
  // The format comes from the final name; the temporary name may not carry a known extension.
  auto out = OIIO::ImageOutput::create(final_name);
  if (!out) return Error{final_name, "image", one_line(OIIO::geterror())};
  // The OpenEXR and TIFF writers stamp the current time into their headers unless given a
  // date; a fixed one keeps saves byte-for-byte repeatable. (PNG writes no date by itself.)
  const std::string format = out->format_name();
  if (format == "openexr" || format == "tiff") spec.attribute("DateTime", "1970:01:01 00:00:00");
  if (!out->open(temp.string(), spec))
    return Error{temp.string(), "image", one_line(out->geterror())};
  if (!out->write_image(data_type, data)) {
    return Error{temp.string(), "image", one_line(out->geterror())};
  }
  if (!out->close()) return Error{temp.string(), "image", one_line(out->geterror())};
  return Ok{};
}

}  // namespace

Result<Heightmap> read_heightmap(const fs::path& path, const std::string& shown) {
  auto opened = open_checked(path, shown);
  if (!opened) return opened.error();
  auto& in = *opened;
  const OIIO::ImageSpec spec = in->spec();
  const auto format = sample_format_of(spec.format);
  if (!format) {
    return Error{shown, "pixel format",
                 std::string(spec.format.c_str()) +
                     " is not supported (use 8/16-bit integer, half or float samples)"};
  }
  Heightmap map;
  map.width = spec.width;
  map.height = spec.height;
  map.format = *format;
  map.values.resize(static_cast<size_t>(spec.width) * spec.height);
  bool read = false;
  {
    QuietStderr quiet;
    read = in->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, map.values.data());
  }
  if (!read) {
    return Error{shown, "pixels", one_line(in->geterror())};
  }
  return map;
}

Result<WaterMask> read_water_mask(const fs::path& path, const std::string& shown) {
  auto opened = open_checked(path, shown);
  if (!opened) return opened.error();
  auto& in = *opened;
  const OIIO::ImageSpec spec = in->spec();
  if (spec.nchannels != 1 || spec.format != OIIO::TypeDesc::UINT16) {
    return Error{shown, "pixel format",
                 "the water mask must be a single-channel 16-bit image, this one has " +
                     std::to_string(spec.nchannels) + " channel(s) of " + spec.format.c_str()};
  }
  WaterMask mask;
  mask.width = spec.width;
  mask.height = spec.height;
  mask.ids.resize(static_cast<size_t>(spec.width) * spec.height);
  bool read = false;
  {
    QuietStderr quiet;
    read = in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT16, mask.ids.data());
  }
  if (!read) {
    return Error{shown, "pixels", one_line(in->geterror())};
  }
  return mask;
}

Status write_heightmap(const Heightmap& heightmap, const fs::path& temp,
                       const std::string& final_name) {
  OIIO::ImageSpec spec(heightmap.width, heightmap.height, 1, type_of(heightmap.format));
  return write_image(temp, final_name, spec, OIIO::TypeDesc::FLOAT, heightmap.values.data());
}

Status write_water_mask(const WaterMask& mask, const fs::path& temp,
                        const std::string& final_name) {
  OIIO::ImageSpec spec(mask.width, mask.height, 1, OIIO::TypeDesc::UINT16);
  return write_image(temp, final_name, spec, OIIO::TypeDesc::UINT16, mask.ids.data());
}

}  // namespace tarn

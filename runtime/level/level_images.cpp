#include "level/level_images.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>
#include <optional>

#include <OpenImageIO/imageio.h>

#include "level/level_io.h"
#include "level/level_schema.h"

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

// The first bytes each accepted format starts with.
bool has_magic(schema::ImageFormat format, const unsigned char* head, size_t size) {
  auto starts = [&](std::initializer_list<unsigned char> magic) {
    return size >= magic.size() && std::equal(magic.begin(), magic.end(), head);
  };
  switch (format) {
    case schema::ImageFormat::kPng:
      return starts({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
    case schema::ImageFormat::kTiff:  // classic and BigTIFF, either byte order
      return starts({'I', 'I', 42, 0}) || starts({'M', 'M', 0, 42}) || starts({'I', 'I', 43, 0}) ||
             starts({'M', 'M', 0, 43});
    case schema::ImageFormat::kOpenExr:
      return starts({0x76, 0x2f, 0x31, 0x01});
  }
  return false;
}

// An image file opened to read its header before OpenImageIO sees it: no symlink followed,
// and a FIFO's open does not block (the caller has checked that it is a regular file). Closed
// when it goes; fd < 0 when it could not be opened.
struct HeaderFile {
  explicit HeaderFile(const fs::path& path)
      : fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK)) {}
  ~HeaderFile() {
    if (fd >= 0) ::close(fd);
  }
  HeaderFile(const HeaderFile&) = delete;
  HeaderFile& operator=(const HeaderFile&) = delete;
  int fd;
};

// The file's first bytes.
std::vector<unsigned char> read_head(const fs::path& path, size_t count) {
  std::vector<unsigned char> head(count);
  const HeaderFile file(path);
  if (file.fd < 0) return {};
  const ssize_t got = ::read(file.fd, head.data(), count);
  head.resize(got > 0 ? static_cast<size_t>(got) : 0);
  return head;
}

// OpenEXR (3.1) allocates each header attribute at the size the file declares before reading
// it, and its line-offset table from the data window: a 765-byte file declaring a 2 GB string
// attribute took a minute and gigabytes (found by the level_images fuzz harness). So the header
// is walked here first: every attribute must lie inside the file and the data window within the
// image side limits. Empty: fine; else the reason.
std::string exr_header_problem(const fs::path& path) {
  const HeaderFile file(path);
  if (file.fd < 0) return "cannot be read";
  const int fd = file.fd;
  const off_t file_size = ::lseek(fd, 0, SEEK_END);
  off_t at = 8;  // magic and version
  unsigned char version[4] = {};
  if (file_size < 8 || ::pread(fd, version, 4, 4) != 4) return "EXR file shorter than its header";
  const bool multipart = (version[1] & 0x10) != 0;  // bit 12 of the version field
  // A null-terminated name of at most 255 characters (long names) at `at`; none past the file.
  auto read_name = [&](std::string& name) {
    char text[256];
    const ssize_t got = ::pread(fd, text, sizeof text, at);
    if (got <= 0) return false;
    const void* end = std::memchr(text, '\0', static_cast<size_t>(got));
    if (!end) return false;
    name.assign(text, static_cast<size_t>(static_cast<const char*>(end) - text));
    at += static_cast<off_t>(name.size() + 1);
    return true;
  };
  for (int header = 0;; ++header) {
    bool empty_header = true;
    for (;;) {
      std::string name, type;
      if (!read_name(name)) return "EXR header attribute name runs past the file";
      if (name.empty()) break;  // the end of this header
      empty_header = false;
      if (!read_name(type)) return "EXR header attribute type runs past the file";
      int32_t size = 0;
      if (::pread(fd, &size, 4, at) != 4) return "EXR header runs past the file";
      at += 4;
      if (size < 0 || size > file_size - at) {
        return "EXR header attribute \"" + schema::printable(name) + "\" declares " +
               std::to_string(size) + " bytes, more than the file holds";
      }
      if (name == "dataWindow" && type == "box2i" && size == 16) {
        int32_t box[4];
        if (::pread(fd, box, 16, at) != 16) return "EXR header runs past the file";
        const int64_t width = int64_t{box[2]} - box[0] + 1, height = int64_t{box[3]} - box[1] + 1;
        if (width < schema::kMinImageSide || height < schema::kMinImageSide ||
            width > schema::kMaxImageSide || height > schema::kMaxImageSide) {
          return "EXR data window " + std::to_string(width) + "x" + std::to_string(height) +
                 " is outside " + std::to_string(schema::kMinImageSide) + ".." +
                 std::to_string(schema::kMaxImageSide) + " per side";
        }
      }
      at += size;
    }
    // A single-part file has one header; a multi-part one ends with an empty header.
    if (!multipart || empty_header) break;
    if (header > 64) return "EXR file with more than 64 parts";
  }
  return "";
}

// libpng allocates and clears a buffer of the length each chunk declares before it reads the
// chunk: a 484-byte file whose chunk declared about 1.9 GB took 25 CPU seconds under ASan and
// seconds without (found by the level_images fuzz harness's long run). So the chunks are
// walked here first, by their length fields alone: each must lie inside the file, up to IEND.
// Empty: fine; else the reason.
std::string png_chunk_problem(const fs::path& path) {
  const HeaderFile file(path);
  if (file.fd < 0) return "cannot be read";
  const int fd = file.fd;
  const off_t file_size = ::lseek(fd, 0, SEEK_END);
  off_t at = 8;  // the signature
  while (at < file_size) {
    unsigned char head[8];  // big-endian length, then the type
    if (::pread(fd, head, sizeof head, at) != static_cast<ssize_t>(sizeof head))
      return "PNG chunk header runs past the file";
    const uint32_t length = (uint32_t{head[0]} << 24) | (uint32_t{head[1]} << 16) |
                            (uint32_t{head[2]} << 8) | uint32_t{head[3]};
    const std::string type(reinterpret_cast<const char*>(head + 4), 4);
    // The data and its 4-byte CRC.
    if (off_t{length} + 4 > file_size - at - 8) {
      return "PNG chunk " + schema::printable(type) + " declares " + std::to_string(length) +
             " bytes, more than the file holds";
    }
    if (type == "IEND") return "";
    at += 8 + off_t{length} + 4;
  }
  return "PNG file ends before its IEND chunk";
}

std::string format_names(std::span<const schema::ImageFormat> formats) {
  std::string names;
  for (const schema::ImageFormat f : formats)
    names += (names.empty() ? "" : ", ") + std::string(schema::to_string(f));
  return names;
}

// Opens the image and checks its header; nothing is allocated for pixels yet. Only the
// formats the level format documents are opened, each by its own OpenImageIO reader after
// its extension and first bytes agree: a file that is something else (a video, a playlist)
// never reaches a reader that might take it.
Result<std::unique_ptr<OIIO::ImageInput>> open_checked(
    const fs::path& path, const std::string& shown, std::span<const schema::ImageFormat> allowed,
    const OIIO::ImageSpec& config = OIIO::ImageSpec()) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return Error{shown, "file", "not found"};
  if (fs::is_directory(path, ec)) return Error{shown, "file", "is a folder, not an image"};
  // A FIFO or device would block the reader: only plain files are opened.
  if (!fs::is_regular_file(path, ec)) return Error{shown, "file", "is not a regular file"};
  if (fs::file_size(path, ec) == 0) return Error{shown, "file", "is empty"};
  const auto format = schema::image_format_for(path.filename().string(), allowed);
  if (!format) {
    return Error{
        shown, "file",
        "is not one of the accepted image formats (" + format_names(allowed) + ", by extension)"};
  }
  const std::vector<unsigned char> head = read_head(path, 8);
  if (!has_magic(*format, head.data(), head.size())) {
    return Error{shown, "image",
                 std::string("does not start like a ") + schema::to_string(*format) +
                     " file (its first bytes do not match the extension)"};
  }
  if (*format == schema::ImageFormat::kOpenExr) {
    if (const std::string problem = exr_header_problem(path); !problem.empty())
      return Error{shown, "image", problem};
  }
  if (*format == schema::ImageFormat::kPng) {
    if (const std::string problem = png_chunk_problem(path); !problem.empty())
      return Error{shown, "image", problem};
  }
  // A PNG's colour type is byte 25 (in IHDR, the first chunk). A palette has no heights or
  // ids to read, and an index past its PLTE would be decoded as something: refused.
  if (*format == schema::ImageFormat::kPng) {
    const std::vector<unsigned char> ihdr = read_head(path, 26);
    if (ihdr.size() < 26 || ihdr[12] != 'I' || ihdr[13] != 'H' || ihdr[14] != 'D' ||
        ihdr[15] != 'R') {
      return Error{shown, "image", "PNG without a valid IHDR header"};
    }
    if (ihdr[25] == 3) return Error{shown, "image", "palette PNGs are not supported (use grey)"};
  }
  std::unique_ptr<OIIO::ImageInput> in;
  {
    QuietStderr quiet;
    in = OIIO::ImageInput::create(schema::to_string(*format));
    OIIO::ImageSpec header;
    if (in && !in->open(path.string(), header, config)) {
      const std::string error = one_line(in->geterror());
      return Error{shown, "image", error};
    }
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
  auto opened = open_checked(path, shown, schema::kHeightmapFormats);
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
  // Some readers fill what a cut-short file lacks and still return true, leaving only the
  // error state set (an LZW TIFF cut short reads as zeros).
  if (!read || in->has_error()) {
    return Error{shown, "pixels", one_line(in->geterror())};
  }
  // A float or half sample may hold NaN or an infinity, which no height is: refused here,
  // where the samples are read, so no NaN reaches the terrain (found by the level_images
  // fuzz harness).
  const auto bad =
      std::find_if(map.values.begin(), map.values.end(), [](float v) { return !std::isfinite(v); });
  if (bad != map.values.end()) {
    const size_t at = static_cast<size_t>(bad - map.values.begin());
    return Error{shown,
                 "pixel (" + std::to_string(at % static_cast<size_t>(map.width)) + ", " +
                     std::to_string(at / static_cast<size_t>(map.width)) + ")",
                 "is not a finite number"};
  }
  return map;
}

Result<WaterMask> read_water_mask(const fs::path& path, const std::string& shown) {
  auto opened = open_checked(path, shown, schema::kMaskFormats);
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
  if (!read || in->has_error()) {
    return Error{shown, "pixels", one_line(in->geterror())};
  }
  return mask;
}

Result<FlowMap> read_flow_map(const fs::path& path, const std::string& shown) {
  // The second channel is PNG's "alpha" only by its colour type: read as it is stored, never
  // multiplied into the first (OpenImageIO associates alpha unless told not to).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto opened = open_checked(path, shown, schema::kFlowFormats, config);
  if (!opened) return opened.error();
  auto& in = *opened;
  const OIIO::ImageSpec spec = in->spec();
  const auto format = sample_format_of(spec.format);
  if (spec.nchannels != 2 || !format ||
      (*format != SampleFormat::kUint8 && *format != SampleFormat::kUint16)) {
    return Error{shown, "pixel format",
                 "the flow map must be a two-channel (grey+alpha) 8- or 16-bit PNG, this one has " +
                     std::to_string(spec.nchannels) + " channel(s) of " + spec.format.c_str()};
  }
  std::vector<uint16_t> stored(static_cast<size_t>(spec.width) * spec.height * 2);
  bool read = false;
  {
    QuietStderr quiet;
    // Read as the file stores it: 8-bit samples stay 0..255.
    read = *format == SampleFormat::kUint8
               ? [&] {
                   std::vector<uint8_t> bytes(stored.size());
                   const bool ok = in->read_image(0, 0, 0, 2, OIIO::TypeDesc::UINT8, bytes.data());
                   std::copy(bytes.begin(), bytes.end(), stored.begin());
                   return ok;
                 }()
               : in->read_image(0, 0, 0, 2, OIIO::TypeDesc::UINT16, stored.data());
  }
  if (!read || in->has_error()) return Error{shown, "pixels", one_line(in->geterror())};
  FlowMap flow;
  flow.width = spec.width;
  flow.height = spec.height;
  flow.format = *format;
  flow.velocity_m_s.resize(static_cast<size_t>(spec.width) * spec.height);
  for (size_t k = 0; k < flow.velocity_m_s.size(); ++k) {
    flow.velocity_m_s[k] = {schema::flow_from_stored(stored[2 * k], *format),
                            schema::flow_from_stored(stored[2 * k + 1], *format)};
  }
  return flow;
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

Status write_flow_map(const FlowMap& flow, const fs::path& temp, const std::string& final_name) {
  std::vector<uint16_t> stored(flow.velocity_m_s.size() * 2);
  for (size_t k = 0; k < flow.velocity_m_s.size(); ++k) {
    stored[2 * k] = schema::flow_to_stored(flow.velocity_m_s[k].x, flow.format);
    stored[2 * k + 1] = schema::flow_to_stored(flow.velocity_m_s[k].y, flow.format);
  }
  OIIO::ImageSpec spec(flow.width, flow.height, 2, type_of(flow.format));
  // Stored as given, not divided by the "alpha" channel (see read_flow_map).
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (flow.format == SampleFormat::kUint8) {
    // Handed over as bytes: OpenImageIO would rescale 16-bit data to the 8-bit range.
    std::vector<uint8_t> bytes(stored.size());
    for (size_t k = 0; k < stored.size(); ++k)
      bytes[k] = static_cast<uint8_t>(stored[k]);
    return write_image(temp, final_name, spec, OIIO::TypeDesc::UINT8, bytes.data());
  }
  return write_image(temp, final_name, spec, OIIO::TypeDesc::UINT16, stored.data());
}

}  // namespace tarn

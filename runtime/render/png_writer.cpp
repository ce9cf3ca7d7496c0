#include "render/png_writer.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <string>

#include "level/atomic_file.h"

namespace tarn::render {

namespace fs = std::filesystem;

namespace {

// The PNG encoded in memory. OpenImageIO's own file output writes with pwrite(2) and does not
// fail the image when a write comes up short (a full disk gave "wrote" and a truncated PNG),
// so the file is written by FileSteps' checked writes instead.
Result<std::string> encode_png(const fs::path& path, int width, int height,
                               const std::vector<uint8_t>& rgb) {
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  auto out = OIIO::ImageOutput::create("png");
  if (!out) return Error{path.string(), "screenshot", OIIO::geterror()};
  if (!out->set_ioproxy(&memory) ||
      !out->open(path.filename().string(),
                 OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8)) ||
      !out->write_image(OIIO::TypeDesc::UINT8, rgb.data()) || !out->close()) {
    return Error{path.string(), "screenshot", out->geterror()};
  }
  return std::string(encoded.begin(), encoded.end());
}

// The staged file read back: every byte written, and a PNG of the size asked for that decodes,
// before it may replace anything.
Status check_written(const fs::path& temp, const fs::path& path, const std::string& encoded,
                     int width, int height) {
  auto written = read_file(temp);
  if (!written) return Error{path.string(), "screenshot", "cannot be read back after writing"};
  if (*written != encoded) {
    return Error{path.string(), "screenshot",
                 "reads back as " + std::to_string(written->size()) + " bytes of the " +
                     std::to_string(encoded.size()) + " written (is the disk full?)"};
  }
  OIIO::Filesystem::IOMemReader memory(written->data(), written->size());
  auto in = OIIO::ImageInput::create("png");
  OIIO::ImageSpec opened;
  std::vector<uint8_t> decoded(static_cast<size_t>(width) * height * 3);
  if (!in || !in->set_ioproxy(&memory) || !in->open(temp.filename().string(), opened) ||
      opened.width != width || opened.height != height || opened.nchannels != 3 ||
      !in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, decoded.data()) || in->has_error()) {
    return Error{path.string(), "screenshot", "the written PNG does not decode"};
  }
  return Ok{};
}

}  // namespace

Status write_png_rgb8(const fs::path& path, int width, int height,
                      const std::vector<uint8_t>& rgb) {
  if (path.extension() != ".png") return Error{path.string(), "screenshot", "must be a .png file"};
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    return Error{path.string(), "screenshot", "the folder does not exist"};
  auto encoded = encode_png(path, width, height, rgb);
  if (!encoded) return encoded.error();
  FileTransaction transaction(folder, FileTransaction::Backups::kNone);
  Status staged = transaction.stage(path.filename().string(), [&](const fs::path& temp) -> Status {
    // Named as the output the user asked for, not the temporary file ("write: No space left").
    if (Status written = write_file_synced(temp, *encoded); !written)
      return Error{path.string(), written.error().place, written.error().reason};
    return check_written(temp, path, *encoded, width, height);
  });
  if (!staged) return staged;
  return transaction.commit();
}

}  // namespace tarn::render

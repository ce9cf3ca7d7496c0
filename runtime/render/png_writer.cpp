#include "render/png_writer.h"

#include <OpenImageIO/imageio.h>

#include "level/atomic_file.h"

namespace tarn::render {

namespace fs = std::filesystem;

Status write_png_rgb8(const fs::path& path, int width, int height,
                      const std::vector<uint8_t>& rgb) {
  if (path.extension() != ".png") return Error{path.string(), "screenshot", "must be a .png file"};
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    return Error{path.string(), "screenshot", "the folder does not exist"};
  FileTransaction transaction(folder, FileTransaction::Backups::kNone);
  Status staged = transaction.stage(path.filename().string(), [&](const fs::path& temp) -> Status {
    auto out = OIIO::ImageOutput::create("png");
    if (!out) return Error{path.string(), "screenshot", OIIO::geterror()};
    if (!out->open(temp.string(), OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8)) ||
        !out->write_image(OIIO::TypeDesc::UINT8, rgb.data()) || !out->close()) {
      return Error{path.string(), "screenshot", out->geterror()};
    }
    return Ok{};
  });
  if (!staged) return staged;
  return transaction.commit();
}

}  // namespace tarn::render

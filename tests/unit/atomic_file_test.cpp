// Crash-safe outputs (level/atomic_file.h): an output path that exists and is not a regular file
// (a device such as /dev/null, a FIFO, a folder, a symbolic link) is refused with one error
// naming it and left as it was, never replaced by the rename; a regular file is replaced.

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>

#include "level/atomic_file.h"
#include "level_fixture.h"

namespace tarn {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::ScratchDir;
using testing::write_text;

// Nothing but the things placed there: no temporary file left behind.
size_t entries(const fs::path& folder) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(folder), {}));
}

TEST(AtomicFile, ARegularFileIsReplaced) {
  ScratchDir dir;
  write_text(dir / "out.txt", "old");
  FileTransaction transaction(dir.path(), FileTransaction::Backups::kNone);
  ASSERT_TRUE(transaction.stage_bytes("out.txt", "new").ok());
  ASSERT_TRUE(transaction.commit().ok());
  EXPECT_EQ(read_text(dir / "out.txt"), "new");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(AtomicFile, AFifoIsRefusedAndLeftAsItIs) {
  ScratchDir dir;
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  FileTransaction transaction(dir.path(), FileTransaction::Backups::kNone);
  const Status staged = transaction.stage_bytes("pipe", "bytes");
  ASSERT_FALSE(staged.ok());
  EXPECT_NE(staged.error().message().find("pipe"), std::string::npos);
  EXPECT_NE(staged.error().message().find("FIFO"), std::string::npos);
  EXPECT_TRUE(fs::is_fifo(dir / "pipe"));
  EXPECT_EQ(entries(dir.path()), 1u) << "no temporary file beside it";
}

TEST(AtomicFile, ASymbolicLinkIsRefusedAndItsTargetUntouched) {
  ScratchDir dir;
  write_text(dir / "elsewhere.txt", "keep");
  fs::create_symlink(dir / "elsewhere.txt", dir / "link.txt");
  FileTransaction transaction(dir.path(), FileTransaction::Backups::kNone);
  EXPECT_FALSE(transaction.stage_bytes("link.txt", "new").ok());
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  EXPECT_EQ(read_text(dir / "elsewhere.txt"), "keep");
}

TEST(AtomicFile, ADeviceIsNeverReplaced) {
  // /dev/null as an output (`--trace /dev/null`): as root a rename would replace the node.
  FileTransaction transaction("/dev", FileTransaction::Backups::kNone);
  const Status staged = transaction.stage_bytes("null", "bytes");
  ASSERT_FALSE(staged.ok());
  EXPECT_NE(staged.error().message().find("/dev/null"), std::string::npos);
  EXPECT_NE(staged.error().message().find("device"), std::string::npos);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

}  // namespace
}  // namespace tarn

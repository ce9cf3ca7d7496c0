// LD_PRELOAD shim for tests/e2e/editor_save_full_disk.sh and viewer_outputs_full_disk.sh: while
// the file named by TARN_TEST_FULL_DISK_FLAG exists, write(2), pwrite(2) and fwrite(3) into
// files under the folder TARN_TEST_FULL_DISK_DIR fail with ENOSPC, as on a full disk.
// Everything else passes through untouched. (OpenImageIO's own file output writes with
// pwrite(2), through libOpenImageIO_Util, which is why a shim of write and fwrite alone never
// saw a PNG being written; tarn now encodes images in memory and writes them with write(2).)

#include <dlfcn.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

bool disk_full_for(int fd) {
  const char* flag = std::getenv("TARN_TEST_FULL_DISK_FLAG");
  const char* dir = std::getenv("TARN_TEST_FULL_DISK_DIR");
  if (!flag || !dir || fd < 0 || ::access(flag, F_OK) != 0) return false;
  char link[64], target[PATH_MAX];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = ::readlink(link, target, sizeof target - 1);
  if (n <= 0) return false;
  target[n] = '\0';
  const size_t dir_size = std::strlen(dir);
  return std::strncmp(target, dir, dir_size) == 0 && target[dir_size] == '/';
}

}  // namespace

extern "C" ssize_t write(int fd, const void* data, size_t size) {
  using Write = ssize_t (*)(int, const void*, size_t);
  static const Write real = reinterpret_cast<Write>(::dlsym(RTLD_NEXT, "write"));
  if (disk_full_for(fd)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, data, size);
}

extern "C" ssize_t pwrite(int fd, const void* data, size_t size, off_t offset) {
  using Pwrite = ssize_t (*)(int, const void*, size_t, off_t);
  static const Pwrite real = reinterpret_cast<Pwrite>(::dlsym(RTLD_NEXT, "pwrite"));
  if (disk_full_for(fd)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, data, size, offset);
}

extern "C" size_t fwrite(const void* data, size_t size, size_t count, FILE* stream) {
  using Fwrite = size_t (*)(const void*, size_t, size_t, FILE*);
  static const Fwrite real = reinterpret_cast<Fwrite>(::dlsym(RTLD_NEXT, "fwrite"));
  if (stream && disk_full_for(::fileno(stream))) {
    errno = ENOSPC;
    return 0;
  }
  return real(data, size, count, stream);
}

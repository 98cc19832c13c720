// A full disk, without a small file system to fill: preloaded into a program under test
// (LD_PRELOAD), this library makes writes to files under one folder fail with ENOSPC, as a
// full disk does, once a number of bytes has been written there. Nothing else changes.
//
//   ACRL_FULL_DISK_DIR=/abs/folder      the folder that is "full"; unset: every write passes
//   ACRL_FULL_DISK_AFTER_BYTES=N        bytes that still fit under it (default 0)
//
// The variables are read on every write, so a test that loads the library into itself can
// fill the disk and free it again with setenv()/unsetenv(). Counted are write, pwrite,
// pwrite64, writev and the growth of ftruncate and fallocate: what SQLite, Qt's QFile and
// libstdc++'s streams end in.
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>
#include <atomic>
#include <cstdio>

namespace {

std::atomic<long long> written_under_dir{0};

// 1 when fd is a file under ACRL_FULL_DISK_DIR and `bytes` more would not fit
int no_space(int fd, long long bytes) {
  const char* dir = getenv("ACRL_FULL_DISK_DIR");
  if (dir == nullptr || dir[0] == '\0' || bytes <= 0) return 0;
  char link[64], path[4096];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  if (n <= 0) return 0;
  path[n] = '\0';
  const size_t len = strlen(dir);
  if (strncmp(path, dir, len) != 0 || (path[len] != '/' && path[len] != '\0')) return 0;
  const char* after = getenv("ACRL_FULL_DISK_AFTER_BYTES");
  const long long room = after ? atoll(after) : 0;
  if (written_under_dir.fetch_add(bytes) + bytes <= room) return 0;
  errno = ENOSPC;
  return 1;
}

// growth of the file fd to `length`, or 0
long long growth(int fd, off_t length) {
  struct stat st;
  if (fstat(fd, &st) != 0 || length <= st.st_size) return 0;
  return static_cast<long long>(length - st.st_size);
}

}  // namespace

#define REAL(name) (reinterpret_cast<decltype(&name)>(dlsym(RTLD_NEXT, #name)))

extern "C" {

ssize_t write(int fd, const void* buf, size_t count) {
  if (no_space(fd, static_cast<long long>(count))) return -1;
  return REAL(write)(fd, buf, count);
}

ssize_t pwrite(int fd, const void* buf, size_t count, off_t offset) {
  if (no_space(fd, static_cast<long long>(count))) return -1;
  return REAL(pwrite)(fd, buf, count, offset);
}

ssize_t pwrite64(int fd, const void* buf, size_t count, off64_t offset) {
  if (no_space(fd, static_cast<long long>(count))) return -1;
  return REAL(pwrite64)(fd, buf, count, offset);
}

ssize_t writev(int fd, const struct iovec* iov, int iovcnt) {
  long long total = 0;
  for (int i = 0; i < iovcnt; ++i) total += static_cast<long long>(iov[i].iov_len);
  if (no_space(fd, total)) return -1;
  return REAL(writev)(fd, iov, iovcnt);
}

int ftruncate(int fd, off_t length) {
  if (no_space(fd, growth(fd, length))) return -1;
  return REAL(ftruncate)(fd, length);
}

int ftruncate64(int fd, off64_t length) {
  if (no_space(fd, growth(fd, static_cast<off_t>(length)))) return -1;
  return REAL(ftruncate64)(fd, length);
}

int fallocate(int fd, int mode, off_t offset, off_t len) {
  if (no_space(fd, growth(fd, offset + len))) return -1;
  return REAL(fallocate)(fd, mode, offset, len);
}

int posix_fallocate(int fd, off_t offset, off_t len) {
  if (no_space(fd, growth(fd, offset + len))) return ENOSPC;
  return REAL(posix_fallocate)(fd, offset, len);
}

}  // extern "C"

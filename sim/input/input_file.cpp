#include "sim/input/input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace rg1::input {

std::string byte_size(uint64_t bytes) {
  if (bytes >= (1ull << 20) && bytes % (1ull << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1ull << 10) && bytes % (1ull << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

namespace {

const char* kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISFIFO(m)) return "a FIFO (named pipe)";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

FileText read_file(const std::string& path, uint64_t max_bytes, const char* what) {
  FileText t;
  const std::string limit = ", over the limit for a " + std::string(what) + " (" + byte_size(max_bytes) + ")";
  // stat() first: opening a FIFO for reading would block until a writer comes, and a device
  // such as /dev/zero never ends.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    t.error = std::strerror(errno);
    return t;
  }
  if (!S_ISREG(st.st_mode)) {
    t.error = std::string("the path is ") + kind_of(st.st_mode) + ", not a regular file";
    return t;
  }
  if (static_cast<uint64_t>(st.st_size) > max_bytes) {
    t.error = "the file has " + std::to_string(st.st_size) + " bytes" + limit;
    return t;
  }
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    t.error = std::strerror(errno);
    return t;
  }
  t.bytes.resize(static_cast<size_t>(st.st_size));
  size_t got = t.bytes.empty() ? 0 : std::fread(&t.bytes[0], 1, t.bytes.size(), f.get());
  t.bytes.resize(got);
  // Whatever the size said, read on to the end (a file may grow or report 0), in bounded steps.
  char chunk[65536];
  for (;;) {
    const size_t n = std::fread(chunk, 1, sizeof chunk, f.get());
    if (n == 0) break;
    if (t.bytes.size() + n > max_bytes) {
      t.bytes.clear();
      t.error = "the file has more than " + std::to_string(max_bytes) + " bytes" + limit;
      return t;
    }
    t.bytes.append(chunk, n);
  }
  if (std::ferror(f.get())) {
    t.bytes.clear();
    t.error = std::string("read error: ") + std::strerror(errno);
  }
  return t;
}

}  // namespace rg1::input

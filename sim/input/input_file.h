// Reading a whole input file with a size bound. Every reader of user files (scenes, OBJ meshes,
// captures) goes through here, so a path naming a directory, a device (/dev/zero), a FIFO or an
// oversized file is refused before anything is held in memory.
#pragma once

#include <cstdint>
#include <string>

namespace rg1::input {

struct FileText {
  std::string bytes;  // the file's contents when `error` is empty
  // Why it was refused, for "cannot open WHAT: <error>": "No such file or directory", "the path
  // is a directory, not a regular file", "the file has N bytes, over the limit ..."; "" on success.
  std::string error;
};

// Opens `path` only if it is a regular file (following symbolic links) and reads at most
// `max_bytes`. A file that grows past the bound while being read (a /proc file that reports
// size 0) is refused as well. `what` names the input in messages ("scene file", "OBJ file").
FileText read_file(const std::string& path, uint64_t max_bytes, const char* what);

// "512 MiB", "64 KiB", "1000 bytes": sizes in limit messages.
std::string byte_size(uint64_t bytes);

}  // namespace rg1::input

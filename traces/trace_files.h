// What trace writers share about their files: gzip output for a name ending in ".gz" (written
// plain beside it, compressed when the trace is finished), and the choice of counters.
#pragma once

#include <string>
#include <vector>

namespace rg1::traces {

bool wants_gzip(const std::string& path);
// The file a writer writes to: `path`, or for gzip output a plain file beside it.
std::string plain_path(const std::string& path);
// Compresses plain_path(path) into path and removes the plain file; throws std::runtime_error.
void finish_file(const std::string& path);

// The whole file, decompressed when it is gzip (zlib reads a plain file as it is); throws
// std::runtime_error when it cannot be read.
std::string read_file(const std::string& path);

// "tnl,memory,bandwidth" -> its items. Empty: everything.
std::vector<std::string> split_select(const std::string& list);
// True when `name` starts with one of `select`'s items, or `select` is empty.
bool selected(const std::vector<std::string>& select, const std::string& name);

}  // namespace rg1::traces

// Scratch paths for tests. A fixed name under the temp directory is shared by every test binary
// on the machine: two suites run at once (two checkouts, CI beside a developer) overwrite each
// other's files and fail at random. The process id keeps each run's files its own.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace rg1::test {

inline std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("rg1_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace rg1::test

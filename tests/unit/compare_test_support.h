// Helpers shared by the test_compare_*.cpp files.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "sim/compare/image.h"

namespace rg1::testing_support {

// A file name unique to the running test and process (ctest runs tests in parallel), removed
// when the test ends so reruns never see a stale file.
class TempFile {
 public:
  explicit TempFile(const std::string& suffix) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = ::testing::TempDir() + "rg1_" + info->test_suite_name() + "_" + info->name() + "_" +
            std::to_string(::getpid()) + "_" + suffix;
    std::remove(path_.c_str());
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

inline void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(f.good()) << path;
}

inline std::vector<uint8_t> read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// Deterministic pseudo-random bytes, so failures reproduce.
class Lcg {
 public:
  explicit Lcg(uint32_t seed) : state_(seed) {}
  uint32_t next() {
    state_ = state_ * 1664525u + 1013904223u;
    return state_ >> 8;
  }
  uint8_t byte() { return static_cast<uint8_t>(next() & 0xff); }

 private:
  uint32_t state_;
};

inline Image random_image(int w, int h, uint32_t seed, bool random_alpha = true) {
  Image img(w, h);
  Lcg rng(seed);
  for (size_t i = 0; i < img.rgba.size(); ++i) {
    img.rgba[i] = (i % 4 == 3 && !random_alpha) ? uint8_t{255} : rng.byte();
  }
  return img;
}

inline void set_rgb(Image& img, int x, int y, int r, int g, int b) {
  uint8_t* p = img.at(x, y);
  p[0] = static_cast<uint8_t>(r);
  p[1] = static_cast<uint8_t>(g);
  p[2] = static_cast<uint8_t>(b);
}

inline Image filled(int w, int h, int r, int g, int b) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      set_rgb(img, x, y, r, g, b);
      img.at(x, y)[3] = 255;
    }
  }
  return img;
}

}  // namespace rg1::testing_support

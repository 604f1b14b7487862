// PngIo.*: sim/compare/png_io.h. The reader is checked against PNGs built byte by byte here
// (stored deflate blocks, own CRC and Adler-32), not written by libpng, so that a reader and
// writer sharing one mistake cannot pass by agreeing with each other.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/compare/png_io.h"
#include "tests/unit/compare_test_support.h"

namespace rg1 {
namespace {

using testing_support::Lcg;
using testing_support::TempFile;
using testing_support::random_image;
using testing_support::read_bytes;
using testing_support::write_bytes;

// ---- a minimal PNG encoder -------------------------------------------------------------------

uint32_t crc32(const uint8_t* data, size_t n, uint32_t crc = 0) {
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

uint32_t adler32(const std::vector<uint8_t>& data) {
  uint32_t a = 1, b = 0;
  for (uint8_t v : data) {
    a = (a + v) % 65521;
    b = (b + a) % 65521;
  }
  return (b << 16) | a;
}

void put_be32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<uint8_t>(v >> s));
}

std::vector<uint8_t> zlib_stored(const std::vector<uint8_t>& raw) {
  std::vector<uint8_t> z = {0x78, 0x01};
  size_t pos = 0;
  do {
    const size_t n = std::min<size_t>(65535, raw.size() - pos);
    const bool last = pos + n == raw.size();
    z.push_back(last ? 1 : 0);
    z.push_back(static_cast<uint8_t>(n & 0xff));
    z.push_back(static_cast<uint8_t>(n >> 8));
    z.push_back(static_cast<uint8_t>(~n & 0xff));
    z.push_back(static_cast<uint8_t>((~n >> 8) & 0xff));
    z.insert(z.end(), raw.begin() + static_cast<std::ptrdiff_t>(pos),
             raw.begin() + static_cast<std::ptrdiff_t>(pos + n));
    pos += n;
  } while (pos < raw.size());
  put_be32(z, adler32(raw));
  return z;
}

struct Chunk {
  std::string type;
  std::vector<uint8_t> data;
};

std::vector<uint8_t> serialize(const std::vector<Chunk>& chunks) {
  std::vector<uint8_t> out = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
  for (const Chunk& c : chunks) {
    put_be32(out, static_cast<uint32_t>(c.data.size()));
    std::vector<uint8_t> body(c.type.begin(), c.type.end());
    body.insert(body.end(), c.data.begin(), c.data.end());
    out.insert(out.end(), body.begin(), body.end());
    put_be32(out, crc32(body.data(), body.size()));
  }
  return out;
}

struct PngSpec {
  uint32_t width = 0, height = 0;
  int bit_depth = 8;
  int color_type = 6;  // 0 grey, 2 RGB, 3 palette, 4 grey+alpha, 6 RGBA
  bool interlace = false;
  std::vector<uint8_t> plte, trns, gama;
  // Row-major, one value per channel per pixel, in the file's bit depth (palette: the index).
  std::vector<uint16_t> samples;
};

PngSpec spec(uint32_t w, uint32_t h, int bit_depth, int color_type) {
  PngSpec s;
  s.width = w;
  s.height = h;
  s.bit_depth = bit_depth;
  s.color_type = color_type;
  return s;
}

int channels_of(int color_type) {
  switch (color_type) {
    case 0: case 3: return 1;
    case 4: return 2;
    case 2: return 3;
    default: return 4;
  }
}

// Filter-0 scanlines for the pixels (x0 + i*dx, y0 + j*dy) of the image: the whole image for
// (0,0,1,1), one Adam7 pass otherwise.
void append_scanlines(const PngSpec& s, uint32_t x0, uint32_t y0, uint32_t dx, uint32_t dy,
                      std::vector<uint8_t>& raw) {
  const int ch = channels_of(s.color_type);
  for (uint32_t y = y0; y < s.height; y += dy) {
    if (x0 >= s.width) return;
    raw.push_back(0);
    uint32_t acc = 0;
    int bits = 0;
    for (uint32_t x = x0; x < s.width; x += dx) {
      for (int c = 0; c < ch; ++c) {
        const uint16_t v = s.samples[(static_cast<size_t>(y) * s.width + x) * ch + c];
        if (s.bit_depth == 16) {
          raw.push_back(static_cast<uint8_t>(v >> 8));
          raw.push_back(static_cast<uint8_t>(v & 0xff));
        } else if (s.bit_depth == 8) {
          raw.push_back(static_cast<uint8_t>(v));
        } else {
          // MSB first; any depth below 8 (also the invalid ones BadHeaderFieldsThrow uses).
          acc = (acc << s.bit_depth) | v;
          bits += s.bit_depth;
          while (bits >= 8) {
            raw.push_back(static_cast<uint8_t>(acc >> (bits - 8)));
            bits -= 8;
            acc &= (1u << bits) - 1;
          }
        }
      }
    }
    if (bits > 0) raw.push_back(static_cast<uint8_t>(acc << (8 - bits)));  // pad the row
  }
}

std::vector<Chunk> chunks_for(const PngSpec& s) {
  std::vector<uint8_t> ihdr;
  put_be32(ihdr, s.width);
  put_be32(ihdr, s.height);
  ihdr.push_back(static_cast<uint8_t>(s.bit_depth));
  ihdr.push_back(static_cast<uint8_t>(s.color_type));
  ihdr.push_back(0);
  ihdr.push_back(0);
  ihdr.push_back(s.interlace ? 1 : 0);
  std::vector<Chunk> chunks = {{"IHDR", ihdr}};
  if (!s.gama.empty()) chunks.push_back({"gAMA", s.gama});
  if (!s.plte.empty()) chunks.push_back({"PLTE", s.plte});
  if (!s.trns.empty()) chunks.push_back({"tRNS", s.trns});
  std::vector<uint8_t> raw;
  if (s.interlace) {
    const uint32_t passes[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                   {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
    for (const auto& p : passes) append_scanlines(s, p[0], p[1], p[2], p[3], raw);
  } else {
    append_scanlines(s, 0, 0, 1, 1, raw);
  }
  chunks.push_back({"IDAT", zlib_stored(raw)});
  chunks.push_back({"IEND", {}});
  return chunks;
}

std::vector<uint8_t> encode(const PngSpec& s) { return serialize(chunks_for(s)); }

void expect_pixel(const Image& img, int x, int y, int r, int g, int b, int a) {
  const uint8_t* p = img.at(x, y);
  EXPECT_EQ(p[0], r) << "R at " << x << "," << y;
  EXPECT_EQ(p[1], g) << "G at " << x << "," << y;
  EXPECT_EQ(p[2], b) << "B at " << x << "," << y;
  EXPECT_EQ(p[3], a) << "A at " << x << "," << y;
}

Image read_bytes_as_png(const std::vector<uint8_t>& bytes, const TempFile& f) {
  write_bytes(f.path(), bytes);
  return read_png(f.path());
}

// Runs read_png and returns the exception message; fails the test if nothing is thrown.
std::string read_error(const std::string& path) {
  try {
    read_png(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "read_png(" << path << ") did not throw";
  return "";
}

// ---- round trips -----------------------------------------------------------------------------

TEST(PngIo, RoundTripIsExact) {
  TempFile f("rt.png");
  const Image img = random_image(37, 23, 1);
  write_png(f.path(), img);
  const Image back = read_png(f.path());
  ASSERT_EQ(back.width, 37);
  ASSERT_EQ(back.height, 23);
  EXPECT_TRUE(back == img);
}

TEST(PngIo, RoundTripKeepsAlphaAndExtremes) {
  TempFile f("alpha.png");
  Image img(4, 1);
  const uint8_t px[16] = {0, 0, 0, 0, 255, 255, 255, 255, 1, 2, 3, 128, 254, 0, 255, 7};
  img.rgba.assign(px, px + 16);
  write_png(f.path(), img);
  const Image back = read_png(f.path());
  ASSERT_EQ(back.rgba.size(), 16u);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(back.rgba[static_cast<size_t>(i)], px[i]) << "byte " << i;
}

TEST(PngIo, RoundTripOnePixelAndOneRow) {
  TempFile f("small.png");
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{300, 1}, std::pair{1, 300}}) {
    const Image img = random_image(w, h, static_cast<uint32_t>(w * 1000 + h));
    write_png(f.path(), img);
    EXPECT_TRUE(read_png(f.path()) == img) << w << "x" << h;
  }
}

TEST(PngIo, EncodedInMemoryReadsBackExactly) {
  TempFile f("mem.png");
  for (const auto& [w, h] : {std::pair{37, 23}, std::pair{1, 1}, std::pair{300, 1}}) {
    const Image img = random_image(w, h, static_cast<uint32_t>(w * 7 + h));
    write_bytes(f.path(), encode_png(img));
    EXPECT_TRUE(read_png(f.path()) == img) << w << "x" << h;
  }
}

TEST(PngIo, EncodeRefusesMalformedImages) {
  Image bad(4, 4);
  bad.rgba.resize(10);
  EXPECT_THROW(encode_png(bad), std::runtime_error);
  EXPECT_THROW(encode_png(Image{}), std::runtime_error);
}

// ---- reading every colour type ---------------------------------------------------------------

TEST(PngIo, ReadsRgb8WithOpaqueAlpha) {
  TempFile f("rgb8.png");
  PngSpec s = spec(2, 1, 8, 2);
  s.samples = {10, 20, 30, 200, 100, 0};
  const Image img = read_bytes_as_png(encode(s), f);
  ASSERT_EQ(img.width, 2);
  ASSERT_EQ(img.height, 1);
  expect_pixel(img, 0, 0, 10, 20, 30, 255);
  expect_pixel(img, 1, 0, 200, 100, 0, 255);
}

TEST(PngIo, ReadsRgba8AsStored) {
  TempFile f("rgba8.png");
  PngSpec s = spec(1, 2, 8, 6);
  s.samples = {1, 2, 3, 4, 250, 251, 252, 0};
  const Image img = read_bytes_as_png(encode(s), f);
  expect_pixel(img, 0, 0, 1, 2, 3, 4);
  expect_pixel(img, 0, 1, 250, 251, 252, 0);
}

TEST(PngIo, ReadsLowBitGreyExpandedToFullRange) {
  TempFile f("grey.png");
  PngSpec one = spec(9, 1, 1, 0);  // 9 pixels: the row needs a padded second byte
  one.samples = {0, 1, 1, 0, 1, 0, 0, 0, 1};
  Image img = read_bytes_as_png(encode(one), f);
  ASSERT_EQ(img.width, 9);
  for (int x = 0; x < 9; ++x) {
    const int v = one.samples[static_cast<size_t>(x)] ? 255 : 0;
    expect_pixel(img, x, 0, v, v, v, 255);
  }
  PngSpec two = spec(4, 1, 2, 0);
  two.samples = {0, 1, 2, 3};
  img = read_bytes_as_png(encode(two), f);
  for (int x = 0; x < 4; ++x) expect_pixel(img, x, 0, 85 * x, 85 * x, 85 * x, 255);
  PngSpec four = spec(2, 1, 4, 0);
  four.samples = {5, 15};
  img = read_bytes_as_png(encode(four), f);
  expect_pixel(img, 0, 0, 85, 85, 85, 255);
  expect_pixel(img, 1, 0, 255, 255, 255, 255);
}

TEST(PngIo, ReadsGrey8AndGreyAlpha) {
  TempFile f("ga.png");
  PngSpec g = spec(2, 1, 8, 0);
  g.samples = {7, 201};
  Image img = read_bytes_as_png(encode(g), f);
  expect_pixel(img, 0, 0, 7, 7, 7, 255);
  expect_pixel(img, 1, 0, 201, 201, 201, 255);
  PngSpec ga = spec(2, 1, 8, 4);
  ga.samples = {7, 0, 201, 99};
  img = read_bytes_as_png(encode(ga), f);
  expect_pixel(img, 0, 0, 7, 7, 7, 0);
  expect_pixel(img, 1, 0, 201, 201, 201, 99);
}

TEST(PngIo, ReadsPaletteWithTransparency) {
  TempFile f("pal.png");
  PngSpec s = spec(3, 2, 4, 3);
  s.plte = {255, 0, 0, 0, 255, 0, 0, 0, 255, 9, 8, 7};
  s.trns = {0, 128};  // entries 2 and 3 have no tRNS entry: opaque
  s.samples = {0, 1, 2, 3, 3, 0};
  const Image img = read_bytes_as_png(encode(s), f);
  expect_pixel(img, 0, 0, 255, 0, 0, 0);
  expect_pixel(img, 1, 0, 0, 255, 0, 128);
  expect_pixel(img, 2, 0, 0, 0, 255, 255);
  expect_pixel(img, 0, 1, 9, 8, 7, 255);
  expect_pixel(img, 2, 1, 255, 0, 0, 0);
}

TEST(PngIo, ReadsOneBitPaletteWithoutTransparency) {
  TempFile f("pal1.png");
  PngSpec s = spec(3, 1, 1, 3);
  s.plte = {10, 20, 30, 40, 50, 60};
  s.samples = {1, 0, 1};
  const Image img = read_bytes_as_png(encode(s), f);
  expect_pixel(img, 0, 0, 40, 50, 60, 255);
  expect_pixel(img, 1, 0, 10, 20, 30, 255);
  expect_pixel(img, 2, 0, 40, 50, 60, 255);
}

TEST(PngIo, RgbColourKeyBecomesTransparent) {
  TempFile f("key.png");
  PngSpec s = spec(2, 1, 8, 2);
  s.trns = {0, 1, 0, 2, 0, 3};  // 16-bit R, G, B of the transparent colour
  s.samples = {1, 2, 3, 1, 2, 4};
  const Image img = read_bytes_as_png(encode(s), f);
  expect_pixel(img, 0, 0, 1, 2, 3, 0);
  expect_pixel(img, 1, 0, 1, 2, 4, 255);
}

// Every 16-bit value, as a 256x256 grey image: each must become round(v * 255 / 65535), which
// differs from the high byte (what a truncating reader gives) for about half of them.
TEST(PngIo, SixteenBitGreyIsRoundedNotTruncated) {
  TempFile f("g16.png");
  PngSpec s = spec(256, 256, 16, 0);
  for (uint32_t v = 0; v < 65536; ++v) s.samples.push_back(static_cast<uint16_t>(v));
  const Image img = read_bytes_as_png(encode(s), f);
  ASSERT_EQ(img.width, 256);
  int mismatches = 0;
  for (uint32_t v = 0; v < 65536; ++v) {
    const int expected = static_cast<int>(std::lround(v * 255.0 / 65535.0));
    const uint8_t* p = img.at(static_cast<int>(v % 256), static_cast<int>(v / 256));
    if (p[0] != expected || p[1] != expected || p[2] != expected || p[3] != 255) {
      if (++mismatches <= 5) ADD_FAILURE() << "v=" << v << " read " << int(p[0]) << " want " << expected;
    }
  }
  EXPECT_EQ(mismatches, 0);
  // The spot checks a truncating reader gets wrong.
  EXPECT_EQ(img.at(255, 0)[0], 1);    // 0x00FF
  EXPECT_EQ(img.at(129, 0)[0], 1);    // 0x0081: 0.502 LSB
  EXPECT_EQ(img.at(128, 0)[0], 0);    // 0x0080: 0.498 LSB
}

TEST(PngIo, ReadsRgba16AndGreyAlpha16) {
  TempFile f("rgba16.png");
  PngSpec s = spec(1, 1, 16, 6);
  s.samples = {0xFFFF, 0x0000, 0x8080, 0x00FF};
  Image img = read_bytes_as_png(encode(s), f);
  expect_pixel(img, 0, 0, 255, 0, 128, 1);
  PngSpec ga = spec(1, 1, 16, 4);
  ga.samples = {0x1234, 0xFEFF};
  img = read_bytes_as_png(encode(ga), f);
  const int g = static_cast<int>(std::lround(0x1234 * 255.0 / 65535.0));
  const int a = static_cast<int>(std::lround(0xFEFF * 255.0 / 65535.0));
  expect_pixel(img, 0, 0, g, g, g, a);
}

TEST(PngIo, ReadsAdam7Interlaced) {
  TempFile f("adam7.png");
  // 11x10 is not a multiple of 8, so some passes have partial rows and columns.
  PngSpec s = spec(11, 10, 8, 6);
  s.interlace = true;
  Lcg rng(7);
  for (int i = 0; i < 11 * 10 * 4; ++i) s.samples.push_back(rng.byte());
  const Image img = read_bytes_as_png(encode(s), f);
  ASSERT_EQ(img.width, 11);
  ASSERT_EQ(img.height, 10);
  for (size_t i = 0; i < img.rgba.size(); ++i) {
    ASSERT_EQ(img.rgba[i], s.samples[i]) << "byte " << i;
  }
}

// The tool compares stored framebuffer values; a gAMA chunk must not make it rescale them.
TEST(PngIo, IgnoresGamma) {
  TempFile f("gama.png");
  PngSpec s = spec(1, 1, 8, 2);
  s.gama = {0, 1, 0x86, 0xA0};  // gamma 1.0 (100000), far from sRGB
  s.samples = {64, 128, 192};
  const Image img = read_bytes_as_png(encode(s), f);
  expect_pixel(img, 0, 0, 64, 128, 192, 255);
}

// ---- errors ------------------------------------------------------------------------------------

TEST(PngIo, MissingFileThrowsWithPath) {
  const std::string path = ::testing::TempDir() + "rg1_no_such_dir_xyz/none.png";
  const std::string msg = read_error(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
}

TEST(PngIo, GarbageFileThrowsWithPath) {
  TempFile f("garbage.png");
  std::vector<uint8_t> junk;
  Lcg rng(3);
  for (int i = 0; i < 1000; ++i) junk.push_back(rng.byte());
  write_bytes(f.path(), junk);
  const std::string msg = read_error(f.path());
  EXPECT_NE(msg.find(f.path()), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a PNG"), std::string::npos) << msg;
}

TEST(PngIo, EmptyAndShortFilesThrow) {
  TempFile f("empty.png");
  write_bytes(f.path(), {});
  std::string msg = read_error(f.path());
  EXPECT_NE(msg.find(f.path()), std::string::npos) << msg;
  EXPECT_NE(msg.find("the file is empty"), std::string::npos) << msg;
  write_bytes(f.path(), {0x89, 'P', 'N'});
  msg = read_error(f.path());
  EXPECT_NE(msg.find("not a PNG"), std::string::npos) << msg;
}

TEST(PngIo, DirectoryThrowsWithPath) {
  const std::string dir = ::testing::TempDir();
  const std::string msg = read_error(dir);
  EXPECT_NE(msg.find(dir), std::string::npos) << msg;
}

TEST(PngIo, TruncatedPngThrowsWithPath) {
  TempFile full("full.png"), cut("cut.png");
  write_png(full.path(), random_image(64, 64, 5));  // random pixels: a large IDAT
  const std::vector<uint8_t> bytes = read_bytes(full.path());
  ASSERT_GT(bytes.size(), 10000u);
  write_bytes(cut.path(), std::vector<uint8_t>(bytes.begin(), bytes.begin() + bytes.size() / 2));
  const std::string msg = read_error(cut.path());
  EXPECT_NE(msg.find(cut.path()), std::string::npos) << msg;
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
}

// Cut anywhere after the signature, including inside IHDR, between chunks and inside IEND: every
// prefix must be rejected with an exception, none may crash or be accepted.
TEST(PngIo, EveryTruncationThrows) {
  TempFile full("full.png"), cut("cut.png");
  write_png(full.path(), random_image(5, 4, 9));
  const std::vector<uint8_t> bytes = read_bytes(full.path());
  for (size_t n = 8; n < bytes.size(); ++n) {
    write_bytes(cut.path(), std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n)));
    const std::string msg = read_error(cut.path());
    EXPECT_NE(msg.find(cut.path()), std::string::npos) << "prefix " << n << ": " << msg;
  }
}

TEST(PngIo, BadCrcThrows) {
  TempFile f("crc.png");
  PngSpec s = spec(2, 2, 8, 2);
  s.samples.assign(12, 50);
  std::vector<uint8_t> bytes = encode(s);
  bytes[8 + 8 + 3] ^= 0x01;  // a byte of IHDR's width: its CRC no longer matches
  write_bytes(f.path(), bytes);
  const std::string msg = read_error(f.path());
  EXPECT_NE(msg.find(f.path()), std::string::npos) << msg;
  EXPECT_NE(msg.find("CRC"), std::string::npos) << msg;
}

TEST(PngIo, CorruptDeflateStreamThrows) {
  TempFile f("zlib.png");
  PngSpec s = spec(2, 2, 8, 2);
  s.samples.assign(12, 50);
  std::vector<Chunk> chunks = chunks_for(s);
  chunks[1].data = {0x78, 0x01, 0x07, 0x00, 0x00, 0x00};  // block type 3 is reserved: invalid
  write_bytes(f.path(), serialize(chunks));
  const std::string msg = read_error(f.path());
  EXPECT_NE(msg.find(f.path()), std::string::npos) << msg;
}

TEST(PngIo, BadHeaderFieldsThrow) {
  TempFile f("ihdr.png");
  PngSpec s = spec(2, 2, 8, 2);
  s.samples.assign(12, 50);
  PngSpec bad_depth = s;
  bad_depth.bit_depth = 5;
  PngSpec zero_width = s;
  zero_width.width = 0;
  PngSpec palette_without_plte = spec(2, 2, 8, 3);
  palette_without_plte.samples.assign(4, 0);
  for (const PngSpec& b : {bad_depth, zero_width, palette_without_plte}) {
    write_bytes(f.path(), encode(b));
    const std::string msg = read_error(f.path());
    EXPECT_NE(msg.find(f.path()), std::string::npos) << msg;
  }
}

// A header claiming a gigapixel image must be refused before anything that size is allocated.
TEST(PngIo, HugeDimensionsRefused) {
  TempFile f("huge.png");
  PngSpec s = spec(100000, 100000, 8, 2);
  std::vector<Chunk> chunks = chunks_for(PngSpec{1, 1, 8, 2, false, {}, {}, {}, {0, 0, 0}});
  std::vector<uint8_t> ihdr;
  put_be32(ihdr, s.width);
  put_be32(ihdr, s.height);
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});
  chunks[0].data = ihdr;
  write_bytes(f.path(), serialize(chunks));
  const std::string msg = read_error(f.path());
  EXPECT_NE(msg.find(f.path()), std::string::npos) << msg;
  EXPECT_NE(msg.find("100000x100000"), std::string::npos) << msg;
}

// Flip each byte of a small PNG in turn, with and without fixing up the chunk CRC: the reader
// may accept a flip that leaves a valid file, but must never crash or throw anything other
// than std::runtime_error naming the file.
TEST(PngIo, ByteFlipsNeverCrash) {
  TempFile f("flip.png");
  PngSpec s = spec(3, 3, 8, 6);
  for (int i = 0; i < 36; ++i) s.samples.push_back(static_cast<uint16_t>(i * 7));
  const std::vector<Chunk> chunks = chunks_for(s);
  const std::vector<uint8_t> bytes = serialize(chunks);
  int rejected = 0;
  for (size_t i = 8; i < bytes.size(); ++i) {
    std::vector<uint8_t> raw = bytes;
    raw[i] ^= 0xA5;
    write_bytes(f.path(), raw);
    try {
      read_png(f.path());
    } catch (const std::runtime_error& e) {
      ++rejected;
      EXPECT_NE(std::string(e.what()).find(f.path()), std::string::npos) << e.what();
    }
  }
  // Every byte after the signature is covered by a CRC or is a length or CRC field.
  EXPECT_EQ(rejected, static_cast<int>(bytes.size() - 8));

  for (size_t c = 0; c < chunks.size(); ++c) {
    for (size_t i = 0; i < chunks[c].data.size(); ++i) {
      std::vector<Chunk> mutated = chunks;
      mutated[c].data[i] ^= 0xA5;
      write_bytes(f.path(), serialize(mutated));
      try {
        const Image img = read_png(f.path());
        EXPECT_EQ(img.rgba.size(), static_cast<size_t>(img.width) * img.height * 4);
      } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(f.path()), std::string::npos) << e.what();
      }
    }
  }
}

TEST(PngIo, WriteToMissingDirectoryThrowsWithPath) {
  const std::string path = ::testing::TempDir() + "rg1_no_such_dir_xyz/out.png";
  try {
    write_png(path, random_image(2, 2, 1));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// A full disk: the error must name the path and the reason, and a failed write must never
// delete what is not a regular file (these tests may run as root).
TEST(PngIo, WriteErrorIsReportedAndDevicesSurvive) {
  struct stat st;
  if (::stat("/dev/full", &st) != 0) GTEST_SKIP() << "no /dev/full";
  for (int size : {2, 512}) {  // fails at fclose (buffered) and inside libpng's fwrite
    try {
      write_png("/dev/full", random_image(size, size, 2));
      ADD_FAILURE() << "no exception for " << size;
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("/dev/full"), std::string::npos) << msg;
      EXPECT_NE(msg.find("No space left"), std::string::npos) << msg;
    }
    ASSERT_EQ(::stat("/dev/full", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
  }
}

// A regular file that cannot be completed (here: over the process's file size limit) is
// removed, so no truncated PNG is left behind for a later step to trip over.
TEST(PngIo, FailedWriteRemovesPartialFile) {
  TempFile f("partial.png");
  struct rlimit old_limit;
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  void (*old_handler)(int) = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of a signal
  struct rlimit small = old_limit;
  small.rlim_cur = 1000;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string msg;
  try {
    write_png(f.path(), random_image(256, 256, 8));
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_NE(msg.find(f.path()), std::string::npos) << msg;
  EXPECT_NE(msg.find("File too large"), std::string::npos) << msg;
  struct stat st;
  EXPECT_NE(::stat(f.path().c_str(), &st), 0) << "the partial file is still there";
}

TEST(PngIo, WriteMalformedImageThrows) {
  TempFile f("bad.png");
  Image wrong_size(4, 4);
  wrong_size.rgba.resize(10);
  EXPECT_THROW(write_png(f.path(), wrong_size), std::runtime_error);
  EXPECT_THROW(write_png(f.path(), Image()), std::runtime_error);
  struct stat st;
  EXPECT_NE(::stat(f.path().c_str(), &st), 0) << "nothing should have been written";
}

}  // namespace
}  // namespace rg1

#include "sim/compare/png_io.h"

#include <png.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

namespace rg1 {
namespace {

// libpng reports a fatal error by calling the error function, which must not return. We
// longjmp back to a setjmp placed in a small function that owns no objects with non-trivial
// destructors, and only there turn the failure into a C++ exception. Every frame the longjmp
// crosses (libpng's C frames, our callbacks, the setjmp function itself) is then trivially
// destructible, which is the condition under which C++ defines setjmp/longjmp. Throwing from
// the callback instead would unwind through C code built without exception support.
struct ErrorSink {
  char message[256] = {};
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp msg) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", msg ? msg : "unknown libpng error");
  png_longjmp(png, 1);
}

// Warnings (a bad CRC in an ancillary chunk, which libpng then skips, and the like) do not
// change the pixels; libpng's default handler would print them to stderr in the middle of the
// tool's report.
void on_png_warning(png_structp, png_const_charp) {}

// The whole file is read into memory first, so that running out of bytes is detected by our
// read callback and reported as truncation rather than as libpng's generic "Read Error".
struct MemorySource {
  const uint8_t* data = nullptr;
  size_t size = 0;
  size_t pos = 0;
};

void read_from_memory(png_structp png, png_bytep out, size_t length) {
  auto* src = static_cast<MemorySource*>(png_get_io_ptr(png));
  if (length > src->size - src->pos) {
    char msg[128];
    std::snprintf(msg, sizeof msg, "truncated: the file ends after %zu bytes, before the PNG does",
                  src->size);
    png_error(png, msg);
  }
  std::memcpy(out, src->data + src->pos, length);
  src->pos += length;
}

struct ReadLayout {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  size_t rowbytes = 0;
  int channels = 0;
  int bit_depth = 0;
};

// Reads the header and sets up the conversion to 8-bit RGBA. No C++ objects with destructors
// may live in this frame (see ErrorSink).
bool read_header(png_structp png, png_infop info, MemorySource* src, ReadLayout* out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, src, read_from_memory);
  png_read_info(png, info);

  png_uint_32 w = 0, h = 0;
  int depth = 0, color = 0;
  png_get_IHDR(png, info, &w, &h, &depth, &color, nullptr, nullptr, nullptr);
  // Checked before png_read_update_info, which is where libpng starts allocating rows.
  if (static_cast<unsigned long long>(w) * h > static_cast<unsigned long long>(kMaxPngPixels)) {
    char msg[128];
    std::snprintf(msg, sizeof msg, "image is %ux%u, more than the %lld pixels rg1 accepts",
                  static_cast<unsigned>(w), static_cast<unsigned>(h), kMaxPngPixels);
    png_error(png, msg);
  }

  const bool has_trns = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
  // scale_16 rounds (v * 255 / 65535); strip_16 would truncate to the high byte, which is off by
  // one for about half of all values and would show up as spurious 1-LSB differences.
  if (depth == 16) png_set_scale_16(png);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (has_trns) png_set_tRNS_to_alpha(png);
  if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if ((color & PNG_COLOR_MASK_ALPHA) == 0 && !has_trns) {
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);

  out->width = w;
  out->height = h;
  out->rowbytes = png_get_rowbytes(png, info);
  out->channels = png_get_channels(png, info);
  out->bit_depth = png_get_bit_depth(png, info);
  return true;
}

// Same rule as read_header: trivially destructible frame only.
bool read_rows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  // Reading through IEND makes a file cut off after the last IDAT count as truncated too, and
  // checks the CRCs of the chunks that follow the image data.
  png_read_end(png, nullptr);
  return true;
}

bool write_rows(png_structp png, png_infop info, std::FILE* file, png_uint_32 width,
                png_uint_32 height, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, info);
  return true;
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// Guards against being pointed at something endless (a device, a pipe that never closes)
// rather than a file; no PNG the tool can accept comes near this.
constexpr size_t kMaxPngFileBytes = size_t{1} << 30;

std::vector<uint8_t> read_whole_file(const std::string& path) {
  errno = 0;
  FilePtr f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    const int err = errno;  // before any allocation below can disturb it
    throw std::runtime_error(path + ": cannot open: " + std::strerror(err));
  }
  std::vector<uint8_t> bytes;
  uint8_t buf[1 << 16];
  for (;;) {
    const size_t n = std::fread(buf, 1, sizeof buf, f.get());
    bytes.insert(bytes.end(), buf, buf + n);
    if (bytes.size() > kMaxPngFileBytes) {
      throw std::runtime_error(path + ": file is larger than 1 GiB, not reading it as a PNG");
    }
    if (n < sizeof buf) break;
  }
  if (std::ferror(f.get())) {
    const int err = errno;
    throw std::runtime_error(path + ": read error: " + std::strerror(err));
  }
  return bytes;
}

}  // namespace

Image read_png(const std::string& path) {
  const std::vector<uint8_t> bytes = read_whole_file(path);
  if (bytes.empty()) throw std::runtime_error(path + ": not a PNG file (the file is empty)");
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) {
    throw std::runtime_error(path + ": not a PNG file (no PNG signature)");
  }

  ErrorSink sink;
  MemorySource src{bytes.data(), bytes.size(), 0};
  struct ReadStructs {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~ReadStructs() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
  } s;
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, on_png_error, on_png_warning);
  if (s.png) s.info = png_create_info_struct(s.png);
  if (!s.png || !s.info) throw std::runtime_error(path + ": libpng could not allocate a reader");

  ReadLayout layout;
  if (!read_header(s.png, s.info, &src, &layout)) {
    throw std::runtime_error(path + ": invalid PNG: " + sink.message);
  }
  if (layout.channels != 4 || layout.bit_depth != 8 ||
      layout.rowbytes != static_cast<size_t>(layout.width) * 4) {
    // Would mean the transform set above missed a colour type; refuse rather than misread.
    throw std::runtime_error(path + ": unsupported PNG layout after conversion to RGBA8");
  }

  Image img(static_cast<int>(layout.width), static_cast<int>(layout.height));
  std::vector<png_bytep> rows(layout.height);
  for (png_uint_32 y = 0; y < layout.height; ++y) rows[y] = img.at(0, static_cast<int>(y));
  if (!read_rows(s.png, rows.data())) {
    throw std::runtime_error(path + ": invalid PNG: " + sink.message);
  }
  return img;
}

void write_png(const std::string& path, const Image& img) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgba.size() != static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 4) {
    throw std::runtime_error(path + ": cannot write a " + std::to_string(img.width) + "x" +
                             std::to_string(img.height) + " image with " +
                             std::to_string(img.rgba.size()) + " bytes of RGBA data as a PNG");
  }

  // libpng's write API takes non-const rows but only reads them. Built before the file is
  // opened, so nothing between fopen and fclose can throw.
  std::vector<png_bytep> rows(static_cast<size_t>(img.height));
  for (int y = 0; y < img.height; ++y) {
    rows[static_cast<size_t>(y)] = const_cast<png_bytep>(img.at(0, y));
  }

  errno = 0;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) {
    const int err = errno;
    throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(err));
  }

  ErrorSink sink;
  bool ok = false;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    std::snprintf(sink.message, sizeof sink.message, "libpng could not allocate a writer");
  } else {
    ok = write_rows(png, info, file, static_cast<png_uint_32>(img.width),
                    static_cast<png_uint_32>(img.height), rows.data());
  }
  png_destroy_write_struct(&png, info ? &info : nullptr);
  // A failed fwrite inside libpng leaves the reason in errno; otherwise only fclose can tell
  // (stdio buffers the last block), so errno is taken from whichever failed.
  int write_errno = ok ? 0 : errno;
  errno = 0;
  const bool closed = std::fclose(file) == 0;
  if (!closed && write_errno == 0) write_errno = errno;
  if (!ok || !closed) {
    std::string why = ok ? std::string("error closing the file") : std::string(sink.message);
    if (write_errno != 0) why += std::string(" (") + std::strerror(write_errno) + ")";
    // Only a regular file is ours to delete: the path may be a device (/dev/full, /dev/stdout),
    // and the tool may well run as root.
    struct stat st;
    if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) std::remove(path.c_str());
    throw std::runtime_error(path + ": cannot write PNG: " + why);
  }
}

std::vector<uint8_t> encode_png(const Image& img) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgba.size() != static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 4) {
    throw std::runtime_error("cannot encode a " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                             " image with " + std::to_string(img.rgba.size()) + " bytes of RGBA data as a PNG");
  }
  // libpng's simplified API: no setjmp, the errors come back in `message`. The first call with
  // no buffer measures, the second writes.
  png_image p{};
  p.version = PNG_IMAGE_VERSION;
  p.width = static_cast<png_uint_32>(img.width);
  p.height = static_cast<png_uint_32>(img.height);
  p.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&p, nullptr, &size, 0, img.rgba.data(), 0, nullptr))
    throw std::runtime_error(std::string("cannot encode PNG: ") + p.message);
  std::vector<uint8_t> bytes(size);
  if (!png_image_write_to_memory(&p, bytes.data(), &size, 0, img.rgba.data(), 0, nullptr))
    throw std::runtime_error(std::string("cannot encode PNG: ") + p.message);
  bytes.resize(size);
  png_image_free(&p);
  return bytes;
}

}  // namespace rg1

// Capture: the .rg1cap format, replay reproducing every scene, and clear errors for bad files.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "rg1/regs.h"
#include "rtl_model/chip/functional_chip.h"
#include "sim/capture/capture.h"
#include "sim/render/render.h"
#include "sim/scene/loader.h"
#include "sim/render/functional_bus.h"

using namespace rg1;
namespace fs = std::filesystem;

namespace {

std::string tmp(const std::string& name) { return (fs::temp_directory_path() / ("rg1_test_" + name)).string(); }

std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}
void spit(const std::string& p, const std::string& b) { std::ofstream(p, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size())); }

}  // namespace

TEST(Capture, RoundTrip) {
  capture::Capture c;
  c.memory_bytes = 8u << 20;
  c.records = {{capture::Op::Write, regs::FB_SIZE, 123, 5}, {capture::Op::Read, regs::STATUS, 512, 1ull << 40}};
  const std::string p = tmp("roundtrip.rg1cap");
  capture::write_capture(p, c);
  const capture::Capture d = capture::read_capture(p);
  EXPECT_EQ(d.memory_bytes, c.memory_bytes);
  ASSERT_EQ(d.records.size(), 2u);
  EXPECT_EQ(d.records[1].op, capture::Op::Read);
  EXPECT_EQ(d.records[1].data, 512u);
  EXPECT_EQ(d.records[1].time_ps, 1ull << 40);
  fs::remove(p);
}

TEST(Capture, EveryTruncationAndCorruptionIsAClearError) {
  capture::Capture c;
  for (uint32_t i = 0; i < 20; ++i) c.records.push_back({capture::Op::Write, regs::MODELVIEW + 4 * (i % 16), i, i});
  const std::string p = tmp("trunc.rg1cap");
  capture::write_capture(p, c);
  const std::string whole = slurp(p);
  for (size_t n = 0; n < whole.size(); ++n) {
    spit(p, whole.substr(0, n));
    EXPECT_THROW(capture::read_capture(p), capture::CaptureError) << "length " << n;
  }
  for (size_t i = 0; i < whole.size(); i += 7) {
    std::string bad = whole;
    bad[i] = static_cast<char>(bad[i] ^ 0x5A);
    spit(p, bad);
    EXPECT_THROW(capture::read_capture(p), capture::CaptureError) << "byte " << i;
  }
  spit(p, "garbage that is not a capture at all, but long enough to hold a header");
  try {
    capture::read_capture(p);
    FAIL();
  } catch (const capture::CaptureError& e) {
    EXPECT_NE(std::string(e.what()).find("bad magic"), std::string::npos);
  }
  EXPECT_THROW(capture::read_capture(tmp("does_not_exist.rg1cap")), capture::CaptureError);
  fs::remove(p);
}

TEST(Capture, ReplayOfEverySceneReproducesTheImage) {
  int scenes = 0;
  for (const auto& e : fs::directory_iterator(std::string(RG1_SOURCE_DIR) + "/scenes")) {
    if (e.path().extension() != ".json") continue;
    const scene::Scene s = scene::load_scene(e.path().string());
    render::RenderOptions o;
    o.capture_path = tmp("scene.rg1cap");
    const render::RenderResult r = render::render_scene(s, o);
    const capture::Capture cap = capture::read_capture(o.capture_path);
    chip::FunctionalChip chip({cap.memory_bytes});
    render::FunctionalBus bus(chip);
    const capture::ReplayStats st = capture::replay(cap, bus);
    EXPECT_EQ(st.swaps, static_cast<size_t>(s.frames)) << e.path();
    Image img;
    img.rgba = chip.capture_front(img.width, img.height);
    EXPECT_EQ(img, r.frames.back()) << e.path();
    fs::remove(o.capture_path);
    ++scenes;
  }
  EXPECT_GE(scenes, 1);
}

TEST(Capture, ReplayStopsAtTheFirstDifferentRead) {
  capture::Capture c;
  c.records = {{capture::Op::Read, regs::ID, regs::ID_RESET, 0},
               {capture::Op::Write, regs::FB_SIZE, regs::fb_size::WIDTH.put(64) | regs::fb_size::HEIGHT.put(64), 0},
               {capture::Op::Read, regs::STATUS, 0x1234, 0}};
  chip::FunctionalChip chip;
  render::FunctionalBus bus(chip);
  try {
    capture::replay(c, bus);
    FAIL() << "a different read must stop the replay";
  } catch (const capture::ReplayMismatch& m) {
    EXPECT_EQ(m.index, 2u);
    EXPECT_NE(std::string(m.what()).find("STATUS"), std::string::npos);
  }
}

TEST(Capture, DescribeNamesRegistersAndFields) {
  EXPECT_EQ(capture::describe(3, {capture::Op::Write, regs::FB_SIZE, regs::fb_size::WIDTH.put(640) | regs::fb_size::HEIGHT.put(480), 2000000}),
            "#3 t=2.000000us W FB_SIZE = 0x01E00280 (WIDTH=640 HEIGHT=480)");
  EXPECT_EQ(capture::describe(0, {capture::Op::Write, regs::MODELVIEW + 4, 0x3F800000u, 0}),
            "#0 t=0.000000us W MODELVIEW[1] = 0x3F800000 (1)");
  EXPECT_EQ(capture::describe(1, {capture::Op::Read, 0x0FF0, 0xFFFFFFFFu, 0}), "#1 t=0.000000us R UNMAPPED[0x00000FF0] -> 0xFFFFFFFF");
}

namespace {

// The file's FNV-1a over header and records, so a test can change a field and still present a
// well-formed file: the check under test must be the field's own, not the hash.
void rehash(std::string& b) {
  uint32_t h = 2166136261u;
  for (size_t i = 0; i + 16 < b.size(); ++i) h = (h ^ static_cast<unsigned char>(b[i])) * 16777619u;
  for (int k = 0; k < 4; ++k) b[b.size() - 4 + static_cast<size_t>(k)] = static_cast<char>((h >> (8 * k)) & 0xFF);
}

std::string capture_error(const std::string& path) {
  try {
    capture::read_capture(path);
  } catch (const capture::CaptureError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Capture, FieldsDocumentedAsZeroAreChecked) {
  capture::Capture c;
  c.records = {{capture::Op::Write, regs::FB_SIZE, 1, 0}, {capture::Op::Read, regs::STATUS, 2, 0}};
  const std::string p = tmp("zero_fields.rg1cap");
  capture::write_capture(p, c);
  const std::string good = slurp(p);
  struct Case {
    size_t offset;
    const char* says;
  };
  // Header: flags at 16, reserved at 20; records from 24, 20 bytes each, padding at 1..3.
  const Case cases[] = {{16, "header flags are 0x00000001; version 1 defines none (0)"},
                        {20, "header reserved word is 0x00000001, must be 0"},
                        {24 + 1, "record 0 has non-zero padding bytes (must be 0)"},
                        {24 + 20 + 3, "record 1 has non-zero padding bytes (must be 0)"}};
  for (const Case& k : cases) {
    std::string bad = good;
    bad[k.offset] = 1;
    rehash(bad);
    spit(p, bad);
    EXPECT_NE(capture_error(p).find(k.says), std::string::npos) << capture_error(p);
  }
  std::string same = good;
  rehash(same);
  EXPECT_EQ(same, good);  // rehash is the writer's hash
  fs::remove(p);
}

TEST(Capture, NonRegularFilesAreRefused) {
  EXPECT_NE(capture_error("/dev/zero").find("/dev/zero: cannot open the capture: the path is a character device"), std::string::npos)
      << capture_error("/dev/zero");
  const std::string dir = fs::temp_directory_path().string();
  EXPECT_NE(capture_error(dir).find("the path is a directory, not a regular file"), std::string::npos) << capture_error(dir);
}

TEST(Capture, ZeroRecordsReadBackAsAnEmptyCapture) {
  // Well formed; rg1 replay refuses it in every fidelity alike (tests/cli CliError.Replay_*_EmptyCapture).
  const std::string p = tmp("empty.rg1cap");
  capture::write_capture(p, capture::Capture{});
  EXPECT_TRUE(capture::read_capture(p).records.empty());
  EXPECT_EQ(slurp(p), slurp(std::string(RG1_SOURCE_DIR) + "/tests/cli/empty.rg1cap"));
  fs::remove(p);
}

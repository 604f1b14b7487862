// Capture: the .rg1cap format, replay reproducing every scene, and clear errors for bad files.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "rg1/regs.h"
#include "rtl_model/chip/functional_chip.h"
#include "driver/validator.h"
#include "sim/capture/capture.h"
#include "sim/capture/trim_range.h"
#include "sim/render/render.h"
#include "sim/render/tunables.h"
#include "sim/scene/loader.h"
#include "sim/render/functional_bus.h"
#include "tests/common/temp_path.h"

using namespace rg1;
namespace fs = std::filesystem;

namespace {

std::string tmp(const std::string& name) { return rg1::test::temp_path("test_" + name).string(); }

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
    char value = 1;
  };
  // Header: flags at 16, the configuration's length at 20, the configuration from 24; records
  // after it, 20 bytes each: op, bus result, padding at 2..3.
  const size_t records = 24 + (static_cast<unsigned char>(good[20]) | static_cast<size_t>(static_cast<unsigned char>(good[21])) << 8);
  const Case cases[] = {{16, "offset 16: header flags are 0x00000001; version 3 defines none (0)"},
                        {records + 2, "record 0 has non-zero padding bytes (must be 0)"},
                        {records + 20 + 3, "record 1 has non-zero padding bytes (must be 0)"},
                        {records + 20 + 1, "record 1 has unknown bus result 7", 7},
                        {records, "record 0 has unknown op 9", 9}};
  for (const Case& k : cases) {
    std::string bad = good;
    bad[k.offset] = k.value;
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
  capture::Capture empty;
  empty.rg1_version = "test";  // the file in tests/cli does not change with the version
  capture::write_capture(p, empty);
  EXPECT_TRUE(capture::read_capture(p).records.empty());
  EXPECT_EQ(slurp(p), slurp(std::string(RG1_SOURCE_DIR) + "/tests/cli/empty.rg1cap"));
  fs::remove(p);
}

TEST(Capture, OldVersionIsAClearErrorWithFileAndOffset) {
  // A version 1 file as the rg1 before this one wrote it: 24-byte header, no configuration.
  std::string v1 = std::string("RG1CAP\r\n", 8);
  for (const uint32_t w : {1u, 4u << 20, 0u, 0u})
    for (int k = 0; k < 4; ++k) v1.push_back(static_cast<char>((w >> (8 * k)) & 0xFF));
  v1 += std::string("END!", 4) + std::string(12, '\0');
  const std::string p = tmp("v1.rg1cap");
  spit(p, v1);
  EXPECT_NE(capture_error(p).find(p + ": offset 8: capture format version 1"), std::string::npos) << capture_error(p);
  EXPECT_NE(capture_error(p).find("record it again with rg1 render --capture"), std::string::npos) << capture_error(p);
  fs::remove(p);
}

TEST(Capture, HeaderNamesTheFidelityTheChipAndTheVersion) {
  const scene::Scene s = scene::load_scene(std::string(RG1_SOURCE_DIR) + "/tests/cli/tiny.json");
  render::RenderOptions o;
  render::set_tunable(o, "clock_mhz", "66");
  render::set_tunable(o, "pipes", "2");
  o.capture_path = tmp("header.rg1cap");
  render::render_scene(s, o);
  const capture::Capture c = capture::read_capture(o.capture_path);
  EXPECT_EQ(c.fidelity, "functional");
  EXPECT_EQ(c.rg1_version, capture::tool_version());
  EXPECT_EQ(c.config, render::config_json(o));
  EXPECT_EQ(c.config["pipes"], 2);
  EXPECT_EQ(c.config["clock_mhz"], 66.0);
  fs::remove(o.capture_path);
}

TEST(Capture, DamageInTheHeaderConfigurationNamesItsOffset) {
  const std::string p = tmp("json.rg1cap");
  capture::write_capture(p, capture::Capture{});
  std::string b = slurp(p);
  ASSERT_EQ(b[24], '{');
  b[24] = 'x';
  rehash(b);
  spit(p, b);
  EXPECT_NE(capture_error(p).find(p + ": offset 24: the header's configuration is not JSON"), std::string::npos) << capture_error(p);
  const size_t n = static_cast<unsigned char>(b[20]) | static_cast<size_t>(static_cast<unsigned char>(b[21])) << 8;
  b.replace(24, n, "[]" + std::string(n - 2, ' '));  // JSON, but not an object
  rehash(b);
  spit(p, b);
  EXPECT_NE(capture_error(p).find("offset 24: the header's configuration is not a JSON object"), std::string::npos) << capture_error(p);
  fs::remove(p);
}

namespace {

std::string capture_error_of(const std::string& bytes) {
  try {
    capture::parse_capture(bytes, "x");
  } catch (const capture::CaptureError& e) {
    return e.what();
  }
  return "no error";
}

capture::Capture demo_capture(render::Fidelity f = render::Fidelity::Functional, int frames = 2, int swap_interval = -1) {
  scene::Scene s = scene::load_scene(std::string(RG1_SOURCE_DIR) + "/scenes/demo.json");
  s.frames = frames;
  if (swap_interval >= 0) s.state.swap_interval = swap_interval;
  render::RenderOptions o;
  o.fidelity = f;
  o.capture_path = tmp("demo.rg1cap");
  render::render_scene(s, o);
  capture::Capture c = capture::read_capture(o.capture_path);
  fs::remove(o.capture_path);
  return c;
}

size_t count_writes(const capture::Capture& c, uint32_t addr, size_t end) {
  size_t n = 0;
  for (size_t i = 0; i < end; ++i) n += c.records[i].op == capture::Op::Write && c.records[i].addr == addr;
  return n;
}

}  // namespace

TEST(Capture, TheDriverMarksEveryDrawAndFrame) {
  const capture::Capture c = demo_capture();
  std::vector<uint32_t> draws, frames;
  for (size_t i = 0; i < c.records.size(); ++i) {
    const capture::Record& r = c.records[i];
    if (r.op != capture::Op::Mark) continue;
    (r.addr == static_cast<uint32_t>(driver::Mmio::Mark::kDraw) ? draws : frames).push_back(r.data);
  }
  // The demo draws 3 objects a frame; marks are numbered from 0 in order.
  ASSERT_EQ(draws.size(), 6u);
  ASSERT_EQ(frames.size(), 2u);
  for (size_t k = 0; k < draws.size(); ++k) EXPECT_EQ(draws[k], k);
  for (size_t k = 0; k < frames.size(); ++k) EXPECT_EQ(frames[k], k);
  EXPECT_EQ(count_writes(c, regs::CMD_DRAW, c.records.size()), draws.size());
  // A stop takes in exactly its draw's CMD_DRAW or its frame's CMD_SWAP.
  for (uint64_t k = 0; k < 6; ++k) {
    const size_t end = capture::stop_end(c, {capture::StopAt::Kind::kDraw, k}, "demo");
    EXPECT_EQ(count_writes(c, regs::CMD_DRAW, end), k + 1);
    EXPECT_EQ(c.records[end - 1].addr, regs::CMD_DRAW);
  }
  const size_t f0 = capture::stop_end(c, capture::parse_stop("frame:0"), "demo");
  EXPECT_EQ(count_writes(c, regs::CMD_SWAP, f0), 1u);
  EXPECT_EQ(c.records[f0 - 1].addr, regs::CMD_SWAP);
  EXPECT_EQ(capture::stop_end(c, capture::parse_stop("record:17"), "demo"), 17u);
  try {
    capture::stop_end(c, capture::parse_stop("draw:6"), "demo");
    FAIL();
  } catch (const capture::CaptureError& e) {
    EXPECT_NE(std::string(e.what()).find("there is no draw 6: the capture marks 6 draws"), std::string::npos) << e.what();
  }
  EXPECT_THROW(capture::parse_stop("draw:x"), std::invalid_argument);
  EXPECT_THROW(capture::parse_stop("triangle:1"), std::invalid_argument);
}

// A range that starts mid-capture: the trimmed file (set-up, then the range's records) replayed on
// a fresh chip leaves it as the whole capture left it at the range's end: memory, every state
// register, the buffer on display, the image shown.
TEST(Capture, ARangeTrimmedFromMidCaptureReplaysToTheSameStateAtItsEnd) {
  const capture::Capture c = demo_capture();
  auto registers = [](const chip::FunctionalChip& k) {
    std::vector<uint32_t> v;
    for (uint32_t i = 0; i < regs::kRegTableSize; ++i)
      if (regs::kRegTable[i].path == regs::Path::kFifo) v.push_back(k.processor().reg(regs::kRegTable[i].addr));
    return v;
  };
  auto memory = [](const chip::FunctionalChip& k) {
    const core::VideoMemory& m = k.processor().memory();
    return std::vector<uint8_t>(m.raw(0), m.raw(0) + m.size());
  };
  const std::pair<const char*, const char*> ranges[] = {{"draw:1", "draw:4"}, {"frame:0", ""}, {"draw:0", "frame:0"}, {"record:7", "draw:2"}};
  for (const auto& [from, to] : ranges) {
    SCOPED_TRACE(std::string(from) + " .. " + (*to ? to : "end"));
    const size_t begin = capture::stop_end(c, capture::parse_stop(from), "demo");
    const size_t end = *to ? capture::stop_end(c, capture::parse_stop(to), "demo") : c.records.size();
    const std::string p = tmp("range.rg1cap");
    capture::write_capture(p, capture::trim_range(c, begin, end, "demo"));
    const capture::Capture t = capture::read_capture(p);
    fs::remove(p);
    const size_t set_up = capture::prologue_records(t);
    ASSERT_GT(set_up, 0u);
    EXPECT_EQ(t.records.size(), set_up + (end - begin));
    EXPECT_EQ(t.trimmed["from"], begin);
    chip::FunctionalChip whole({c.memory_bytes}), trimmed({c.memory_bytes});
    render::FunctionalBus whole_bus(whole), trimmed_bus(trimmed);
    capture::ReplayOptions ro;
    ro.end = end;
    capture::replay(c, whole_bus, ro);
    capture::ReplayOptions untimed;
    untimed.strict = false;
    const capture::ReplayStats st = capture::replay(t, trimmed_bus, untimed);
    EXPECT_EQ(st.bus_errors + st.bad_values, 0u);
    EXPECT_TRUE(memory(whole) == memory(trimmed));
    EXPECT_EQ(registers(whole), registers(trimmed));
    EXPECT_EQ(whole.processor().front_buffer(), trimmed.processor().front_buffer());
    int w0 = 0, h0 = 0, w1 = 0, h1 = 0;
    EXPECT_TRUE(whole.capture_front(w0, h0) == trimmed.capture_front(w1, h1));
    // Only the range's draws were drawn by the trimmed replay.
    EXPECT_EQ(count_writes(t, regs::CMD_DRAW, t.records.size()), count_writes(c, regs::CMD_DRAW, end) - count_writes(c, regs::CMD_DRAW, begin));
  }
  // The prologue itself passes the validator's rules (FIFO credit, BUFFER_COUNT's placed buffers).
  const capture::Capture t = capture::trim_range(c, capture::stop_end(c, capture::parse_stop("frame:0"), "demo"), c.records.size(), "demo");
  driver::AccessRules rules;
  for (size_t i = 0; i < capture::prologue_records(t); ++i) {
    const capture::Record& r = t.records[i];
    if (r.op == capture::Op::Write) {
      EXPECT_EQ(rules.check_write(r.addr, r.data), "") << capture::describe(i, r);
    } else if (r.op == capture::Op::Read) {
      EXPECT_EQ(rules.check_read(r.addr), "");
      rules.read_done(r.addr, r.data, static_cast<driver::BusResult>(r.result));
    }
  }
}

// Version 3 writes a run of identical, evenly spaced reads (the driver's FIFO-credit polls of
// STATUS) as one read and a repeat record, and reads it back as every one of them.
TEST(Capture, RunsOfIdenticalPollsAreStoredOnceAndReadBackWhole) {
  // At swap interval 0 the driver polls STATUS for FIFO credit while the chip draws.
  const capture::Capture c = demo_capture(render::Fidelity::Approx, 10, 0);
  size_t reads = 0;
  for (const capture::Record& r : c.records) reads += r.op == capture::Op::Read;
  ASSERT_GT(reads, c.records.size() / 2);  // the polls are most of the records
  const std::string b = capture::serialize_capture(c);
  EXPECT_LT(b.size(), c.records.size() * 20 / 10) << "runs of polls were not collapsed";
  const capture::Capture d = capture::parse_capture(b, "runs");
  ASSERT_EQ(d.records.size(), c.records.size());
  for (size_t i = 0; i < c.records.size(); ++i) {
    const capture::Record &x = c.records[i], &y = d.records[i];
    ASSERT_TRUE(x.op == y.op && x.addr == y.addr && x.data == y.data && x.time_ps == y.time_ps && x.result == y.result)
        << capture::describe(i, x) << " read back as " << capture::describe(i, y);
  }
  // Reads that differ in value, address or spacing are not merged.
  capture::Capture e;
  e.records = {{capture::Op::Read, regs::STATUS, 1, 100}, {capture::Op::Read, regs::STATUS, 1, 110}, {capture::Op::Read, regs::STATUS, 1, 125},
               {capture::Op::Read, regs::STATUS, 2, 135}, {capture::Op::Read, regs::ID, 2, 145}, {capture::Op::Read, regs::STATUS, 7, 150},
               {capture::Op::Read, regs::STATUS, 7, 160}, {capture::Op::Read, regs::STATUS, 7, 170}};
  const capture::Capture f = capture::parse_capture(capture::serialize_capture(e), "few");
  ASSERT_EQ(f.records.size(), e.records.size());
  for (size_t i = 0; i < e.records.size(); ++i) EXPECT_EQ(f.records[i].time_ps, e.records[i].time_ps) << i;
  EXPECT_EQ(capture::serialize_capture(e).size(), capture::serialize_capture(capture::Capture{}).size() + 7 * 20);
}

// A version 2 file (no repeat records) still reads; a repeat record in one is an unknown op,
// and a damaged repeat in version 3 is a clear error, not a huge allocation.
TEST(Capture, Version2StillReadsAndDamagedRepeatsAreClearErrors) {
  capture::Capture c;
  c.records = {{capture::Op::Write, regs::FB_SIZE, 123, 5}, {capture::Op::Read, regs::STATUS, 512, 10}};
  std::string b = capture::serialize_capture(c);
  b[8] = 2;
  rehash(b);
  EXPECT_EQ(capture::parse_capture(b, "v2").records.size(), 2u);
  capture::Capture r;
  r.records = {{capture::Op::Read, regs::STATUS, 5, 10}, {capture::Op::Read, regs::STATUS, 5, 20}, {capture::Op::Read, regs::STATUS, 5, 30}};
  std::string v3 = capture::serialize_capture(r);
  const size_t repeat_at = v3.size() - 16 - 20;  // the last record before the trailer
  ASSERT_EQ(v3[repeat_at], 5);
  std::string v2 = v3;
  v2[8] = 2;
  rehash(v2);
  EXPECT_NE(capture_error_of(v2).find("unknown op 5"), std::string::npos) << capture_error_of(v2);
  std::string huge = v3;
  huge[repeat_at + 7] = '\x7f';  // repeat count 0x7f000002
  rehash(huge);
  EXPECT_NE(capture_error_of(huge).find("the capture would hold more than"), std::string::npos) << capture_error_of(huge);
  std::string orphan = v3;
  orphan[repeat_at - 20] = 1;  // the record before becomes a write
  rehash(orphan);
  EXPECT_NE(capture_error_of(orphan).find("repeats a record that is not a read"), std::string::npos) << capture_error_of(orphan);
}

TEST(Capture, ARangeMustStartBeforeItEnds) {
  const capture::Capture c = demo_capture();
  const size_t d1 = capture::stop_end(c, capture::parse_stop("draw:1"), "demo");
  const size_t d3 = capture::stop_end(c, capture::parse_stop("draw:3"), "demo");
  try {
    capture::trim_range(c, d3, d1, "demo");
    FAIL();
  } catch (const capture::CaptureError& e) {
    EXPECT_NE(std::string(e.what()).find("its start must come first"), std::string::npos) << e.what();
  }
  EXPECT_THROW(capture::trim_range(c, 0, c.records.size() + 1, "demo"), capture::CaptureError);
  // A range from the start is the plain trim: no set-up.
  EXPECT_EQ(capture::prologue_records(capture::trim_range(c, 0, d1, "demo")), 0u);
  // Trimming a trimmed capture's middle again is refused with advice.
  const capture::Capture t = capture::trim_range(c, d1, d3, "demo");
  EXPECT_THROW(capture::trim_range(t, capture::prologue_records(t) + 1, t.records.size(), "t"), capture::CaptureError);
}

TEST(Capture, AStopAndItsTrimLeaveTheChipAsTheFullReplayHadItThere) {
  const capture::Capture c = demo_capture();
  const size_t end = capture::stop_end(c, capture::parse_stop("draw:4"), "demo");  // frame 1's second draw
  chip::FunctionalChip stopped({c.memory_bytes}), trimmed({c.memory_bytes}), whole({c.memory_bytes});
  render::FunctionalBus stopped_bus(stopped), trimmed_bus(trimmed), whole_bus(whole);
  capture::ReplayOptions ro;
  ro.end = end;
  const capture::ReplayStats st = capture::replay(c, stopped_bus, ro);
  EXPECT_EQ(st.draws, 5u);
  EXPECT_EQ(st.swaps, 1u);
  const std::string p = tmp("trimmed.rg1cap");
  capture::write_capture(p, capture::trim(c, end));
  const capture::Capture t = capture::read_capture(p);
  EXPECT_EQ(t.records.size(), end);
  EXPECT_EQ(t.config, c.config);
  capture::replay(t, trimmed_bus);
  capture::replay(c, whole_bus);
  auto memory = [](const chip::FunctionalChip& k) {
    const core::VideoMemory& m = k.processor().memory();
    return std::vector<uint8_t>(m.raw(0), m.raw(0) + m.size());
  };
  EXPECT_EQ(memory(stopped), memory(trimmed));
  EXPECT_EQ(stopped.processor().counters().v, trimmed.processor().counters().v);
  // The stop is before the end: the full replay drew one more object and swapped once more.
  EXPECT_NE(memory(stopped), memory(whole));
  EXPECT_EQ(whole.processor().counters().get(regs::Counter::SWAPS), 2u);
  EXPECT_EQ(stopped.processor().counters().get(regs::Counter::SWAPS), 1u);
  fs::remove(p);
}

TEST(Capture, AnUntimedReplayListsTimeDependentReadsAndStopsAtOthers) {
  capture::Capture c;
  c.records = {{capture::Op::Read, regs::STATUS, 0x1234, 0},
               {capture::Op::Read, regs::VSYNC_COUNT, 77, 0},
               {capture::Op::Write, regs::MEMORY_BASE, 0xCAFEF00Du, 0},
               {capture::Op::Read, regs::MEMORY_BASE, 0xCAFEF00Du, 0},
               {capture::Op::Read, regs::MEMORY_BASE, 0x0BADu, 0}};
  chip::FunctionalChip strict_chip, untimed_chip;
  render::FunctionalBus strict_bus(strict_chip), untimed_bus(untimed_chip);
  try {
    capture::replay(c, strict_bus);
    FAIL();
  } catch (const capture::ReplayMismatch& m) {
    EXPECT_EQ(m.index, 0u);
  }
  capture::ReplayOptions ro;
  ro.strict = false;
  try {
    capture::replay(c, untimed_bus, ro);
    FAIL() << "video memory does not depend on time: a different word stops even an untimed replay";
  } catch (const capture::ReplayMismatch& m) {
    EXPECT_EQ(m.index, 4u);
  }
  ro.end = 4;
  const capture::ReplayStats st = capture::replay(c, untimed_bus, ro);
  EXPECT_EQ(st.reads_differed, 2u);
  ASSERT_EQ(st.differences.size(), 2u);
  EXPECT_NE(st.differences[1].find("VSYNC_COUNT"), std::string::npos) << st.differences[1];
  EXPECT_TRUE(capture::time_dependent_read(regs::STATUS));
  EXPECT_FALSE(capture::time_dependent_read(regs::ID));
  EXPECT_FALSE(capture::time_dependent_read(regs::MEMORY_BASE + 64));
}

TEST(Capture, ReplayCountsAndNamesWhatTheChipRefused) {
  const uint32_t bad_cull = regs::render_ctrl::CULL.put(3);
  capture::Capture c;
  c.records = {{capture::Op::Write, regs::RENDER_CTRL, bad_cull, 0, static_cast<uint8_t>(driver::BusResult::kBadValue)},
               {capture::Op::Read, 0x0FF0, 0xFFFFFFFFu, 0, static_cast<uint8_t>(driver::BusResult::kBusError)}};
  chip::FunctionalChip chip;
  render::FunctionalBus bus(chip);
  const capture::ReplayStats st = capture::replay(c, bus);
  EXPECT_EQ(st.bad_values, 1u);
  EXPECT_EQ(st.bus_errors, 1u);
  ASSERT_EQ(st.refused.size(), 2u);
  EXPECT_NE(st.refused[0].find("RENDER_CTRL"), std::string::npos) << st.refused[0];
  EXPECT_NE(st.refused[0].find("bad value"), std::string::npos) << st.refused[0];
  // Recorded as taken, refused in the replay: a difference, named.
  c.records[0].result = 0;
  chip::FunctionalChip again;
  render::FunctionalBus again_bus(again);
  try {
    capture::replay(c, again_bus);
    FAIL();
  } catch (const capture::ReplayMismatch& m) {
    EXPECT_NE(std::string(m.what()).find("the bus answered bad value, recorded ok"), std::string::npos) << m.what();
  }
}

TEST(Capture, DescribeNamesEnumValuesMarksAndWaits) {
  using namespace regs;
  const uint32_t rc = render_ctrl::CULL.put(1) | render_ctrl::DEPTH_TEST.put(1) | render_ctrl::DEPTH_FUNC.put(3);
  EXPECT_EQ(capture::describe(2, {capture::Op::Write, RENDER_CTRL, rc, 0}),
            "#2 t=0.000000us W RENDER_CTRL = 0x00000069 (CULL=BACK FLAT=0 DEPTH_TEST=1 DEPTH_WRITE=0 DEPTH_FUNC=LEQUAL)");
  EXPECT_EQ(capture::describe(5, {capture::Op::Mark, static_cast<uint32_t>(driver::Mmio::Mark::kDraw), 3, 1000000}),
            "#5 t=1.000000us -- draw 3");
  EXPECT_EQ(capture::describe(6, {capture::Op::Wait, 1000000000u, 0, 0, 1}),
            "#6 t=0.000000us wait for the interrupt line (<= 1000.000us): woke");
  EXPECT_EQ(capture::describe(7, {capture::Op::Write, RENDER_CTRL, render_ctrl::CULL.put(3), 0, 2}),
            "#7 t=0.000000us W RENDER_CTRL = 0x00000003 (CULL=3 FLAT=0 DEPTH_TEST=0 DEPTH_WRITE=0 DEPTH_FUNC=NEVER) [bad value]");
}

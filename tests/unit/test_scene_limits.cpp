// Every input bounded (docs/robustness.md): the scene and OBJ readers refuse files that are not
// regular files and enforce the limits of sim/input/limits.h at the line and column of the
// offending value; messages survive control characters; strings must be UTF-8.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/input/input_file.h"
#include "sim/input/limits.h"
#include "sim/scene/loader.h"
#include "sim/scene/obj.h"
#include "rtl_model/regs/reg_info.h"

namespace fs = std::filesystem;
using namespace rg1::scene;
namespace limits = rg1::limits;

namespace {

const char* kCube = R"("objects": [ { "mesh": { "builtin": "cube" } } ])";

SceneError scene_error(const std::string& text, const std::string& base_dir = "") {
  try {
    parse_scene(text, "test.json", base_dir);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed without an error:\n" << text;
  return SceneError(SourcePos{}, "");
}

SceneError obj_error(const std::string& text) {
  try {
    parse_obj(text, "test.obj");
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed without an error";
  return SceneError(SourcePos{}, "");
}

SceneError load_error(const std::string& path) {
  try {
    load_scene(path);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "loaded without an error: " << path;
  return SceneError(SourcePos{}, "");
}

bool contains(const std::string& s, const std::string& phrase) { return s.find(phrase) != std::string::npos; }

// Reaching a 4-million-triangle limit means building 4 million triangles: seconds in a release
// build, much more under ASan. These run with RG1_FULL_LIMITS=1 (docs/robustness.md); the
// scene-wide limit itself is held in every run by SceneTrianglesAreBounded.
bool full_limits() {
  const char* v = std::getenv("RG1_FULL_LIMITS");
  return v != nullptr && std::string(v) == "1";
}

// A scratch folder of its own per test, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("rg1_limits_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name, const std::string& text) const {
    const fs::path p = path / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
};

}  // namespace

// ---- non-regular files ------------------------------------------------------------------------

TEST(SceneLimits, SceneThatIsADirectoryIsRefused) {
  TempDir d;
  const SceneError e = load_error(d.path.string());
  EXPECT_EQ(e.line(), 0);
  EXPECT_TRUE(contains(e.what(), "cannot open scene file: the path is a directory, not a regular file")) << e.what();
}

TEST(SceneLimits, SceneThatIsADeviceIsRefused) {
  const SceneError e = load_error("/dev/zero");
  EXPECT_TRUE(contains(e.what(), "/dev/zero: error: cannot open scene file: the path is a character device")) << e.what();
}

TEST(SceneLimits, ObjThatIsADeviceIsRefusedAtItsReference) {
  const SceneError e = scene_error("{\n  \"objects\": [ { \"mesh\": { \"obj\": \"/dev/zero\" } } ]\n}\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 35);
  EXPECT_TRUE(contains(e.message(), "cannot open OBJ file '/dev/zero': the path is a character device, not a regular file"))
      << e.what();
}

TEST(SceneLimits, ObjThatIsADirectoryIsRefusedNotEmpty) {
  TempDir d;
  const SceneError e = scene_error("{ \"objects\": [ { \"mesh\": { \"obj\": \"sub\" } } ] }", d.path.string());
  // Before, a directory read as an empty file and was reported as having no faces.
  fs::create_directories(d.path / "sub");
  const SceneError e2 = scene_error("{ \"objects\": [ { \"mesh\": { \"obj\": \"sub\" } } ] }", d.path.string());
  EXPECT_TRUE(contains(e.message(), "No such file or directory")) << e.what();
  EXPECT_TRUE(contains(e2.message(), "the path is a directory, not a regular file")) << e2.what();
  EXPECT_FALSE(contains(e2.message(), "no faces")) << e2.what();
}

TEST(SceneLimits, FifoIsRefusedWithoutBlocking) {
  TempDir d;
  const std::string fifo = (d.path / "pipe.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const SceneError e = load_error(fifo);
  EXPECT_TRUE(contains(e.what(), "a FIFO (named pipe), not a regular file")) << e.what();
}

TEST(SceneLimits, ReaderBoundsTheBytes) {
  TempDir d;
  const std::string p = d.file("big.txt", std::string(5000, 'x'));
  const rg1::input::FileText small = rg1::input::read_file(p, 4999, "scene file");
  EXPECT_TRUE(small.bytes.empty());
  EXPECT_EQ(small.error, "the file has 5000 bytes, over the limit for a scene file (4999 bytes)");
  const rg1::input::FileText fits = rg1::input::read_file(p, 5000, "scene file");
  EXPECT_EQ(fits.error, "");
  EXPECT_EQ(fits.bytes.size(), 5000u);
}

TEST(SceneLimits, ProcFileOfSizeZeroIsReadToItsEnd) {
  // /proc files report size 0 but have content: the reader reads on, within the bound.
  const rg1::input::FileText t = rg1::input::read_file("/proc/self/status", 1 << 20, "scene file");
  EXPECT_EQ(t.error, "");
  EXPECT_TRUE(contains(t.bytes, "Name:"));
  const rg1::input::FileText cut = rg1::input::read_file("/proc/self/status", 16, "scene file");
  EXPECT_TRUE(contains(cut.error, "the file has more than 16 bytes")) << cut.error;
}

// ---- one limit per quantity -----------------------------------------------------------------

TEST(SceneLimits, ViewportLimitIsTheChipsFbSizeLimit) {
  EXPECT_EQ(limits::kMaxViewport, 2048);  // rg1_regs.json, FB_SIZE "max:WIDTH:2048"
  const Scene s = parse_scene("{ \"viewport\": { \"width\": 2048, \"height\": 2048 }, " + std::string(kCube) + " }", "t.json", "");
  EXPECT_EQ(s.viewport.width, 2048);
  const SceneError e = scene_error("{ \"viewport\": { \"width\": 2049, \"height\": 16 }, " + std::string(kCube) + " }");
  EXPECT_EQ(e.column(), 26);
  EXPECT_TRUE(contains(e.message(), "viewport.width: must be from 1 to 2048, got 2049")) << e.what();
}

// Frames in flight: the loader, the driver and the chip take BUFFER_COUNT's rules (min:2 max:3).
TEST(SceneLimits, BufferCountIsTheChipsBufferCountRule) {
  EXPECT_EQ(limits::kMinBuffers, 2);
  EXPECT_EQ(limits::kMaxBuffers, 3);
  const rg1::regs::RegInfo* reg = rg1::regs::find_register(rg1::regs::BUFFER_COUNT);
  ASSERT_NE(reg, nullptr);
  for (int n = 0; n <= limits::kMaxBuffers + 1; ++n) {
    const std::string text = "{ \"state\": { \"buffers\": " + std::to_string(n) + " }, " + std::string(kCube) + " }";
    const bool in_range = n >= limits::kMinBuffers && n <= limits::kMaxBuffers;
    EXPECT_EQ(rg1::regs::check_value(*reg, static_cast<uint32_t>(n)) == nullptr, in_range) << n;
    if (in_range) {
      EXPECT_EQ(parse_scene(text, "t.json", "").state.buffers, n);
    } else {
      const SceneError e = scene_error(text);
      EXPECT_EQ(e.column(), 25) << e.what();
      EXPECT_TRUE(contains(e.message(), "state.buffers: must be from 2 to 3, got " + std::to_string(n))) << e.what();
    }
  }
}

TEST(SceneLimits, SwapIntervalIsCmdSwapIntervalsRange) {
  // The loader, the sweep and rg1 render all take the chip's own range, so a scene the chip can
  // run is never refused and one it cannot is refused at the scene's line.
  EXPECT_EQ(limits::kMaxSwapInterval, 15);
  for (int n : {0, 4, 5, limits::kMaxSwapInterval, limits::kMaxSwapInterval + 1}) {
    const std::string text = "{ \"state\": { \"swap_interval\": " + std::to_string(n) + " }, " + std::string(kCube) + " }";
    if (n <= limits::kMaxSwapInterval) {
      EXPECT_EQ(parse_scene(text, "t.json", "").state.swap_interval, n);
    } else {
      const SceneError e = scene_error(text);
      EXPECT_TRUE(contains(e.message(), "state.swap_interval: must be from 0 to 15, got 16")) << e.what();
    }
  }
}

TEST(SceneLimits, ViewportPositionIsKeptForLaterErrors) {
  const Scene s = parse_scene("{\n  \"viewport\": { \"width\": 64, \"height\": 64 },\n" + std::string(kCube) + " }", "t.json", "");
  EXPECT_EQ(format_pos(s.viewport_at), "t.json:2:15");
  const Scene d = parse_scene("{ " + std::string(kCube) + " }", "t.json", "");
  EXPECT_EQ(format_pos(d.viewport_at), "t.json:1:1");
}

TEST(SceneLimits, MeshPositionIsKeptForLaterErrors) {
  // Each mesh keeps where the file defines it, listed or inline, so a mesh the board cannot hold
  // is reported at its own line (CliError.Render_MeshTooBig*).
  const Scene s = parse_scene(R"({ "meshes": [ {"name": "a", "builtin": "cube"},
    {"name": "b", "builtin": "plane"} ],
  "objects": [ {"mesh": "b"},
    {"mesh": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 2]}} ] })",
                              "t.json", "");
  ASSERT_EQ(s.meshes.size(), 3u);
  EXPECT_EQ(format_pos(s.meshes[0].defined_at), "t.json:1:15");
  EXPECT_EQ(s.meshes[0].defined_as, "meshes[0]");
  EXPECT_EQ(format_pos(s.meshes[1].defined_at), "t.json:2:5");
  EXPECT_EQ(s.meshes[1].defined_as, "meshes[1]");
  EXPECT_EQ(format_pos(s.meshes[2].defined_at), "t.json:4:14");
  EXPECT_EQ(s.meshes[2].defined_as, "objects[1].mesh");
}

TEST(SceneLimits, LinearFogWithStartEqualToEndIsAStep) {
  // docs/arithmetic.md defines it (a step at d = start), so the loader takes it.
  const Scene s = parse_scene("{ \"fog\": { \"mode\": \"linear\", \"start\": 4, \"end\": 4 }, " + std::string(kCube) + " }", "t.json", "");
  EXPECT_EQ(s.fog.mode, FogMode::Linear);
  EXPECT_EQ(s.fog.start, 4.0);
  EXPECT_EQ(s.fog.end, 4.0);
}

TEST(SceneLimits, FramesAreBounded) {
  const SceneError e = scene_error("{ \"frames\": 1000001, " + std::string(kCube) + " }");
  EXPECT_TRUE(contains(e.message(), "frames: must be from 1 to 1000000")) << e.what();
}

TEST(SceneLimits, SceneTrianglesAreBounded) {
  // A 1024 x 1024 sphere is 2 095 104 triangles; three objects drawing it are over the 4 194 304
  // of a scene, and the third is refused where it is written.
  const std::string sphere = R"({ "mesh": "s" })";
  const SceneError e = scene_error(R"({ "meshes": [ { "name": "s", "builtin": "sphere", "segments": 1024, "rings": 1024 } ],
  "objects": [ )" + sphere + ", " + sphere + ", " + sphere + " ] }");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 50);
  EXPECT_TRUE(contains(e.message(), "objects[2]: the scene reaches 6285312 triangles with this object; the limit is 4194304"))
      << e.what();
}

TEST(SceneLimits, MeshesHeldButNotDrawnCountToo) {
  if (!full_limits()) GTEST_SKIP() << "builds 6 million triangles; set RG1_FULL_LIMITS=1";
  std::string meshes;
  for (int i = 0; i < 3; ++i) meshes += std::string(i ? ", " : "") + R"({ "builtin": "plane", "subdivisions": 1024 })";
  const SceneError e = scene_error("{ \"meshes\": [ " + meshes + " ], " + std::string(kCube) + " }");
  EXPECT_TRUE(contains(e.message(), "meshes[2]: the scene's meshes reach 6291456 triangles with this one")) << e.what();
}

// ---- OBJ limits -------------------------------------------------------------------------------

TEST(SceneLimits, ObjFaceCornersAreBounded) {
  std::string v, f = "f";
  for (int i = 1; i <= 300; ++i) {
    v += "v " + std::to_string(i) + " 0 " + std::to_string(i % 7) + "\n";
    f += " " + std::to_string(i);
  }
  const SceneError e = obj_error(v + f + "\n");
  EXPECT_EQ(e.line(), 301);
  EXPECT_TRUE(contains(e.message(), "a face ('f') has more than 256 corners, the limit")) << e.what();
  // 256 corners are fine: 254 triangles.
  std::string f256 = "f";
  for (int i = 1; i <= 256; ++i) f256 += " " + std::to_string(i);
  EXPECT_EQ(parse_obj(v + f256 + "\n", "t.obj").indices.size(), 3u * 254u);
}

TEST(SceneLimits, TenMillionCornerFaceIsRefusedQuickly) {
  // The issue's case: a 10-million-corner face once made the golden model run unbounded. It is
  // refused at the 257th corner, without building a 10-million-token list.
  std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
  text.reserve(text.size() + 20000000);
  for (int i = 0; i < 10000000; ++i) text += (i % 3 == 0) ? " 1" : (i % 3 == 1 ? " 2" : " 3");
  const SceneError e = obj_error(text + "\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.column(), 2 + 2 * 256 + 1);
}

TEST(SceneLimits, ObjTrianglesAreBounded) {
  if (!full_limits()) GTEST_SKIP() << "parses 4 million triangles; set RG1_FULL_LIMITS=1";
  // 4 194 305 triangles as faces of 256 corners (254 triangles each) on 256 vertices.
  std::string text;
  for (int i = 0; i < 256; ++i) text += "v " + std::to_string(i) + " " + std::to_string(i * i % 17) + " 0\n";
  std::string face = "f";
  for (int i = 1; i <= 256; ++i) face += " " + std::to_string(i);
  face += "\n";
  const int faces = static_cast<int>(limits::kMaxSceneTriangles / 254) + 1;
  for (int k = 0; k < faces; ++k) text += face;
  const SceneError e = obj_error(text);
  EXPECT_EQ(e.line(), 256 + faces);
  EXPECT_TRUE(contains(e.message(), "the OBJ file reaches 4194556 triangles at this face; the limit is 4194304")) << e.what();
}

// ---- messages and encodings -------------------------------------------------------------------

TEST(SceneLimits, NulInAKeyDoesNotCutTheMessage) {
  const SceneError e = scene_error("{ \"a\\u0000b\": 1, " + std::string(kCube) + " }");
  const std::string what = e.what();  // as printed: a C string
  EXPECT_TRUE(contains(std::string(what.c_str()), "unknown key 'a\\u0000b' at the top level")) << what;
  EXPECT_TRUE(contains(std::string(what.c_str()), "(valid keys:")) << what;
  EXPECT_EQ(what.find('\0'), std::string::npos);
}

TEST(SceneLimits, NulInAnObjLineDoesNotCutTheMessage) {
  const SceneError e = obj_error(std::string("v 0 0 0\nfo\0o 1 2 3\n", 19));
  const std::string what = e.what();
  EXPECT_TRUE(contains(std::string(what.c_str()), "unknown OBJ statement 'fo\\u0000o'; expected v, vn")) << what;
  EXPECT_EQ(what.find('\0'), std::string::npos);
}

TEST(SceneLimits, InvalidUtf8InAStringIsAnError) {
  struct Case {
    std::string bytes;
    const char* why;
  };
  const Case cases[] = {
      {"\xFF", "cannot start a character"},      {"\x80", "cannot start a character"},
      {"\xC0\xAF", "cannot start a character"},  // overlong '/'
      {"\xE2\x82", "cut short or malformed"},    // euro sign missing its last byte
      {"\xED\xA0\x80", "cut short or malformed"},  // a surrogate
      {"\xF4\x90\x80\x80", "cut short or malformed"},  // above U+10FFFF
      {"\xF0\x82\x82\xAC", "cut short or malformed"},  // overlong euro sign
  };
  for (const Case& c : cases) {
    const SceneError e = scene_error("{ \"objects\": [ { \"name\": \"x" + c.bytes + "\", \"mesh\": { \"builtin\": \"cube\" } } ] }");
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 28) << e.what();
    EXPECT_TRUE(contains(e.message(), "invalid UTF-8 in a string")) << e.what();
    EXPECT_TRUE(contains(e.message(), c.why)) << e.what();
  }
  // Valid multi-byte characters of every length are kept as written.
  const Scene s = parse_scene("{ \"objects\": [ { \"name\": \"\xC3\xA9\xE2\x82\xAC\xF0\x9F\x99\x82\", \"mesh\": { \"builtin\": \"cube\" } } ] }", "t.json", "");
  EXPECT_EQ(s.objects[0].name, "\xC3\xA9\xE2\x82\xAC\xF0\x9F\x99\x82");
}

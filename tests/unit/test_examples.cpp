// Examples.*: the spinning-cube example (examples/cube.h, the very program the kit's users read
// first) saves its last frame, and that frame is judged against the golden model by the error
// bound of docs/arithmetic.md, as rg1 render --check judges a scene. The golden model gets the
// example's own matrices in double precision, its mesh, light and material, so nothing but the
// chip's arithmetic stands between the two images.
//
// scripts/examples.sh runs this test again with RG1_EXAMPLE_PPM naming the frame the example
// built against the installed kit saved, so that binary's output is held to the same bound.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "examples/cube.h"
#include "platform/functional_board.h"
#include "sim/golden/golden.h"
#include "sim/render/accuracy.h"
#include "tests/common/temp_path.h"

using namespace rg1;
namespace fs = std::filesystem;

namespace {

constexpr int kFrames = 30;  // what scripts/examples.sh runs

// A binary PPM (P6, maxval 255) as written by example::save_ppm, as an RGBA image.
Image read_ppm(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string magic;
  int w = 0, h = 0, maxval = 0;
  f >> magic >> w >> h >> maxval;
  f.get();
  if (!f || magic != "P6" || maxval != 255) throw std::runtime_error(path + ": not a P6 PPM with maxval 255");
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 255);
  for (size_t p = 0; p < img.rgba.size(); p += 4) f.read(reinterpret_cast<char*>(&img.rgba[p]), 3);
  if (!f) throw std::runtime_error(path + ": truncated");
  return img;
}

glm::dmat4 to_glm(const example::Mat4& m) {
  glm::dmat4 g(1.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) g[c][r] = static_cast<double>(m.m[r * 4 + c]);
  return g;
}

// The golden model's render of the example's frame `f`: the scene the program describes.
golden::Result golden_frame(int f) {
  scene::Scene s;
  s.path = "examples/cube.h";
  s.viewport = {example::kWidth, example::kHeight};
  s.camera.eye = {0, 0, 0};  // the example's eye space is the world: view = identity
  s.camera.target = {0, 0, -1};
  std::vector<float> v;
  std::vector<uint32_t> idx;
  example::cube_mesh(v, idx);
  scene::Mesh mesh;
  mesh.name = "inline";
  for (size_t i = 0; i < v.size(); i += 6) {
    mesh.positions.emplace_back(v[i], v[i + 1], v[i + 2]);
    mesh.normals.emplace_back(v[i + 3], v[i + 4], v[i + 5]);
  }
  mesh.indices = idx;
  s.meshes.push_back(mesh);
  scene::Object o;
  o.name = "cube";
  o.material.diffuse = {0.9f, 0.2f, 0.1f};  // the float values the example sends
  o.material.specular = glm::dvec3(0.5f);
  o.material.shininess = 20;
  s.objects.push_back(o);
  scene::Light sun;
  sun.direction = {0.5f, -0.6f, -0.62f};
  s.lights.push_back(sun);
  s.global_ambient = glm::dvec3(0.1f);
  s.state.clear_color = {0x10 / 255.0, 0x20 / 255.0, 0x40 / 255.0};  // 0xFF402010 as RGBA bytes
  const float t = 0.05f * static_cast<float>(f);
  const example::Mat4 rot = example::mul(example::rotation_x(0.5f), example::rotation_y(t));
  golden::FrameMatrices m;
  m.view = glm::dmat4(1.0);
  m.projection = to_glm(example::perspective(0.8f, static_cast<float>(example::kWidth) / example::kHeight, 1.0f, 10.0f));
  m.model = {to_glm(example::mul(example::translation(0, 0, -5), rot))};
  return golden::render(s, {}, m);
}

void expect_within_bound(const Image& chip, const std::string& what) {
  const golden::Result g = golden_frame(kFrames - 1);
  ASSERT_EQ(chip.width, example::kWidth) << what;
  ASSERT_EQ(chip.height, example::kHeight) << what;
  ASSERT_GT(g.counts.pixels_drawn, 2000) << "the cube must fill a good part of the frame";
  const render::Accuracy a = render::judge(chip, g, false);
  EXPECT_TRUE(a.within_bound) << what << ": " << a.verdict;
}

}  // namespace

TEST(Examples, SpinningCubeLastFrameIsWithinTheBoundOfTheGoldenModel) {
  const std::string ppm = rg1::test::temp_path("test_example_cube.ppm").string();
  platform::FunctionalBoard board;
  testing::internal::CaptureStdout();
  board.run([&](driver::Mmio& bus) { example::spin_cube(bus, board.memory_bytes(), kFrames, ppm); });
  (void)testing::internal::GetCapturedStdout();
  expect_within_bound(read_ppm(ppm), "the in-tree example");
  // A wrong frame must fail: the first frame's cube is turned 1.45 rad away from the last's.
  const render::Accuracy wrong = render::judge(read_ppm(ppm), golden_frame(0), false);
  EXPECT_FALSE(wrong.within_bound) << wrong.verdict;
  fs::remove(ppm);
}

TEST(Examples, TheKitBuiltExampleIsWithinTheBoundOfTheGoldenModel) {
  const char* ppm = std::getenv("RG1_EXAMPLE_PPM");  // set by scripts/examples.sh
  if (ppm == nullptr) GTEST_SKIP() << "RG1_EXAMPLE_PPM names no frame (scripts/examples.sh sets it)";
  expect_within_bound(read_ppm(ppm), ppm);
}

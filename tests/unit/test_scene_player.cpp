// ScenePlayer.*: the scene's client leaves out what the scene does not draw.
#include <gtest/gtest.h>

#include "sim/capture/capture.h"
#include "sim/scene/loader.h"
#include "tests/common/record_scene.h"

using namespace rg1;

using rg1::test::record_scene;

// A mesh no object draws is not uploaded: the run's bus stream, and so the image and every
// cycle of a timed run, is that of the scene without it, wherever the mesh sits in the list.
TEST(ScenePlayer, UnusedMeshCostsNothing) {
  scene::Scene s = scene::load_scene(std::string(RG1_SOURCE_DIR) + "/scenes/demo.json");
  s.viewport = {160, 120};
  s.frames = 2;
  ASSERT_FALSE(s.meshes.empty());
  const capture::Capture base = record_scene(s);

  scene::Scene padded = s;
  scene::Mesh unused = s.meshes.front();
  unused.name = "unused";
  padded.meshes.insert(padded.meshes.begin(), unused);  // before the drawn ones: indices shift
  for (scene::Object& o : padded.objects) ++o.mesh;
  padded.meshes.push_back(unused);  // and after them
  const capture::Capture with_unused = record_scene(padded);

  ASSERT_EQ(with_unused.records.size(), base.records.size());
  for (size_t i = 0; i < base.records.size(); ++i) {
    const capture::Record& a = base.records[i];
    const capture::Record& b = with_unused.records[i];
    ASSERT_TRUE(a.op == b.op && a.addr == b.addr && a.data == b.data)
        << "first difference: " << capture::describe(i, a) << " against " << capture::describe(i, b);
  }
}

// The same mesh drawn by two objects is uploaded once, as before.
TEST(ScenePlayer, ASharedMeshIsUploadedOnce) {
  scene::Scene s = scene::load_scene(std::string(RG1_SOURCE_DIR) + "/scenes/demo.json");
  s.viewport = {160, 120};
  s.frames = 1;
  ASSERT_GE(s.objects.size(), 1u);
  scene::Scene twice = s;
  twice.objects.push_back(s.objects.front());  // a second object drawing the first one's mesh
  const capture::Capture one = record_scene(s);
  const capture::Capture two = record_scene(twice);
  uint64_t memory_writes_one = 0, memory_writes_two = 0;
  for (const capture::Record& r : one.records) memory_writes_one += r.op == capture::Op::Write && r.addr >= regs::MEMORY_BASE;
  for (const capture::Record& r : two.records) memory_writes_two += r.op == capture::Op::Write && r.addr >= regs::MEMORY_BASE;
  EXPECT_EQ(memory_writes_two, memory_writes_one);
  EXPECT_GT(two.records.size(), one.records.size());  // the extra draw's state and command
}

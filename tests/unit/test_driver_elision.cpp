// DriverElision.*: the fixed-function context writes only state that changed. A multi-frame
// scene, recorded at the bus, has no state register write whose value equals what the register
// already held, and every write it saved is counted.
#include <map>

#include <gtest/gtest.h>

#include "driver/device.h"
#include "platform/functional_board.h"
#include "rtl_model/regs/reg_info.h"
#include "sim/capture/capture.h"
#include "sim/render/scene_player.h"
#include "sim/scene/loader.h"
#include "tests/common/record_scene.h"

using namespace rg1;
using namespace rg1::regs;

TEST(DriverElision, AMultiFrameSceneWritesNoUnchangedRegister) {
  scene::Scene s = scene::load_scene(std::string(RG1_SOURCE_DIR) + "/scenes/demo.json");
  s.viewport = {160, 120};
  s.frames = 4;
  driver::DriverStats st;
  const capture::Capture cap = test::record_scene(s, &st);

  std::map<uint32_t, uint32_t> held;
  uint64_t state_writes = 0;
  for (size_t i = 0; i < cap.records.size(); ++i) {
    const capture::Record& r = cap.records[i];
    if (r.op != capture::Op::Write || r.addr >= MEMORY_BASE) continue;
    const RegInfo* info = find_register(r.addr);
    ASSERT_NE(info, nullptr) << capture::describe(i, r);
    const bool command = std::string(info->name).rfind("CMD_", 0) == 0;
    if (info->path != Path::kFifo || command) continue;
    ++state_writes;
    auto it = held.find(r.addr);
    EXPECT_TRUE(it == held.end() || it->second != r.data) << "unchanged state written again: " << capture::describe(i, r);
    held[r.addr] = r.data;
  }
  EXPECT_EQ(st.state_writes, state_writes);
  EXPECT_GT(st.writes_skipped, 0u);  // the demo's frames repeat most of their state
}

// A scene run through the driver on the functional board, every bus access recorded: for tests
// of what the driver and the scene player put on the bus.
#pragma once

#include "driver/device.h"
#include "platform/functional_board.h"
#include "sim/capture/capture.h"
#include "sim/render/scene_player.h"
#include "sim/scene/scene.h"

namespace rg1::test {

// Every access of the run of `s` (upload, then each frame), in order; the driver's own counts
// in `stats` when given.
inline capture::Capture record_scene(const scene::Scene& s, driver::DriverStats* stats = nullptr) {
  platform::FunctionalBoard board;
  capture::Capture cap;
  capture::Recorder rec(board.bus(), cap);
  driver::Device dev(rec, board.memory_bytes());
  render::ScenePlayer player(s, dev);
  player.upload();
  for (int f = 0; f < s.frames; ++f) player.frame(f);
  if (stats) *stats = dev.stats();
  return cap;
}

}  // namespace rg1::test

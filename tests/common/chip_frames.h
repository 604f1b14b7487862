// Whole scenes through the functional chip with a chosen set of pixel units, for the tests that
// compare one implementation of a unit with another (the RTL twins, flat shading against the
// full-plane setup): the image, all of video memory and the counters after the last frame.
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "driver/device.h"
#include "rtl_model/chip/functional_chip.h"
#include "sim/render/functional_bus.h"
#include "sim/render/scene_player.h"
#include "sim/scene/loader.h"

namespace rg1::test {

struct ChipFrame {
  std::vector<uint8_t> image, memory;
  core::Counters counters;
  uint32_t memory_faults = 0;
};

// Every frame of `s` on an 8 MiB board with `units` installed; what the last one left.
inline ChipFrame render_with_units(const scene::Scene& s, const core::PixelUnits& units) {
  chip::FunctionalChip chip({8u << 20});
  chip.processor().set_units(units);
  render::FunctionalBus bus(chip);
  driver::Device dev(bus, 8u << 20);
  render::ScenePlayer player(s, dev);
  player.upload();
  for (int f = 0; f < s.frames; ++f) player.frame(f);
  ChipFrame out;
  int w = 0, h = 0;
  out.image = chip.capture_front(w, h);
  const auto& mem = chip.processor().memory();
  out.memory.assign(mem.raw(0), mem.raw(0) + mem.size());
  out.counters = chip.processor().counters();
  out.memory_faults = chip.processor().memory_faults();
  return out;
}

// The scenes of scenes/, sorted.
inline std::vector<std::string> scene_files() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(RG1_SOURCE_DIR) + "/scenes"))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace rg1::test

#include "sim/render/rtl_units.h"

#include <stdexcept>

#include "rtl_model/mem/sdram_controller.h"
#include "rtl_model/rtl/color_rtl.h"
#include "rtl_model/rtl/raster_rtl.h"
#include "rtl_model/rtl/memctl_rtl.h"
#include "rtl_model/rtl/zunit_rtl.h"

namespace rg1::render {

namespace {

// A verilated unit as a TimedUnit: `Slot` is its place among the chip's unit implementations.
template <class Rtl, sc::Unit kUnit, auto Slot>
class RtlUnit final : public sc::TimedUnit {
 public:
  sc::Unit unit() const override { return kUnit; }
  void install(core::PixelUnits& slots) override { slots.*Slot = &rtl_; }
  uint64_t clocks() const override { return rtl_.cycles(); }

 private:
  Rtl rtl_;
};

template <class T>
std::unique_ptr<sc::TimedUnit> make() {
  return std::make_unique<T>();
}

template <class T>
std::unique_ptr<mem::MemCtlModel> make_memory() {
  return std::make_unique<T>();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

}  // namespace

const std::vector<RtlUnitInfo>& rtl_unit_table() {
  static const std::vector<RtlUnitInfo> t = {
      {"raster", sc::kRaster, "interpolator (rg1_raster.sv)",
       &make<RtlUnit<rtl::RasterRtl, sc::kRaster, &core::PixelUnits::raster>>},
      {"zunit", sc::kZunit, "Z unit (rg1_zunit.sv)",
       &make<RtlUnit<rtl::ZUnitRtl, sc::kZunit, &core::PixelUnits::zunit>>},
      {"color", sc::kColor, "colour write (rg1_color.sv)",
       &make<RtlUnit<rtl::ColorUnitRtl, sc::kColor, &core::PixelUnits::color>>},
  };
  return t;
}

const RtlUnitInfo* find_rtl_unit(const std::string& name) {
  for (const RtlUnitInfo& u : rtl_unit_table())
    if (name == u.name) return &u;
  return nullptr;
}

const std::vector<RtlMemoryInfo>& rtl_memory_table() {
  // The verilated controller and its cycle-exact C++ reference time the same bursts to the
  // same cycle (Rtl.MemCtl* lockstep tests); the reference is the cheap way to the same numbers.
  static const std::vector<RtlMemoryInfo> t = {
      {"memory", "SDRAM controller (rg1_memctl.sv)", &make_memory<rtl::MemCtlRtl>},
      {"memory-model", "SDRAM controller, its C++ reference (mem::SdramController)",
       &make_memory<mem::SdramController>},
  };
  return t;
}

const RtlMemoryInfo* find_rtl_memory(const std::string& name) {
  for (const RtlMemoryInfo& m : rtl_memory_table())
    if (name == m.name) return &m;
  return nullptr;
}

std::string rtl_unit_names() {
  std::string s;
  for (const RtlUnitInfo& u : rtl_unit_table()) s += (s.empty() ? "" : ", ") + std::string(u.name);
  for (const RtlMemoryInfo& m : rtl_memory_table()) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

std::vector<std::string> parse_rtl_units(const std::string& list) {
  const std::vector<RtlUnitInfo>& table = rtl_unit_table();
  const std::vector<RtlMemoryInfo>& memories = rtl_memory_table();
  std::vector<bool> want(table.size(), false), want_memory(memories.size(), false);
  const std::string whole = trim(list);
  if (whole.empty() || whole == "all") {
    want.assign(table.size(), true);
    want_memory[0] = true;
  } else {
    for (size_t pos = 0;;) {
      const size_t comma = list.find(',', pos);
      const std::string name = trim(list.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos));
      const RtlUnitInfo* u = find_rtl_unit(name);
      const RtlMemoryInfo* m = find_rtl_memory(name);
      if (!u && !m)
        throw std::invalid_argument("unknown RTL unit '" + name + "' in --rtl (choose from: " + rtl_unit_names() +
                                    ", or all)");
      if (u) want[static_cast<size_t>(u - table.data())] = true;
      if (m) want_memory[static_cast<size_t>(m - memories.data())] = true;
      if (comma == std::string::npos) break;
      pos = comma + 1;
    }
  }
  size_t memory_rows = 0;
  for (const bool w : want_memory) memory_rows += w;
  if (memory_rows > 1)
    throw std::invalid_argument("--rtl takes one memory model: " + std::string(memories[0].name) + " or " +
                                memories[1].name);
  std::vector<std::string> names;
  for (size_t i = 0; i < table.size(); ++i)
    if (want[i]) names.push_back(table[i].name);
  for (size_t i = 0; i < memories.size(); ++i)
    if (want_memory[i]) names.push_back(memories[i].name);
  return names;
}

std::vector<sc::TimedUnit*> RtlUnitSet::pointers() const {
  std::vector<sc::TimedUnit*> p;
  for (const auto& u : units) p.push_back(u.get());
  return p;
}

RtlUnitSet make_rtl_units(const std::vector<std::string>& names) {
  RtlUnitSet set;
  set.names = names.empty() ? parse_rtl_units("all") : names;
  for (const std::string& n : set.names) {
    if (const RtlMemoryInfo* m = find_rtl_memory(n)) {
      if (set.memory)
        throw std::invalid_argument("RTL memory '" + n + "' asked for beside another memory model (choose one)");
      set.memory = m->make();
      continue;
    }
    const RtlUnitInfo* u = find_rtl_unit(n);
    if (!u) throw std::invalid_argument("unknown RTL unit '" + n + "' (choose from: " + rtl_unit_names() + ")");
    for (const auto& have : set.units)
      if (have->unit() == u->unit) throw std::invalid_argument("RTL unit '" + n + "' asked for twice");
    set.units.push_back(u->make());
  }
  return set;
}

}  // namespace rg1::render

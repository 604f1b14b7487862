#include "sim/render/rtl_units.h"

#include <stdexcept>

#include "rtl_model/mem/sdram_controller.h"
#include "rtl_model/rtl/color_rtl.h"
#include "rtl_model/rtl/fog_rtl.h"
#include "rtl_model/rtl/raster_rtl.h"
#include "rtl_model/rtl/resolve_rtl.h"
#include "rtl_model/rtl/memctl_rtl.h"
#include "rtl_model/rtl/setup_rtl.h"
#include "rtl_model/rtl/zunit_rtl.h"

namespace rg1::render {

namespace {

// What --wave needs of a built unit besides its time (every verilated wrapper has trace_to).
class Traceable {
 public:
  virtual ~Traceable() = default;
  virtual void trace_to(const std::string& path) = 0;
};

// A verilated unit as a TimedUnit: `Slot` is its place among the chip's unit implementations;
// kBeside marks a unit that works beside kUnit in its stage (the fog unit beside Z), kResolve
// the AA resolve (timed per SWAP, charged to kUnit).
template <class Rtl, sc::Unit kUnit, auto Slot, bool kBeside = false, bool kResolve = false>
class RtlUnit final : public sc::TimedUnit, public Traceable {
 public:
  sc::Unit unit() const override { return kUnit; }
  bool beside() const override { return kBeside; }
  bool resolves() const override { return kResolve; }
  void install(core::PixelUnits& slots) override { slots.*Slot = &rtl_; }
  uint64_t clocks() const override { return rtl_.cycles(); }
  void trace_to(const std::string& path) override { rtl_.trace_to(path); }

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
      {"fog", sc::kZunit, "fog unit, beside the Z unit (rg1_fog.sv)",
       &make<RtlUnit<rtl::FogUnitRtl, sc::kZunit, &core::PixelUnits::fog, true>>, true},
      {"color", sc::kColor, "colour write (rg1_color.sv)",
       &make<RtlUnit<rtl::ColorUnitRtl, sc::kColor, &core::PixelUnits::color>>},
      {"setup", sc::kSetup, "triangle setup (rg1_setup.sv)",
       &make<RtlUnit<rtl::SetupRtl, sc::kSetup, &core::PixelUnits::setup>>},
      {"resolve", sc::kColor, "AA resolve, in colour write's stage (rg1_resolve.sv)",
       &make<RtlUnit<rtl::ResolveUnitRtl, sc::kColor, &core::PixelUnits::resolve, false, true>>, false, true},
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
      if (have->unit() == u->unit && have->beside() == u->beside && have->resolves() == u->resolve) throw std::invalid_argument("RTL unit '" + n + "' asked for twice");
    set.units.push_back(u->make());
  }
  return set;
}

std::string unit_wave_path(const std::string& path, const std::string& unit) {
  const std::string ext = ".fst";
  const bool has_ext = path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
  return (has_ext ? path.substr(0, path.size() - ext.size()) : path) + "." + unit + ext;
}

void trace_rtl_units(const RtlUnitSet& set, const std::string& path) {
  const std::string ext = ".fst";
  if (path.size() <= ext.size() || path.compare(path.size() - ext.size(), ext.size(), ext) != 0)
    throw std::invalid_argument("--wave needs a file name ending in .fst, not '" + path + "'");
  size_t unit = 0;  // set.units holds the pixel units of set.names in order; memory is apart
  for (const std::string& name : set.names) {
    if (find_rtl_memory(name)) {
      // The controller's C++ reference has no signals to record; only the verilated one does.
      if (auto* m = dynamic_cast<rtl::MemCtlRtl*>(set.memory.get())) m->trace_to(unit_wave_path(path, name));
      continue;
    }
    auto* t = dynamic_cast<Traceable*>(set.units.at(unit++).get());
    if (!t) throw std::logic_error("RTL unit '" + name + "' cannot record a wave");
    t->trace_to(unit_wave_path(path, name));
  }
}

}  // namespace rg1::render

#include "sim/render/tunables.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

namespace rg1::render {

namespace {

using T = Tunable::Type;

// Where a value lives: captureless lambdas, so the table stays a plain list of data.
#define RG1_U32(field) [](RenderOptions& o) -> uint32_t& { return o.field; }
#define RG1_REAL(field) [](RenderOptions& o) -> double& { return o.field; }

Tunable u32(const char* name, const char* group, const char* unit, double lo, double hi, uint32_t& (*at)(RenderOptions&),
            const char* doc, std::vector<double> allowed = {}, double scale = 1) {
  Tunable t{name, T::Int, unit, lo, hi, std::move(allowed), scale, group, doc};
  t.u32 = at;
  return t;
}

Tunable real(const char* name, const char* group, const char* unit, double lo, double hi, double& (*at)(RenderOptions&),
             const char* doc, double scale = 1) {
  Tunable t{name, T::Real, unit, lo, hi, {}, scale, group, doc};
  t.real = at;
  return t;
}

Tunable cost(const char* name, uint32_t& (*at)(RenderOptions&), const char* doc, double lo = 0) {
  return u32(name, "cost", "cycles", lo, 1000, at, doc);
}

std::vector<Tunable> make_registry() {
  return {
      // The chip.
      real("clock_mhz", "chip", "MHz", 1, 1000, RG1_REAL(timing.core_clock_hz), "core clock: every unit's cycles", 1e6),
      u32("pipes", "chip", "", 1, 4, RG1_U32(timing.pixel_pipes),
          "pixel pipes; pixels are owned by screen position, so the image does not change", {1, 2, 4}),
      u32("cmd_fifo_entries", "chip", "entries", 16, 1023, RG1_U32(timing.cmd_fifo_entries),
          "command FIFO depth; STATUS.FIFO_FREE is 10 bits wide"),
      u32("batch_triangles", "chip", "triangles", 1, 4096, RG1_U32(timing.batch_triangles),
          "input triangles per unit of work between pipeline units (1: finest timing, slowest to simulate)"),
      u32("unit_fifo_batches", "chip", "batches", 1, 64, RG1_U32(timing.unit_fifo_batches),
          "depth of each FIFO between pipeline units"),
      u32("cp_burst", "chip", "entries", 1, 1024, RG1_U32(timing.cp_burst),
          "FIFO entries the command processor decodes per simulated step (simulation granularity)"),
      u32("vertex_cache_entries", "chip", "entries", 1, 256, RG1_U32(vertex_cache_entries),
          "post-T&L vertex cache (FIFO replacement, cleared per draw); changes work, not the image"),
      // Video memory.
      u32("memory_mib", "memory", "MiB", 1, 16, RG1_U32(memory_bytes), "video memory on the board; the aperture is 16 MiB",
          {}, 1u << 20),
      real("memory_clock_mhz", "memory", "MHz", 0, 1000, RG1_REAL(timing.memory_clock_hz),
           "SDRAM clock; 0 runs it at the core clock", 1e6),
      u32("memory_bus_bits", "memory", "bits", 16, 256, RG1_U32(timing.memory.bus_bytes),
          "SDRAM data bus width: bytes per memory cycle at peak", {16, 32, 64, 128, 256}, 1.0 / 8),
      u32("memory_banks", "memory", "banks", 1, 16, RG1_U32(timing.memory.banks), "SDRAM banks, each with one open row"),
      u32("memory_row_bytes", "memory", "bytes", 256, 16384, RG1_U32(timing.memory.row_bytes), "SDRAM row (page) size",
          {256, 512, 1024, 2048, 4096, 8192, 16384}),
      u32("memory_row_miss_cycles", "memory", "cycles", 0, 100, RG1_U32(timing.memory.row_miss_cycles),
          "memory cycles to close one row and open another (tRP + tRCD + CAS bubble)"),
      u32("memory_burst_length", "memory", "beats", 1, 8, RG1_U32(timing.memory.burst_length),
          "bus beats per access: a transfer occupies whole bursts", {1, 2, 4, 8}),
      u32("memory_span_words", "memory", "", 0, 1, RG1_U32(timing.memory.span_words),
          "1: a span's Z and colour bursts cost the whole bus words they cover, a write its whole run "
          "(as the controller RTL moves them); 0: the bytes at the bus width",
          {0, 1}),
      u32("memory_request_order", "memory", "", 0, 1, RG1_U32(timing.memory.request_order),
          "1: rows open in the order requests reach the controller (each unit's batch in turn, scanout "
          "between); 0: in the order the functional execution touches memory",
          {0, 1}),
      // The cost tables: core cycles per item of work (docs/timing.md explains each).
      cost("cost_cp_per_command", RG1_U32(timing.cost.cp_per_command), "command processor: per FIFO entry decoded", 1),
      cost("cost_tnl_per_index", RG1_U32(timing.cost.tnl_per_index), "T&L: per index fetched and compared with the cache"),
      cost("cost_tnl_per_vertex", RG1_U32(timing.cost.tnl_per_vertex), "T&L: per vertex shaded (matrices, 1/w)"),
      cost("cost_tnl_per_directional", RG1_U32(timing.cost.tnl_per_directional), "T&L: per directional light per vertex"),
      cost("cost_tnl_per_point", RG1_U32(timing.cost.tnl_per_point), "T&L: per point light per vertex"),
      cost("cost_tnl_per_spot", RG1_U32(timing.cost.tnl_per_spot), "T&L: per spot light per vertex"),
      cost("cost_tnl_per_specular", RG1_U32(timing.cost.tnl_per_specular), "T&L: specular term per lit light"),
      cost("cost_tnl_per_fog", RG1_U32(timing.cost.tnl_per_fog), "T&L: per-vertex fog factor"),
      cost("cost_setup_per_triangle", RG1_U32(timing.cost.setup_per_triangle), "setup: clip codes, trivial accept or reject"),
      cost("cost_setup_per_clipped", RG1_U32(timing.cost.setup_per_clipped), "setup: clipping a triangle that crosses planes"),
      cost("cost_setup_per_piece", RG1_U32(timing.cost.setup_per_piece),
           "setup: per piece after clipping (area, cull, bounding box, edge functions): a culled piece's whole cost"),
      cost("cost_setup_per_survivor", RG1_U32(timing.cost.setup_per_survivor),
           "setup: per piece that survives the cull (plane numerators, every plane's division at once)"),
      cost("cost_setup_per_plane", RG1_U32(timing.cost.setup_per_plane),
           "setup: per attribute plane of a surviving piece (a divider shared by the planes; 0: one each)"),
      cost("cost_raster_per_triangle", RG1_U32(timing.cost.raster_per_triangle),
           "interpolator: set-up per walk (per sample offset), to the first sample of a covered first row"),
      cost("cost_raster_per_span", RG1_U32(timing.cost.raster_per_span), "interpolator: per span (edge walk to the row)"),
      cost("cost_raster_per_row", RG1_U32(timing.cost.raster_per_row),
           "interpolator: per bounding-box row walked while the sample stepper has nothing to emit"),
      cost("cost_z_per_sample", RG1_U32(timing.cost.z_per_sample), "Z unit: per sample per pipe", 1),
      cost("cost_z_per_span", RG1_U32(timing.cost.z_per_span), "Z unit: per span (pipeline fill and drain)"),
      cost("cost_color_per_sample", RG1_U32(timing.cost.color_per_sample), "colour write: per sample per pipe", 1),
      cost("cost_color_per_span", RG1_U32(timing.cost.color_per_span),
           "colour write: per span with a sample written (pipeline fill and drain)"),
      cost("cost_fog_per_sample", RG1_U32(timing.cost.fog_per_sample), "fog unit: per fogged sample per pipe", 1),
      cost("cost_fog_per_span", RG1_U32(timing.cost.fog_per_span),
           "fog unit: per fogged span (pipeline fill and drain; the Z stage takes the longer of fog and Z)"),
      cost("cost_resolve_per_frame", RG1_U32(timing.cost.resolve_per_frame),
           "AA resolve: per frame resolved (its pipeline's drain after the last read; reads are a clock each)"),
      // The host bus.
      real("host_bus_mhz", "host bus", "MHz", 1, 533, RG1_REAL(timing.bus.clock_hz), "host bus clock (PCI: 33)", 1e6),
      u32("host_write_clocks", "host bus", "clocks", 1, 64, RG1_U32(timing.bus.write_clocks),
          "bus clocks per posted 32-bit write"),
      u32("host_read_clocks", "host bus", "clocks", 1, 256, RG1_U32(timing.bus.read_clocks),
          "bus clocks per 32-bit read, the CPU waiting"),
      real("host_quantum_ns", "host bus", "ns", 1, 1e6, RG1_REAL(timing.bus.quantum_ns),
           "how far the host CPU may run ahead of the chip (simulation granularity)"),
      // Scanout.
      real("pixel_clock_mhz", "scanout", "MHz", 1, 500, RG1_REAL(timing.scanout.pixel_clock_hz),
           "display pixel clock (25.2 gives 60 Hz at 800x525)", 1e6),
      u32("scanout_h_total", "scanout", "pixels", 16, 8192, RG1_U32(timing.scanout.h_total),
          "pixels per line including blanking"),
      u32("scanout_v_total", "scanout", "lines", 2, 8192, RG1_U32(timing.scanout.v_total),
          "lines per frame including blanking"),
      u32("scanout_v_active", "scanout", "lines", 1, 8191, RG1_U32(timing.scanout.v_active),
          "visible lines; vertical blank starts after them"),
  };
}

#undef RG1_U32
#undef RG1_REAL

std::string number_text(double v) { return fmt::format("{}", v); }

}  // namespace

std::string Tunable::option() const {
  std::string o = std::string("--") + name;
  for (char& c : o)
    if (c == '_') c = '-';
  return o;
}

std::string Tunable::range_text() const {
  if (allowed.empty()) return number_text(min) + ".." + number_text(max);
  std::string s;
  for (const double a : allowed) s += (s.empty() ? "" : ", ") + number_text(a);
  return s;
}

double Tunable::get(const RenderOptions& o) const {
  RenderOptions& m = const_cast<RenderOptions&>(o);  // the accessors only read here
  return (u32 ? static_cast<double>(u32(m)) : real(m)) / scale;
}

void Tunable::set(RenderOptions& o, double written) const {
  const bool whole = std::floor(written) == written;
  bool ok = std::isfinite(written) && written >= min && written <= max && (type == T::Real || whole);
  if (ok && !allowed.empty()) {
    ok = false;
    for (const double a : allowed) ok = ok || a == written;
  }
  if (!ok)
    throw std::invalid_argument(std::string(name) + "=" + number_text(written) + ": out of range: expected " +
                                (!allowed.empty() ? "one of " : type == T::Int ? "a whole number in " : "a number in ") +
                                range_text() + (*unit ? std::string(" ") + unit : std::string()));
  if (u32) {
    u32(o) = static_cast<uint32_t>(std::llround(written * scale));
  } else {
    real(o) = written * scale;
  }
}

nlohmann::json Tunable::to_json(const RenderOptions& o) const {
  const double v = get(o);
  if (type == T::Int) return static_cast<int64_t>(std::llround(v));
  return v;
}

const std::vector<Tunable>& tunables() {
  static const std::vector<Tunable> r = make_registry();
  return r;
}

const Tunable* find_tunable(const std::string& name) {
  for (const Tunable& t : tunables())
    if (name == t.name) return &t;
  return nullptr;
}

std::string tunable_names() {
  std::string s;
  for (const Tunable& t : tunables()) s += (s.empty() ? "" : ", ") + std::string(t.name);
  return s;
}

void set_tunable(RenderOptions& o, const std::string& name, const std::string& text) {
  const Tunable* t = find_tunable(name);
  if (!t) throw std::invalid_argument("unknown chip parameter '" + name + "' (" + tunable_names() + ")");
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = text.empty() ? 0 : std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || !std::isfinite(v))
    throw std::invalid_argument(name + "=" + text + ": expected " + (t->type == T::Int ? "a whole number" : "a number") +
                                " in " + t->range_text());
  t->set(o, v);
}

void set_tunable(RenderOptions& o, const std::string& key_value) {
  const size_t eq = key_value.find('=');
  if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set " + key_value + ": expected NAME=VALUE");
  set_tunable(o, key_value.substr(0, eq), key_value.substr(eq + 1));
}

void check_tunables(const RenderOptions& o) {
  const sc::ScanoutParams& s = o.timing.scanout;
  if (s.v_active >= s.v_total)
    throw std::invalid_argument("scanout_v_active=" + std::to_string(s.v_active) + " must be below scanout_v_total=" +
                                std::to_string(s.v_total) + " (the frame needs a vertical blank)");
}

nlohmann::json config_json(const RenderOptions& o) {
  nlohmann::json j = nlohmann::json::object();
  for (const Tunable& t : tunables()) j[t.name] = t.to_json(o);
  return j;
}

std::string tunables_markdown() {
  const RenderOptions defaults;
  std::string md;
  std::string group;
  for (const Tunable& t : tunables()) {
    if (group != t.group) {
      group = t.group;
      md += "\n| " + group + " | option | unit | default | range | what it is |\n|---|---|---|---|---|---|\n";
    }
    md += fmt::format("| `{}` | `{}` | {} | {} | {} | {} |\n", t.name, t.option(), *t.unit ? t.unit : "",
                      number_text(t.get(defaults)), t.range_text(), t.doc);
  }
  return md;
}

}  // namespace rg1::render

// Every parameter of the approx fidelity's timing, with the default board's values. The
// reasoning behind each number is in docs/timing.md; architects change them here (or through
// the tool's options) and compare frame times.
#pragma once

#include <cstdint>

namespace rg1::sc {

// Cycles each unit spends per item of work, at the core clock.
struct CostParams {
  // Command processor: decodes one FIFO entry per cycle.
  uint32_t cp_per_command = 1;
  // T&L.
  uint32_t tnl_per_index = 1;        // index fetch and vertex-cache tag compare, pipelined
  uint32_t tnl_per_vertex = 12;      // modelview + projection + normal matrix, 1/w
  uint32_t tnl_per_directional = 6;  // N.L, diffuse and ambient products
  uint32_t tnl_per_point = 14;       // adds L = P - V, its rsqrt and the attenuation reciprocal
  uint32_t tnl_per_spot = 20;        // adds the spot cosine and its pow
  uint32_t tnl_per_specular = 8;     // H = normalize(L + V), pow(N.H, S), per lit light
  uint32_t tnl_per_fog = 4;          // per-vertex fog factor
  // Setup (the clipper is its first stage).
  uint32_t setup_per_triangle = 2;   // clip codes, trivial accept or reject
  uint32_t setup_per_clipped = 24;   // Sutherland-Hodgman against the planes it crosses
  // The pieces' costs follow rg1_setup.sv: every piece takes its EDGE stage (area, cull, box,
  // edge functions) and the hand-over; one that survives adds the plane numerators and the
  // parallel dividers (all planes at once, so no cost per plane). A serial divider would be
  // setup_per_plane.
  uint32_t setup_per_piece = 3;      // EDGE stage and hand-over: what a culled piece costs
  uint32_t setup_per_survivor = 21;  // NUM stage and the 20-clock division of a piece that gets planes
  uint32_t setup_per_plane = 0;      // per attribute plane of a surviving piece (0: parallel dividers)
  // Interpolator.
  uint32_t raster_per_triangle = 21;  // set-up per walk: to the first sample of a covered first row (rg1_raster)
  uint32_t raster_per_span = 0;      // edge walk to the row: pipelined with the samples in rg1_raster
  // rg1_raster walks every row of the box, a clock each, a span ahead of its sample stepper:
  // only rows walked while the stepper has nothing to emit show (chip::TriangleWork::idle_rows).
  uint32_t raster_per_row = 1;       // per box row walked with the sample stepper idle
  // Z unit and colour write: one sample per cycle per pixel pipe, plus a fixed cost per span
  // each pipe sees (the pipeline filling and draining between runs of samples; fitted to the RTL
  // by rg1 calibrate). Colour write runs only spans with a sample written.
  uint32_t z_per_sample = 1;
  uint32_t z_per_span = 3;
  uint32_t color_per_sample = 1;
  uint32_t color_per_span = 2;
  // The fog unit, beside the Z unit in its stage (the stage takes the longer of the two per span):
  // a sample a clock per pipe, plus a fixed cost per fogged span (its pipeline filling and
  // draining; fitted to rg1_fog by rg1 calibrate).
  uint32_t fog_per_sample = 1;
  uint32_t fog_per_span = 16;
  // The AA resolve reads a sample a clock (rg1_resolve: every sample of a box filter; quincunx
  // 3 a pixel and 5 at a row start, the right corner pair kept for the next pixel), then drains
  // its pipeline once per frame.
  uint32_t resolve_per_frame = 5;
};

// 64-bit SDRAM at the core clock.
struct MemoryParams {
  uint32_t bus_bytes = 8;          // bytes per cycle at peak: 800 MB/s at 100 MHz
  uint32_t row_bytes = 2048;
  uint32_t banks = 4;
  uint32_t row_miss_cycles = 6;    // precharge (tRP 2) + activate (tRCD 2) + CAS bubble (2)
  uint32_t burst_length = 1;       // bus beats per access: a transfer occupies whole bursts
  // 1: charge each span's Z and colour bursts in the whole bus words they cover, the span's full
  // run for a write with any sample written (byte strobes mask the rest), as the SDRAM controller
  // RTL moves them (docs/rtl.md, "Memory controller"). 0: the batch's bytes at the bus width.
  // A whole number, not a bool, so the tunables registry (0 or 1) can set it.
  uint32_t span_words = 1;
  // 1: rows are opened in the order requests reach the controller (each unit's share of a batch
  // in turn, scanout's lines and host words between them, as the controller RTL sees them), so the
  // banks' open rows are the controller's. 0: in the order the functional execution touches
  // memory (a span's Z read, Z write and colour write together), scanout opening its rows afresh.
  uint32_t request_order = 1;
};

// The host bus: 32-bit, 33 MHz, PCI-like.
struct BusParams {
  double clock_hz = 33.0e6;
  uint32_t write_clocks = 2;       // address + data phase; the write is posted
  uint32_t read_clocks = 7;        // address, turnaround, target latency, data, CPU stall
  double quantum_ns = 1000;        // how far the host CPU may run ahead of the chip
};

// Display timing: 640x480 in an 800x525 frame at 25.175-ish MHz; 25.2 MHz gives exactly 60 Hz.
struct ScanoutParams {
  double pixel_clock_hz = 25.2e6;
  uint32_t h_total = 800, v_total = 525;
  uint32_t v_active = 480;         // vertical blank starts after this many lines
  bool enabled = true;             // off: no display, no vblank; a SWAP with an interval never flips
};

struct TimingConfig {
  double core_clock_hz = 100.0e6;
  double memory_clock_hz = 0;        // SDRAM clock; 0: the core clock (the default board)
  uint32_t pixel_pipes = 1;          // pixels owned by screen position, so the image is unchanged
  uint32_t cmd_fifo_entries = 512;
  uint32_t batch_triangles = 8;      // input triangles per unit of work between pipeline units
  uint32_t unit_fifo_batches = 2;    // depth of each FIFO between pipeline units, in batches
  uint32_t cp_burst = 32;            // FIFO entries the command processor decodes per time step
  uint64_t trace_interval_cycles = 1000;  // counter sampling period when a trace is attached
  CostParams cost;
  MemoryParams memory;
  BusParams bus;
  ScanoutParams scanout;
};

}  // namespace rg1::sc

// RG-1 colour write: fog blend, fault bias, RGB565 dither and packing or RGBA8888, and the
// byte-strobed write of each sample that survived Z, in order, one per clock.
//
// Per sample, bit for bit what ColorUnitCore (rtl_model/core/color_unit.h) and the colour loop
// of shade_span() (rtl_model/core/pixel_pipe.cpp) compute:
//   c   = fog_blend(c8, F8, min(f9, 256))     per channel; f9 = 0 leaves c8 (fog off)
//   c   = clamp(c + bias, 0, 255)             fault injection; bias = 0 in every real run
//   RGBA8888: word R | G << 8 | B << 16 | 0xFF << 24, all four strobes
//   RGB565:   R5 << 11 | G6 << 5 | B5, dithered with the Bayer value at (x & 3, y & 3) when
//             FB_FORMAT.DITHER is set, in the half word addr[1] selects (strobes 0011 or 1100)
// The chip has no colour write mask (rg1_regs.json: FB_FORMAT and RENDER_CTRL have none), so
// the format's strobes are the only ones.
//
// Pipeline (docs/rtl.md has the timing diagram):
//   S1  input register; blend and bias happen on the way in, so S1 keeps the final 8-bit
//       channels (61 bits a sample: one machine word in the verilated model).
//   W   write register: dither and packing on the way in; it drives the memory write port.
// Latency: a sample accepted at cycle t is on mem_wr_valid_o at t + 2. Throughput: one sample
// per clock while memory takes a write per clock. The only combinational path between the two
// sides is in_ready_o from mem_wr_ready_i (S1 moves on when W is free or being taken).
//
// Addresses: byte addresses, 4-aligned for RGBA8888 and 2-aligned for RGB565 (COLOR_BASE and
// SAMPLE_BASE are 64-byte aligned, COLOR_STRIDE 4-aligned); the bits below are ignored.
module rg1_color
  import rg1_color_pkg::*;
(
  input  logic                  clk_i,
  input  logic                  rst_ni,

  // Samples that survived Z, from the interpolator's colour and fog outputs.
  input  logic                  in_valid_i,
  output logic                  in_ready_o,
  input  logic [AddrW-1:0]      in_addr_i,     // byte address of the sample's colour
  input  rgb_t                  in_rgb_i,      // the interpolator's 8-bit R, G, B
  input  logic [FogW-1:0]       in_fog_i,      // fog amount f9, 0..256 (above: 256)
  input  rgb_t                  in_fog_rgb_i,  // FOG_COLOR's R, G, B
  input  logic signed [BiasW-1:0] in_bias_i,   // fault-injection bias, 0 in silicon
  input  rg1_regs_pkg::fb_format_color_e in_format_i,  // FB_FORMAT.COLOR
  input  logic                  in_dither_i,   // FB_FORMAT.DITHER (RGB565 only)
  input  logic [1:0]            in_x_i,        // pixel x & 3, y & 3: the dither index
  input  logic [1:0]            in_y_i,

  // Colour memory: byte-strobed word writes.
  output logic                  mem_wr_valid_o,
  input  logic                  mem_wr_ready_i,
  output waddr_t                mem_wr_addr_o,
  output word_t                 mem_wr_data_o,
  output strb_t                 mem_wr_strb_o,

  // Performance counter SAMPLES_WRITTEN (wraps at 2^32).
  input  logic                  cnt_clear_i,
  output logic [31:0]           cnt_written_o,

  // Nothing in flight and no write pending: memory holds every sample.
  output logic                  idle_o
);

  // What a sample carries from S1 to W: kept within 64 bits (see the header).
  typedef struct packed {
    waddr_t     waddr;
    logic       hi_half;  // RGB565: the upper 16 bits of the word
    rgb_t       rgb;      // blended and biased
    logic       rgb565;
    logic       dither;
    logic [1:0] x, y;
  } sample_t;

  // ---------------------------------------------------------------------------------------------
  // S1: input register; fog blend and bias on the way in.
  logic    s1_valid_q;
  sample_t s1_q, s1_d;
  logic    s1_go;  // leaves S1 for W this cycle
  logic    in_fire;

  always_comb begin
    s1_d.waddr   = in_addr_i[AddrW-1:2];
    s1_d.hi_half = in_addr_i[1];
    for (int unsigned k = 0; k < 3; k++) begin
      s1_d.rgb[8*k +: 8] = bias_channel(fog_blend(in_rgb_i[8*k +: 8], in_fog_rgb_i[8*k +: 8], in_fog_i),
                                        in_bias_i);
    end
    s1_d.rgb565  = (in_format_i == rg1_regs_pkg::FB_FORMAT_COLOR_RGB565);
    s1_d.dither  = in_dither_i;
    s1_d.x       = in_x_i;
    s1_d.y       = in_y_i;
  end

  // Write register state (declared here, used by S1's flow control).
  logic   w_valid_q;
  waddr_t w_addr_q;
  word_t  w_data_q;
  strb_t  w_strb_q;
  logic   w_free;

  assign w_free     = !w_valid_q || mem_wr_ready_i;
  assign s1_go      = s1_valid_q && w_free;
  assign in_ready_o = !s1_valid_q || s1_go;
  assign in_fire    = in_valid_i && in_ready_o;

  // Ignored by design (see the header); named so lint knows.
  logic unused_addr_lsb;
  assign unused_addr_lsb = in_addr_i[0];

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_valid_q <= 1'b0;
    end else if (in_fire) begin
      s1_valid_q <= 1'b1;
    end else if (s1_go) begin
      s1_valid_q <= 1'b0;
    end
  end

  // Payload registers need no reset: they are only looked at under a valid bit.
  always_ff @(posedge clk_i) begin
    if (in_fire) s1_q <= s1_d;
  end

  // ---------------------------------------------------------------------------------------------
  // W: dither and packing on the way in; drives the write port.
  word_t w_data_d;
  strb_t w_strb_d;
  logic [15:0] px565;

  always_comb begin
    px565 = pack565(s1_q.rgb, s1_q.dither, s1_q.x, s1_q.y);
    if (s1_q.rgb565) begin
      w_data_d = {px565, px565};
      w_strb_d = s1_q.hi_half ? 4'b1100 : 4'b0011;
    end else begin
      w_data_d = {8'hFF, s1_q.rgb};
      w_strb_d = 4'b1111;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      w_valid_q <= 1'b0;
    end else if (s1_go) begin
      w_valid_q <= 1'b1;
    end else if (mem_wr_ready_i) begin
      w_valid_q <= 1'b0;
    end
  end

  always_ff @(posedge clk_i) begin
    if (s1_go) begin
      w_addr_q <= s1_q.waddr;
      w_data_q <= w_data_d;
      w_strb_q <= w_strb_d;
    end
  end

  assign mem_wr_valid_o = w_valid_q;
  assign mem_wr_addr_o  = w_addr_q;
  assign mem_wr_data_o  = w_data_q;
  assign mem_wr_strb_o  = w_strb_q;

  // ---------------------------------------------------------------------------------------------
  // Counter: a sample counts when it is committed to the write register.
  logic [31:0] cnt_written_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cnt_written_q <= '0;
    end else if (cnt_clear_i) begin
      cnt_written_q <= '0;
    end else if (s1_go) begin
      cnt_written_q <= cnt_written_q + 32'd1;
    end
  end

  assign cnt_written_o = cnt_written_q;
  assign idle_o        = !s1_valid_q && !w_valid_q;

  // ---------------------------------------------------------------------------------------------
  // Assertions (checked with --assert in the verilated model).
`ifndef SYNTHESIS
  always_ff @(posedge clk_i) begin
    if (rst_ni && in_fire) begin
      assert (in_addr_i[0] == 1'b0 &&
              (in_format_i == rg1_regs_pkg::FB_FORMAT_COLOR_RGB565 || in_addr_i[1] == 1'b0))
        else $error("rg1_color: misaligned colour address %h", in_addr_i);
    end
  end
`endif

endmodule

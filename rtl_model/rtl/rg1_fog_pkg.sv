// Shared types and arithmetic of the RG-1 fog unit (rg1_fog.sv). The functions are the RTL twins
// of fog_f9_vertex(), fog_ratio()'s steps, fog_exp2_neg() and the f9 roundings in
// rtl_model/core/fog.h / fog.cpp; the formats are docs/arithmetic.md's (Fog: per pixel).
package rg1_fog_pkg;

  localparam int unsigned PlaneW = 64;  // the interpolator's plane values (int64 in the C++ core)
  localparam int unsigned CoefW  = 64;  // coefficient a: F0 (linear), R0 (step), K (exp, exp2)
  localparam int unsigned SlopeW = 37;  // coefficient g: G (linear), two's complement, |G| <= 2^35
  localparam int unsigned KW     = 40;  // K's bits: 0..2^40 - 1
  localparam int unsigned RatioW = 25;  // r in u1.24, 0..2^24
  localparam int unsigned RatioFracW = 24;
  localparam int unsigned XW     = 21;  // x in u5.16
  localparam int unsigned YW     = 19;  // exp2's y in u3.16
  localparam int unsigned F9W    = 9;   // fog amount 0..256

  // Quotient bits the divider resolves per pipeline stage, and so its stage count.
  localparam int unsigned DivBitsPerStage = 2;
  localparam int unsigned DivStages       = RatioFracW / DivBitsPerStage;

  localparam logic [XW-1:0]  XMax    = XW'((32 << 16) - 1);  // 2^-x < 2^-32: f9 saturated long before
  localparam logic [YW-1:0]  YMax    = YW'((8 << 16) - 1);   // y >= 5.66 already saturates x
  localparam logic [F9W-1:0] F9Full  = 9'd256;

  // round(2^24 * 2^(-j/256)), j = 0..256: Exp2Table (generated, rtl_model/core/gen_fog_table.py).
`include "rg1_fog_table.svh"

  // What the unit computes for a sample, decoded from FOG_CTRL.MODE, FOG_CTRL.PER_PIXEL and
  // setup's start == end flag (the C++ core's FogFunc).
  typedef enum logic [2:0] {
    FuncOff    = 3'd0,
    FuncVertex = 3'd1,
    FuncLinear = 3'd2,
    FuncStep   = 3'd3,
    FuncExp    = 3'd4,
    FuncExp2   = 3'd5
  } func_e;

  function automatic func_e decode_func(rg1_regs_pkg::fog_ctrl_mode_e mode, logic per_pixel, logic step);
    if (mode == rg1_regs_pkg::FOG_CTRL_MODE_OFF) begin
      decode_func = FuncOff;
    end else if (!per_pixel) begin
      decode_func = FuncVertex;
    end else if (mode == rg1_regs_pkg::FOG_CTRL_MODE_LINEAR) begin
      decode_func = step ? FuncStep : FuncLinear;
    end else if (mode == rg1_regs_pkg::FOG_CTRL_MODE_EXP) begin
      decode_func = FuncExp;
    end else begin
      decode_func = FuncExp2;
    end
  endfunction

  // An arithmetic value v >> s clamped to 0..256: the f9 of the plane roundings.
  function automatic logic [F9W-1:0] clamp_f9(logic signed [63:0] v);
    if (v < 0) begin
      clamp_f9 = '0;
    end else if (v > 64'sd256) begin
      clamp_f9 = F9Full;
    end else begin
      clamp_f9 = v[F9W-1:0];
    end
  endfunction

  // Per vertex: (v + 2^23) >> 24 of the fog plane value, wrapping add, clamped.
  function automatic logic [F9W-1:0] vertex_f9(logic [PlaneW-1:0] v);
    logic [63:0] s;
    s = v + 64'h0080_0000;
    vertex_f9 = clamp_f9($signed(s) >>> 24);
  endfunction

  // One restoring division step: the partial remainder (below the divisor) doubled, compared and
  // reduced; the quotient bit is whether it was reduced. rem < d < 2^63, so 2·rem fits 64 bits.
  typedef struct packed {
    logic [63:0] rem;
    logic        bit_q;
  } div_step_t;

  function automatic div_step_t div_step(logic [63:0] rem, logic [62:0] d);
    logic [63:0] r2;
    r2 = rem << 1;
    if (r2 >= {1'b0, d}) begin
      div_step.rem   = r2 - {1'b0, d};
      div_step.bit_q = 1'b1;
    end else begin
      div_step.rem   = r2;
      div_step.bit_q = 1'b0;
    end
  endfunction

  // 2^-x for x in u5.16, in u1.24: the table entry at x[15:8], linearly interpolated with x[7:0]
  // (rounded), shifted right by x[20:16] (truncated).
  function automatic logic [RatioW-1:0] exp2_neg(logic [XW-1:0] x);
    logic [7:0]  j, t;
    logic [24:0] lo, hi;
    logic [15:0] diff;   // T[j] - T[j+1] <= 45 365
    logic [23:0] step;   // diff * t + 128 < 2^24
    logic [24:0] m;
    j    = x[15:8];
    t    = x[7:0];
    lo   = Exp2Table[{1'b0, j}];
    hi   = Exp2Table[{1'b0, j} + 9'd1];
    diff = 16'(lo - hi);
    step = 24'(diff) * 24'(t) + 24'd128;
    m    = lo - (25'(step) >> 8);
    exp2_neg = m >> x[20:16];
  endfunction

  // f = 1 - e (e in u1.24): f9 = (2^24 - e + 2^15) >> 16.
  function automatic logic [F9W-1:0] exp_f9(logic [RatioW-1:0] e);
    logic [RatioW-1:0] f;
    logic [RatioW:0]   s;
    f = 25'(1 << 24) - e;
    s = {1'b0, f} + 26'(1 << 15);
    exp_f9 = F9W'(s >> 16);  // <= 256
  endfunction

endpackage

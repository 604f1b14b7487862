// RG-1 fog unit: each sample's fog amount f9 (0..256) from the interpolator's fog planes, in
// order, one per clock. Bit for bit what fog_f9() (rtl_model/core/fog.h) computes
// (docs/arithmetic.md, Fog):
//   per vertex  f9 = clamp((v + 2^23) >> 24, 0, 256), v the fog plane (T&L computed f)
//   per pixel   r  = floor(DQ·2^24 / Q) clamped to [0, 2^24] (v = DQ, q = Q), then
//     linear    f9 = clamp((a + g·r + 2^31) >> 32, 0, 256)             a = F0, g = G
//     step      f9 = r >= a ? 256 : 0                                   a = R0 (start == end)
//     exp       x  = min((a·r) >> 24, XMax)                              a = K
//     exp2      y  = min((a·r) >> 24, YMax), x = min(y² >> 16, XMax)     a = K
//     exp, exp2 f9 = (2^24 − 2^−x + 2^15) >> 16, 2^−x from the 257-entry table, interpolated
// The per-triangle constants a, g come from setup (core::fog_coeffs()).
//
// Pipeline, DivStages + 4 = 16 registers deep, all moving together on `adv`:
//   S0    input register: the function decoded, the per-vertex f9, the divider's start
//         (r is 0 when Q <= 0 or DQ <= 0, 2^24 when DQ >= Q: those skip the division)
//   D1..D12  restoring divider, DivBitsPerStage = 2 quotient bits a stage (64-bit remainder)
//   M1    the multiply: linear's a + g·r and its f9, step's compare, exp's K·r and saturation
//   M2    exp2's square and saturation
//   M3    table, interpolation and shift, f9; drives the output
// Latency: a sample accepted at cycle t is on out_valid_o at t + 16. Throughput: one sample per
// clock while out_ready_i is high. The stages advance together (adv = !out_valid_o ||
// out_ready_i), so in_ready_o depends combinationally on out_ready_i: the unit's only
// ready-to-ready path, as in the Z unit.
module rg1_fog
  import rg1_fog_pkg::*;
(
  input  logic                   clk_i,
  input  logic                   rst_ni,

  // Samples from the interpolator, with the state and setup's constants.
  input  logic                   in_valid_i,
  output logic                   in_ready_o,
  input  rg1_regs_pkg::fog_ctrl_mode_e in_mode_i,   // FOG_CTRL.MODE
  input  logic                   in_per_pixel_i,   // FOG_CTRL.PER_PIXEL
  input  logic                   in_step_i,        // linear with FOG_START == FOG_END (setup)
  input  logic [PlaneW-1:0]      in_v_i,           // fog plane (per vertex) or DQ plane value
  input  logic [PlaneW-1:0]      in_q_i,           // Q plane value (per pixel)
  input  logic [CoefW-1:0]       in_a_i,           // F0, R0 or K
  input  logic signed [SlopeW-1:0] in_g_i,         // G (linear)

  // Fog amounts towards colour write.
  output logic                   out_valid_o,
  input  logic                   out_ready_i,
  output logic [F9W-1:0]         out_f9_o,

  // Nothing in flight.
  output logic                   idle_o
);

  // What a sample carries through the divider.
  typedef struct packed {
    func_e                   func;
    logic [CoefW-1:0]        a;
    logic signed [SlopeW-1:0] g;
    logic [F9W-1:0]          f9;     // per vertex and off: the result already
    logic                    done;   // r is known without dividing (0 or 2^24, in quo)
    logic [63:0]             rem;    // partial remainder, below the divisor
    logic [62:0]             d;      // divisor Q (> 0 whenever a division runs)
    logic [RatioW-1:0]       quo;    // quotient bits so far, or r when done
  } div_t;

  // After the multiply.
  typedef struct packed {
    func_e          func;
    logic [F9W-1:0] f9;
    logic [XW-1:0]  x;  // exp: x; exp2: y (below 2^19)
  } mul_t;

  localparam int unsigned Depth = DivStages + 4;  // S0, D1..D12, M1, M2, M3

  logic             adv;  // every stage moves one on
  logic [Depth-1:0] valid_q;

  assign adv        = !valid_q[Depth-1] || out_ready_i;
  assign in_ready_o = adv;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else if (adv) begin
      valid_q <= {valid_q[Depth-2:0], in_valid_i};
    end
  end

  // ---------------------------------------------------------------------------------------------
  // S0: decode and the divider's start.
  div_t s0_d;
  div_t div_q [DivStages+1];  // div_q[0] is S0, div_q[k] is Dk

  always_comb begin
    s0_d.func = decode_func(in_mode_i, in_per_pixel_i, in_step_i);
    s0_d.a    = in_a_i;
    s0_d.g    = in_g_i;
    s0_d.f9   = (s0_d.func == FuncVertex) ? vertex_f9(in_v_i) : '0;
    s0_d.rem  = in_v_i;
    s0_d.d    = in_q_i[62:0];
    s0_d.quo  = '0;
    s0_d.done = 1'b0;
    if ($signed(in_q_i) <= 0 || $signed(in_v_i) <= 0) begin
      s0_d.done = 1'b1;
    end else if ($signed(in_v_i) >= $signed(in_q_i)) begin
      s0_d.done = 1'b1;
      s0_d.quo  = RatioW'(1 << 24);
    end
  end

  // Payload registers need no reset: they are only looked at under a valid bit.
  always_ff @(posedge clk_i) begin
    if (adv) div_q[0] <= s0_d;
  end

  // ---------------------------------------------------------------------------------------------
  // D1..D12: DivBitsPerStage restoring steps each. A stage whose sample is done passes it on.
  for (genvar k = 1; k <= DivStages; k++) begin : g_div
    div_t nxt;
    always_comb begin
      div_step_t st;
      st  = '0;
      nxt = div_q[k-1];
      if (!div_q[k-1].done) begin
        for (int unsigned b = 0; b < DivBitsPerStage; b++) begin
          st      = div_step(nxt.rem, nxt.d);
          nxt.rem = st.rem;
          nxt.quo = {nxt.quo[RatioW-2:0], st.bit_q};
        end
      end
    end
    always_ff @(posedge clk_i) begin
      if (adv) div_q[k] <= nxt;
    end
  end

  // ---------------------------------------------------------------------------------------------
  // M1: the multiply.
  div_t              dv;
  logic [RatioW-1:0] r;
  mul_t              m1_d, m1_q;

  assign dv = div_q[DivStages];
  assign r  = dv.quo;  // done: 0 or 2^24; else the 24 quotient bits, below 2^24

  always_comb begin
    logic signed [63:0] gr, f;
    logic [63:0]        kr;
    gr = 64'(dv.g) * $signed({39'b0, r});      // |g·r| < 2^61
    f  = $signed(dv.a) + gr;                    // wraps as the C++ core's 64-bit add
    kr = (64'(dv.a[KW-1:0]) * 64'(r)) >> 24;    // < 2^40
    m1_d.func = dv.func;
    m1_d.f9   = dv.f9;
    m1_d.x    = '0;
    unique case (dv.func)
      FuncLinear: m1_d.f9 = clamp_f9((f + 64'sh8000_0000) >>> 32);
      FuncStep:   m1_d.f9 = ($signed({39'b0, r}) >= $signed(dv.a)) ? F9Full : '0;
      FuncExp:    m1_d.x  = (kr < 64'(XMax)) ? kr[XW-1:0] : XMax;
      FuncExp2:   m1_d.x  = (kr < 64'(YMax)) ? XW'(kr[YW-1:0]) : XW'(YMax);
      default: ;
    endcase
  end

  always_ff @(posedge clk_i) begin
    if (adv) m1_q <= m1_d;
  end

  // Bits of the divider's last stage that the multiply does not read.
  logic unused_div;
  assign unused_div = ^{dv.rem, dv.d, dv.done};

  // ---------------------------------------------------------------------------------------------
  // M2: exp2's square.
  mul_t m2_d, m2_q;

  always_comb begin
    logic [37:0] y2;  // y² < 2^38
    y2   = 38'(m1_q.x[YW-1:0]) * 38'(m1_q.x[YW-1:0]);
    m2_d = m1_q;
    if (m1_q.func == FuncExp2) begin
      m2_d.x = (22'(y2 >> 16) < 22'(XMax)) ? XW'(y2 >> 16) : XMax;
    end
  end

  always_ff @(posedge clk_i) begin
    if (adv) m2_q <= m2_d;
  end

  // ---------------------------------------------------------------------------------------------
  // M3: the table and the result.
  logic [F9W-1:0] m3_d, m3_q;

  always_comb begin
    m3_d = m2_q.f9;
    if (m2_q.func == FuncExp || m2_q.func == FuncExp2) m3_d = exp_f9(exp2_neg(m2_q.x));
  end

  always_ff @(posedge clk_i) begin
    if (adv) m3_q <= m3_d;
  end

  assign out_valid_o = valid_q[Depth-1];
  assign out_f9_o    = m3_q;
  assign idle_o      = ~|valid_q;

endmodule

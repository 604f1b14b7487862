// RG-1 interpolator: iterative unsigned divider (restoring), BitsPerCycle quotient bits per clock.
//
// The edge walker of rg1_raster needs floor(n / d) and n mod d once per edge per triangle (the
// start of the edge's bound and its per-row step, raster.cpp's divmod_floor); every later row is
// a carry-save step, no division. This unit gives the unsigned part of that: quot = dd / dv,
// rem = dd mod dv, after W / BitsPerCycle busy clocks. rg1_raster fixes the signs.
//
// Handshake: start_i for one clock with the operands loads the unit (ignored while busy_o);
// busy_o is high for exactly W / BitsPerCycle clocks after that; quot_o and rem_o hold the result
// from the clock busy_o falls until the next start_i. A divisor of 0 gives quot = all ones and
// rem = dd, as restoring division naturally does (rg1_raster never divides by 0).
module rg1_raster_div #(
  parameter int unsigned W            = 64,
  parameter int unsigned BitsPerCycle = 4
) (
  input  logic         clk_i,
  input  logic         rst_ni,
  input  logic         start_i,
  input  logic [W-1:0] dividend_i,
  input  logic [W-1:0] divisor_i,
  output logic         busy_o,
  output logic [W-1:0] quot_o,
  output logic [W-1:0] rem_o
);

  localparam int unsigned Steps = W / BitsPerCycle;
  localparam int unsigned CntW  = $clog2(Steps + 1);

  logic [CntW-1:0] cnt_q;
  logic [W-1:0]    quot_q;  // dividend bits not yet used, shifted out at the top
  logic [W-1:0]    rem_q;   // partial remainder, < divisor
  logic [W-1:0]    dv_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cnt_q <= '0;
    end else if (start_i && cnt_q == '0) begin
      cnt_q <= CntW'(Steps);
    end else if (cnt_q != '0) begin
      cnt_q <= cnt_q - 1'b1;
    end
  end

  // The steps sit in the enabled register, not in an always_comb beside it: the datapath then
  // works only in busy clocks, as a clock-gated divider would, and the verilated model computes
  // it only then (the walker's other clocks, most of the unit's, skip it).
  // Each step's trial value {rem, next dividend bit} has W + 1 bits. Its top bit is rem[W-1];
  // when that is set the trial is at least 2^W, above any divisor, so it subtracts, and the
  // difference (below the divisor) fits in W bits: (t - dv) mod 2^W. The step is W bits wide
  // and gives the same bits as a W + 1-bit compare and subtract (a divisor of 0 included).
  always_ff @(posedge clk_i) begin
    if (start_i && cnt_q == '0) begin
      quot_q <= dividend_i;
      rem_q  <= '0;
      dv_q   <= divisor_i;
    end else if (cnt_q != '0) begin
      logic [W-1:0] q, r, t;
      logic         top;
      q = quot_q;
      r = rem_q;
      for (int unsigned i = 0; i < BitsPerCycle; i++) begin
        top = r[W-1];
        t   = {r[W-2:0], q[W-1]};
        q   = {q[W-2:0], 1'b0};
        if (top || t >= dv_q) begin
          r    = t - dv_q;
          q[0] = 1'b1;
        end else begin
          r = t;
        end
      end
      quot_q <= q;
      rem_q  <= r;
    end
  end

  assign busy_o = (cnt_q != '0);
  assign quot_o = quot_q;
  assign rem_o  = rem_q;

`ifndef SYNTHESIS
  initial begin
    assert (BitsPerCycle >= 1 && W % BitsPerCycle == 0)
      else $fatal(1, "rg1_raster_div: BitsPerCycle must divide W");
  end
`endif

endmodule

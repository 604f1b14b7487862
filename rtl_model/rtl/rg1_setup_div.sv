// RG-1 triangle setup: iterative unsigned divider (restoring) for the plane gradients,
// BitsPerCycle quotient bits per clock.
//
// Setup needs dx = round_div(nx * 2^20, area2) per plane and axis (setup.cpp). With
// |nx| * 2^20 = q0 * area2 + r0 this unit gives the low 64 bits of q0 and r0; rg1_setup turns
// them into the rounded floor quotient (q + (2r >= area2), after the sign fix-up). The 2^20 is
// not a wider dividend: after the DividendW bits of |nx| the unit shifts in FracW zero bits, so
// every register stays within 64 bits (the C++ keeps only the quotient's low 64 bits too, and
// dropping quotient bits off the top does not change the remainder).
//
// Handshake (as rg1_raster_div): start_i for one clock with the operands loads the unit
// (ignored while busy_o); busy_o is high for exactly (DividendW + FracW) / BitsPerCycle clocks;
// quot_o and rem_o hold the result from the clock busy_o falls until the next start_i. The
// divisor must be nonzero and below 2^(RemW - 1) (rg1_setup never divides by a zero area).
module rg1_setup_div #(
  parameter int unsigned DividendW    = 56,  // |nx| < 2^53 inside setup's ranges
  parameter int unsigned FracW        = 20,  // the gradient's 2^20
  parameter int unsigned RemW         = 40,  // area2 < 2^37
  parameter int unsigned BitsPerCycle = 4
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  logic                 start_i,
  input  logic [DividendW-1:0] dividend_i,
  input  logic [RemW-1:0]      divisor_i,
  output logic                 busy_o,
  output logic [63:0]          quot_o,     // low 64 bits of floor(dividend * 2^FracW / divisor)
  output logic [RemW-1:0]      rem_o
);

  localparam int unsigned Steps = (DividendW + FracW) / BitsPerCycle;
  localparam int unsigned CntW  = $clog2(Steps + 1);

  logic [CntW-1:0]      cnt_q;
  logic [DividendW-1:0] dd_q;   // dividend bits not yet used, MSB next; zeros follow them
  logic [63:0]          quot_q;
  logic [RemW-1:0]      rem_q;  // partial remainder, < divisor
  logic [RemW-1:0]      dv_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cnt_q <= '0;
    end else if (start_i && cnt_q == '0) begin
      cnt_q <= CntW'(Steps);
    end else if (cnt_q != '0) begin
      cnt_q <= cnt_q - 1'b1;
    end
  end

  // BitsPerCycle restoring steps a clock: shift in the next dividend bit, subtract if it fits.
  // The steps sit inside the clocked block, under busy, so an idle divider costs the verilated
  // model nothing. Operands need no reset: they are only read after a start.
  always_ff @(posedge clk_i) begin
    if (start_i && cnt_q == '0) begin
      dd_q   <= dividend_i;
      quot_q <= '0;
      rem_q  <= '0;
      dv_q   <= divisor_i;
    end else if (cnt_q != '0) begin
      logic [DividendW-1:0] dd;
      logic [63:0]          q;
      logic [RemW-1:0]      r;
      logic [RemW:0]        trial;
      dd = dd_q;
      q  = quot_q;
      r  = rem_q;
      for (int unsigned i = 0; i < BitsPerCycle; i++) begin
        trial = {r, dd[DividendW-1]};
        dd    = {dd[DividendW-2:0], 1'b0};
        if (trial >= {1'b0, dv_q}) begin
          r = RemW'(trial - {1'b0, dv_q});
          q = {q[62:0], 1'b1};
        end else begin
          r = RemW'(trial);
          q = {q[62:0], 1'b0};
        end
      end
      dd_q   <= dd;
      quot_q <= q;
      rem_q  <= r;
    end
  end

  assign busy_o = (cnt_q != '0);
  assign quot_o = quot_q;
  assign rem_o  = rem_q;

`ifndef SYNTHESIS
  initial begin
    assert (BitsPerCycle >= 1 && (DividendW + FracW) % BitsPerCycle == 0)
      else $fatal(1, "rg1_setup_div: BitsPerCycle must divide DividendW + FracW");
  end
  // The partial remainder stays below the divisor, so it fits RemW bits only while the divisor
  // does with a bit to spare.
  always_ff @(posedge clk_i) begin
    if (start_i && cnt_q == '0) begin
      assert (divisor_i != '0 && !divisor_i[RemW-1])
        else $error("rg1_setup_div: divisor 0 or beyond 2^(RemW-1)");
    end
  end
`endif

endmodule

// Shared types and arithmetic of the RG-1 AA resolve (rg1_resolve.sv): the RTL twins of
// unpack565() (rtl_model/core/color.h) and of the box and quincunx filters of
// ResolveUnitCore (rtl_model/core/resolve_unit.cpp), written the way hardware computes them:
// every division by a constant, or by one of the 16 box sizes, as a multiplication by a
// reciprocal and a shift. docs/rtl.md says how each one is checked.
package rg1_resolve_pkg;

  // Frame size in pixels: the register spec's FB_SIZE fields.
  localparam int unsigned DimW   = rg1_regs_pkg::FB_SIZE_WIDTH_WIDTH;
  // Samples per pixel of a box filter, 1..16.
  localparam int unsigned CountW = 5;
  // A channel's sum over one pixel's samples: at most 16·255 (box) or 8·255 (quincunx), plus
  // the rounding half, below 2^12.
  localparam int unsigned SumW   = 12;
  // Box reciprocals: ceil(2^RecipShift / n) for n = 1..16 (18 bits, 2^17 for n = 1).
  localparam int unsigned RecipShift = 17;
  localparam int unsigned RecipW     = 18;

  typedef logic [DimW-1:0]   dim_t;
  typedef logic [SumW-1:0]   sum_t;
  typedef logic [3*SumW-1:0] sum3_t;  // R in the low SumW bits, then G, then B

  // Which of a pixel's sums a sample read adds to. Quincunx keeps the corner pair it shares
  // with the next pixel of the row (RIGHT) as that pixel's LEFT pair, so it reads 3 samples a
  // pixel, 5 at the start of a row.
  typedef enum logic [1:0] {
    KindBox    = 2'd0,  // acc += c
    KindCentre = 2'd1,  // acc += 4c (quincunx: the centre weighs 1/2)
    KindLeft   = 2'd2,  // left corner pair += c (quincunx, first pixel of a row)
    KindRight  = 2'd3   // right corner pair += c (quincunx)
  } kind_e;

  // RGB565 to 8 bits per channel, the contract's (c5·255 + 15) / 31 and (c6·255 + 31) / 63. Bit
  // replication is not the same integer (c5 = 3: 24 against 25), so each is a multiplication
  // by the divisor's reciprocal: (x·8457) >> 18 and (x·16645) >> 20 are exact for every x up to
  // 31·255 + 15 and 63·255 + 31 (checked over all 32 and 64 inputs by the tests' every-value
  // frames).
  function automatic rg1_color_pkg::rgb_t expand565(logic [15:0] p);
    logic [12:0] r5, b5;  // c5·255 + 15 <= 7920
    logic [13:0] g6;      // c6·255 + 31 <= 16096
    logic [26:0] r, b;
    logic [27:0] g;
    r5 = 13'({p[15:11], 8'b0} - {8'b0, p[15:11]}) + 13'd15;
    g6 = 14'({p[10:5], 8'b0} - {8'b0, p[10:5]}) + 14'd31;
    b5 = 13'({p[4:0], 8'b0} - {8'b0, p[4:0]}) + 13'd15;
    r = 27'(r5) * 27'd8457;
    g = 28'(g6) * 28'd16645;
    b = 27'(b5) * 27'd8457;
    expand565 = {8'(b >> 18), 8'(g >> 20), 8'(r >> 18)};
  endfunction

  // ceil(2^17 / n): a 16-entry ROM. With it (s·recip(n)) >> 17 = floor(s / n) for every
  // s < 2^12, because recip(n)·n − 2^17 < n makes the error below s / 2^17 < 1/32 < 1/n
  // (every count and sum is run by Rtl.ResolveEveryBoxSumForEveryCount).
  function automatic logic [RecipW-1:0] box_recip(logic [CountW-1:0] n);
    unique case (n)
      5'd1:    box_recip = 18'd131072;
      5'd2:    box_recip = 18'd65536;
      5'd3:    box_recip = 18'd43691;
      5'd4:    box_recip = 18'd32768;
      5'd5:    box_recip = 18'd26215;
      5'd6:    box_recip = 18'd21846;
      5'd7:    box_recip = 18'd18725;
      5'd8:    box_recip = 18'd16384;
      5'd9:    box_recip = 18'd14564;
      5'd10:   box_recip = 18'd13108;
      5'd11:   box_recip = 18'd11916;
      5'd12:   box_recip = 18'd10923;
      5'd13:   box_recip = 18'd10083;
      5'd14:   box_recip = 18'd9363;
      5'd15:   box_recip = 18'd8739;
      5'd16:   box_recip = 18'd8192;
      default: box_recip = '0;  // never: the job's count is 1..16 (asserted)
    endcase
  endfunction

  // One channel of the filter's output: box (s + floor(n/2)) / n, quincunx (s + 4) / 8.
  function automatic rg1_color_pkg::chan_t resolve_divide(sum_t s, logic quincunx, logic [CountW-1:0] n);
    logic [SumW:0]                q_sum;   // s + 4
    logic [SumW:0]                b_sum;   // s + floor(n/2) < 2^12 + 8
    logic [SumW+RecipW:0]         prod;
    logic [CountW-1:0]            half;    // floor(n/2)
    half  = n >> 1;
    q_sum = {1'b0, s} + (SumW + 1)'(4);
    b_sum = {1'b0, s} + (SumW + 1)'(half);
    prod  = (SumW + RecipW + 1)'(b_sum) * (SumW + RecipW + 1)'(box_recip(n));
    if (quincunx) begin
      resolve_divide = 8'(q_sum >> 3);  // s <= 8·255: the quotient fits 8 bits
    end else begin
      resolve_divide = 8'(prod >> RecipShift);  // the quotient is at most 255
    end
  endfunction

endpackage

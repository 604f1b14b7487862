// Shared types and arithmetic of the RG-1 colour write unit (rg1_color.sv). The functions are the
// RTL twins of fog_blend(), bias_channel() and pack565()/to_n_bits() in rtl_model/core/color.h
// and color_unit.h, written the way hardware computes them (one multiplier per blend channel,
// the division by a constant as a multiplication); docs/rtl.md says how they are checked.
package rg1_color_pkg;

  // The memory port is the Z unit's: byte-addressed video memory, aligned 32-bit words with byte
  // strobes, so it carries word addresses.
  localparam int unsigned AddrW     = 32;
  localparam int unsigned WordAddrW = AddrW - 2;
  localparam int unsigned WordW     = 32;
  localparam int unsigned StrbW     = WordW / 8;

  // Fog amount f9 on the blend's 0..256 scale (docs/arithmetic.md, Fog); 9 bits, so the port
  // can carry values above 256, which are taken as 256.
  localparam int unsigned  FogW    = 9;
  localparam logic [FogW-1:0] FogFull = 9'd256;
  // Fault-injection bias, two's complement -256..255 (the wrapper saturates wider values, which
  // give the same result: a bias of +-255 already saturates every channel).
  localparam int unsigned  BiasW   = 9;

  typedef logic [WordAddrW-1:0] waddr_t;
  typedef logic [WordW-1:0]     word_t;
  typedef logic [StrbW-1:0]     strb_t;
  typedef logic [7:0]           chan_t;
  typedef logic [23:0]          rgb_t;   // R in 7:0, G in 15:8, B in 23:16 (the RGBA8888 layout)

  // (c·(256 − a) + F·a + 128) >> 8, computed as c + ((F − c)·a + 128) >>> 8 with one signed
  // multiplier: the same integer, because c·256 is a multiple of 256. The sum is in
  // [0, 255·256 + 128], so bits 15:8 are the result and nothing is lost.
  function automatic chan_t fog_blend(chan_t c, chan_t f, logic [FogW-1:0] a_in);
    logic [FogW-1:0]    a;
    logic signed [8:0]  diff;   // F − c, −255..255
    logic signed [17:0] prod;   // (F − c)·a, |.| <= 255·256
    logic signed [17:0] sum;    // c·256 + prod + 128, 0..65408
    a    = (a_in > FogFull) ? FogFull : a_in;
    diff = $signed({1'b0, f}) - $signed({1'b0, c});
    prod = 18'(diff) * $signed({9'b0, a});
    sum  = $signed({2'b0, c, 8'b0}) + prod + 18'sd128;
    fog_blend = chan_t'(sum >>> 8);
  endfunction

  // clamp(c + bias, 0, 255).
  function automatic chan_t bias_channel(chan_t c, logic signed [BiasW-1:0] bias);
    logic signed [9:0] s;  // −256..510
    s = $signed({2'b0, c}) + 10'(bias);
    if (s < 0) begin
      bias_channel = '0;
    end else if (s > 10'sd255) begin
      bias_channel = 8'hFF;
    end else begin
      bias_channel = s[7:0];
    end
  endfunction

  // The 4x4 Bayer value at (x, y) without a table: its bits are, from the top, (x^y)[0], y[0],
  // (x^y)[1], y[1] (rows 0 8 2 10 / 12 4 14 6 / 3 11 1 9 / 15 7 13 5, docs/arithmetic.md).
  function automatic logic [3:0] bayer4(logic [1:0] x, logic [1:0] y);
    logic [1:0] t;
    t = x ^ y;
    bayer4 = {t[0], y[0], t[1], y[1]};
  endfunction

  // An 8-bit channel to 5 (six = 0) or 6 bits: floor((c·m·32 + k·255) / 8160), m = 31 or 63,
  // k = 2D + 1 with dither, 16 without. Without dither that is the contract's
  // (c·m·2 + 255) / 510 with numerator and denominator times 16, so one datapath serves both.
  // The division is (x · 526345) >> 32, exact for every x up to the largest numerator,
  // 255·63·32 + 31·255 = 521985 (the RTL tests run every c, D and width).
  function automatic logic [5:0] quantize(chan_t c, logic six, logic [4:0] k);
    logic [13:0] p;     // c·m <= 16065
    logic [12:0] k255;  // k·255 <= 7905
    logic [18:0] x;     // 32·p + k·255 <= 521985
    logic [38:0] q;     // x · 526345 < 2^39
    p    = six ? ({c, 6'b0} - {6'b0, c}) : ({1'b0, c, 5'b0} - {6'b0, c});
    k255 = {k, 8'b0} - {8'b0, k};
    x    = {p, 5'b0} + {6'b0, k255};
    q    = 39'(x) * 39'd526345;
    quantize = 6'(q >> 32);
  endfunction

  // R << 11 | G << 5 | B, the dither D at the pixel or none.
  function automatic logic [15:0] pack565(rgb_t c, logic dither, logic [1:0] x, logic [1:0] y);
    logic [4:0] k;
    logic [4:0] r, b;
    logic [5:0] g;
    k = dither ? {bayer4(x, y), 1'b1} : 5'd16;
    r = 5'(quantize(c[7:0], 1'b0, k));  // below 32 for 5 bits
    g = quantize(c[15:8], 1'b1, k);
    b = 5'(quantize(c[23:16], 1'b0, k));
    pack565 = {r, g, b};
  endfunction

endpackage

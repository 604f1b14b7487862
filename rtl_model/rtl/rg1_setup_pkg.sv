// Shared types and arithmetic of RG-1 triangle setup (rg1_setup.sv), the RTL twin of
// core::setup_fixed (rtl_model/core/setup.cpp). docs/rtl.md says how they are checked.
package rg1_setup_pkg;

  // Snapped vertex coordinates in 1/16 px, two's complement. After the guard band
  // |xs|, |ys| <= 2^16 + 2^15 (docs/arithmetic.md, Setup: range); 18 bits hold +-(2^17 - 1).
  localparam int unsigned CoordW = 18;

  // Vertex attribute values in their plane formats, unsigned: colour 8.8 (<= 65280), Z 16.8 or
  // 24.8 (< 2^32), fog 0.16 (<= 65536), Q and DQ 0.24 (<= 2^24). 33 bits hold all of [0, 2^32].
  localparam int unsigned ValW = 33;

  // int64 as the C++ core carries it: area2, A, B, C, nx, ny, dx, dy. Inside the coordinate and
  // value ranges above |A|, |B| < 2^18, |C| < 2^37, area2 < 2^37, |nx|, |ny| < 2^53.
  localparam int unsigned IntW = 64;

  // nc = sum of value * C: < 2^71 in magnitude; carried as the C++ i128.
  localparam int unsigned NcW   = 72;
  localparam int unsigned WideW = 128;

  // Gradient division, round_div(nx * 2^20, area2) (rg1_setup_div): |nx| < 2^53 goes in as a
  // 56-bit dividend followed by 20 zero bits (76 steps, 19 clocks at 4 bits a clock); the
  // remainder and divisor are below area2 < 2^37, 40 bits.
  localparam int unsigned DivDividendW = 56;
  localparam int unsigned DivFracW     = 20;  // kPlaneExtraBits (16) + kSubpixelBits (4)
  localparam int unsigned DivRemW      = 40;

  // Bounding box in pixels, two's complement: x0, y0 in [0, 2^13), x1, y1 in [-2^13, 2048].
  localparam int unsigned BoxW = 16;

  // R, G, B, Z, fog amount, Q, DQ (setup.h, PlaneAttr). All seven are computed every time; the
  // ones a triangle's state does not use are ignored downstream.
  localparam int unsigned PlaneCount = 7;

  // core::SetupOutcome, in its order.
  typedef enum logic [1:0] {
    OutOk        = 2'd0,
    OutCulled    = 2'd1,
    OutZeroArea  = 2'd2,
    OutOffscreen = 2'd3
  } outcome_e;

  typedef logic signed [CoordW-1:0] coord_t;
  typedef logic        [ValW-1:0]   val_t;
  typedef logic signed [IntW-1:0]   int_t;
  typedef logic signed [NcW-1:0]    nc_t;
  typedef logic signed [WideW-1:0]  wide_t;
  typedef logic        [DivRemW-1:0] rem_t;
  typedef logic signed [BoxW-1:0]   box_t;

  function automatic box_t box_max(box_t a, box_t b);
    box_max = (a > b) ? a : b;
  endfunction

  function automatic box_t box_min(box_t a, box_t b);
    box_min = (a < b) ? a : b;
  endfunction

  function automatic coord_t coord_min3(coord_t a, coord_t b, coord_t c);
    coord_t m;
    m = (a < b) ? a : b;
    coord_min3 = (c < m) ? c : m;
  endfunction

  function automatic coord_t coord_max3(coord_t a, coord_t b, coord_t c);
    coord_t m;
    m = (a > b) ? a : b;
    coord_max3 = (c > m) ? c : m;
  endfunction

  function automatic int_t int_abs(int_t a);
    int_abs = a[IntW-1] ? -a : a;
  endfunction

  // round_div(n * 2^20, d) as int64 from the unsigned quotient q0 and remainder r0 of
  // |n| * 2^20 by d > 0 (fixed.h: round_div(n, d) = floor((2n + d) / 2d) = q + (2r >= d) with
  // n * 2^20 = q*d + r, 0 <= r < d, the floor division). For n < 0: q = -q0 - (r0 != 0) and
  // r = d - r0 when r0 != 0. All modulo 2^64, as the C++ cast of its i128 quotient.
  function automatic int_t grad_round(logic n_neg, int_t q0, rem_t r0, rem_t d);
    int_t q;
    rem_t r;
    if (!n_neg)       q = q0;
    else if (r0 != 0) q = -q0 - int_t'(1);
    else              q = -q0;
    r = (n_neg && r0 != 0) ? d - r0 : r0;
    grad_round = q + int_t'({r, 1'b0} >= {1'b0, d});
  endfunction

endpackage

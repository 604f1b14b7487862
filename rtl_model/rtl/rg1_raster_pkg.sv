// Shared types and arithmetic of the RG-1 interpolator (rg1_raster.sv), the RTL twin of
// core::SpanWalker (rtl_model/core/raster.cpp). docs/rtl.md says how they are checked.
package rg1_raster_pkg;

  // Integers as the C++ walker carries them: int64 two's complement. Sums and products are taken
  // modulo 2^64, which gives the C++ result bit for bit wherever the C++ does not overflow (it
  // never does inside the guard band: |A|, |B| < 2^18, |C| < 2^37, plane values < 2^48).
  localparam int unsigned IntW = 64;

  // Pixel coordinates of the bounding box, unsigned: the viewport is at most 2048 wide and high
  // (FB_SIZE), so 0 <= x0 < x1 <= 2048 fits; 12 bits leave room up to 4095.
  localparam int unsigned CoordW = 12;

  // Sample offset within the pixel, in 1/16 px (setup.h, kSubpixelBits).
  localparam int unsigned SubW = 4;

  // Attribute planes: R, G, B, Z, fog amount, Q, DQ (setup.h, PlaneAttr). All are stepped; the
  // ones a triangle does not use carry whatever the inputs hold.
  localparam int unsigned PlaneCount = 7;

  typedef logic [IntW-1:0]   int_t;
  typedef logic [CoordW-1:0] coord_t;

  function automatic logic lt_s(int_t a, int_t b);  // a < b as int64
    lt_s = $signed(a) < $signed(b);
  endfunction

  function automatic int_t neg(int_t a);
    neg = int_t'(0) - a;
  endfunction

  // Floor division of a signed n by a positive d from the unsigned quotient and remainder of |n|:
  // n = q*d + r with 0 <= r < d. For n < 0 and |n| = q0*d + r0: q = -q0 - (r0 != 0), and
  // r = d - r0 when r0 != 0, else 0. raster.cpp: divmod_floor.
  function automatic int_t floor_q(logic n_neg, int_t q0, int_t r0);
    if (!n_neg)       floor_q = q0;
    else if (r0 != 0) floor_q = neg(q0) - int_t'(1);
    else              floor_q = neg(q0);
  endfunction

  function automatic int_t floor_r(logic n_neg, int_t d, int_t r0);
    floor_r = (n_neg && r0 != 0) ? d - r0 : r0;
  endfunction

endpackage

// Shared types and arithmetic of the RG-1 Z unit (rg1_zunit.sv). The two functions are the RTL
// twins of depth_from_plane() and depth_pass() in rtl_model/core/zunit.h; docs/rtl.md says how
// they are checked against each other.
package rg1_zunit_pkg;

  // Video memory is byte addressed with 32-bit addresses; the Z memory port moves aligned 32-bit
  // words (two Z16 samples or one Z24 sample), so it carries word addresses.
  localparam int unsigned AddrW     = 32;
  localparam int unsigned WordAddrW = AddrW - 2;
  localparam int unsigned WordW     = 32;
  localparam int unsigned StrbW     = WordW / 8;

  // The interpolator's plane value: two's complement, depth in 16.8 (Z16) or 24.8 (Z24) plus the
  // 16 extra fraction bits the plane equations carry (setup.h, kPlaneExtraBits), so 24 bits sit
  // below the depth LSB. 64 bits because the C++ interpolator carries int64: the unit is then
  // exact over the whole domain, and the cost is one 40-bit incrementer.
  localparam int unsigned PlaneW     = 64;
  localparam int unsigned PlaneFracW = 24;
  localparam int unsigned DepthW     = 24;  // widest stored depth (Z24)

  typedef logic [WordAddrW-1:0] waddr_t;
  typedef logic [WordW-1:0]     word_t;
  typedef logic [StrbW-1:0]     strb_t;
  typedef logic [DepthW-1:0]    depth_t;

  // Plane value to stored depth: round half up ((v + 2^23) >> 24, arithmetic), then clamp to
  // [0, 2^16 - 1] or [0, 2^24 - 1]. Adding 2^23 carries into bit 24 exactly when bit 23 is set,
  // so the sum is v[63:24] + v[23], computed one bit wider so that it cannot overflow.
  function automatic depth_t depth_round(logic [PlaneW-1:0] v, logic z24);
    logic [PlaneW-PlaneFracW:0] r;  // 41 bits, two's complement
    r = {v[PlaneW-1], v[PlaneW-1:PlaneFracW]} +
        {{(PlaneW - PlaneFracW){1'b0}}, v[PlaneFracW-1]};
    if (r[PlaneW-PlaneFracW]) begin
      depth_round = '0;
    end else if (z24) begin
      depth_round = |r[PlaneW-PlaneFracW-1:DepthW] ? {DepthW{1'b1}} : r[DepthW-1:0];
    end else begin
      depth_round = |r[PlaneW-PlaneFracW-1:16] ? depth_t'(16'hFFFF) : depth_t'(r[15:0]);
    end
  endfunction

  // "incoming FUNC stored". Stored is a whole 32-bit word for Z24: bits 31:24 of a Z24 word take
  // part in the compare exactly as in the C++ core (a clear can leave them non-zero).
  function automatic logic depth_test(rg1_regs_pkg::render_ctrl_depth_func_e f, word_t incoming,
                                      word_t stored);
    unique case (f)
      rg1_regs_pkg::RENDER_CTRL_DEPTH_FUNC_NEVER:    depth_test = 1'b0;
      rg1_regs_pkg::RENDER_CTRL_DEPTH_FUNC_LESS:     depth_test = incoming <  stored;
      rg1_regs_pkg::RENDER_CTRL_DEPTH_FUNC_EQUAL:    depth_test = incoming == stored;
      rg1_regs_pkg::RENDER_CTRL_DEPTH_FUNC_LEQUAL:   depth_test = incoming <= stored;
      rg1_regs_pkg::RENDER_CTRL_DEPTH_FUNC_GREATER:  depth_test = incoming >  stored;
      rg1_regs_pkg::RENDER_CTRL_DEPTH_FUNC_NOTEQUAL: depth_test = incoming != stored;
      rg1_regs_pkg::RENDER_CTRL_DEPTH_FUNC_GEQUAL:   depth_test = incoming >= stored;
      rg1_regs_pkg::RENDER_CTRL_DEPTH_FUNC_ALWAYS:   depth_test = 1'b1;
      default:                                       depth_test = 1'b0;
    endcase
  endfunction

  // NEVER and ALWAYS decide without the stored value, so such samples skip the memory read.
  function automatic logic depth_needs_read(rg1_regs_pkg::render_ctrl_depth_func_e f,
                                            logic test_en);
    depth_needs_read = test_en && f != rg1_regs_pkg::RENDER_CTRL_DEPTH_FUNC_NEVER &&
                       f != rg1_regs_pkg::RENDER_CTRL_DEPTH_FUNC_ALWAYS;
  endfunction

  // Byte-lane merge: lanes set in `strb` come from `hi`, the others from `lo`.
  function automatic word_t merge_bytes(word_t lo, word_t hi, strb_t strb);
    for (int unsigned b = 0; b < StrbW; b++) begin
      merge_bytes[8*b +: 8] = strb[b] ? hi[8*b +: 8] : lo[8*b +: 8];
    end
  endfunction

endpackage

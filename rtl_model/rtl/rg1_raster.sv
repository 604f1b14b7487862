// RG-1 interpolator: scan conversion of a set-up triangle at one sample offset, and the
// attribute planes evaluated at every covered sample, in order, one sample per clock.
//
// The RTL twin of core::SpanWalker (rtl_model/core/raster.cpp) followed by the per-sample plane
// stepping of shade_span() (rtl_model/core/pixel_pipe.cpp), bit for bit:
//   edge k inside where  A*(16*px + ox) + B*(16*py + oy) + C - bias >= 0
//   row py: [lo, hi] = bbox row clipped by each edge's bound (ceil / floor of n / 16|A|),
//   span start = origin + (lo - bbox.x0)*dx + (py - bbox.y0)*dy, then + dx per sample.
//
// Pipeline (docs/rtl.md has the timing):
//   IDLE  takes a triangle into the parameter registers.
//   PREP  one clock: the edge values at the first row (kk), their per-row change (16*B) and the
//         divisor 16*|A| of every edge; starts six dividers (rg1_raster_div), two per edge.
//   DIV   W / DivBitsPerCycle clocks (16 by default), then one clock that turns the unsigned
//         quotients into floor quotient / remainder pairs (raster.cpp: EdgeStep).
//   WALK  one row per clock: the three bounds of the row, the edge step to the next row (carry
//         the remainder, no division) and, for a non-empty row, the span into the span register
//         with its plane values at the first sample. An empty row costs its clock and nothing
//         else. The walker stops while the span register is full.
//   STEP  the sample stepper: one sample per clock from the span it holds, with x, y and the
//         seven plane values; the next span is loaded in the clock the last sample leaves, so
//         spans follow each other without a bubble.
// A new triangle is taken when the walker is idle and the span register empty, so its PREP and
// DIV run while the stepper emits the previous triangle's last span.
//
// Widths: int64 everywhere the C++ carries int64 (rg1_raster_pkg), so the unit is exact over the
// whole domain of the C++ walker; docs/rtl.md says where a chip would narrow.
module rg1_raster
  import rg1_raster_pkg::*;
#(
  // Quotient bits per clock of the edge dividers; must divide 64.
  parameter int unsigned DivBitsPerCycle = 4,
  // Opaque per-triangle payload carried to every sample (job index, sample plane, ...).
  parameter int unsigned TagW = 16
) (
  input  logic                clk_i,
  input  logic                rst_ni,

  // A set-up triangle at one sample offset (core::Triangle and SpanWalker's ox, oy).
  input  logic                in_valid_i,
  output logic                in_ready_o,
  input  coord_t              in_x0_i,       // bounding box [x0, x1) x [y0, y1), pixels
  input  coord_t              in_y0_i,
  input  coord_t              in_x1_i,
  input  coord_t              in_y1_i,
  input  logic [SubW-1:0]     in_ox_i,       // sample offset in 1/16 px
  input  logic [SubW-1:0]     in_oy_i,
  input  int_t                in_a_i [3],    // edge k: E = A*px + B*py + C, p in 1/16 px
  input  int_t                in_b_i [3],
  input  int_t                in_c_i [3],
  input  logic [2:0]          in_bias_i,     // bit k: 1 unless edge k is top or left
  input  int_t                in_origin_i [PlaneCount],  // plane values at (x0, y0) + offset
  input  int_t                in_dx_i [PlaneCount],      // per pixel, 16 extra fraction bits
  input  int_t                in_dy_i [PlaneCount],
  input  logic [TagW-1:0]     in_tag_i,

  // Covered samples, row by row, left to right.
  output logic                out_valid_o,
  input  logic                out_ready_i,
  output coord_t              out_x_o,
  output coord_t              out_y_o,
  output logic                out_first_o,   // the span's first sample (x is the span's x0)
  output logic                out_last_o,    // the span's last sample (x is x1 - 1)
  output int_t                out_plane_o [PlaneCount],
  output logic [TagW-1:0]     out_tag_o,      // the triangle's in_tag_i

  // No triangle in flight and no sample left to emit.
  output logic                idle_o
);

  localparam int unsigned DivW = IntW;

  typedef enum logic [1:0] { StIdle, StPrep, StDiv, StWalk } state_e;

  state_e state_q, state_d;

  // ---------------------------------------------------------------------------------------------
  // Parameter registers: loaded when a triangle is taken, held until the walker is done with it.
  coord_t          x0_q, x1_q, y1_q, y_q;
  logic [SubW-1:0] ox_q, oy_q;
  int_t            a_q [3], b_q [3], c_q [3];
  logic [2:0]      bias_q;
  logic [TagW-1:0] tag_q;
  int_t            dx_q [PlaneCount], dy_q [PlaneCount];
  int_t            row_q [PlaneCount];  // plane values at (x0, y_q): origin + (y_q - y0)*dy

  logic in_fire;
  logic sp_valid_q, sp_pop, walk_go, last_row;  // span register handshake (WALK, below)
  // The span register must be empty too: the stepper takes dx from the parameter registers when
  // it loads a span, so a waiting span must not see the next triangle's.
  assign in_ready_o = (state_q == StIdle) && !sp_valid_q;
  assign in_fire    = in_valid_i && in_ready_o;

  always_ff @(posedge clk_i) begin
    if (in_fire) begin
      x0_q   <= in_x0_i;
      x1_q   <= in_x1_i;
      y1_q   <= in_y1_i;
      ox_q   <= in_ox_i;
      oy_q   <= in_oy_i;
      a_q    <= in_a_i;
      b_q    <= in_b_i;
      c_q    <= in_c_i;
      bias_q <= in_bias_i;
      tag_q  <= in_tag_i;
      dx_q   <= in_dx_i;
      dy_q   <= in_dy_i;
    end
  end

  // ---------------------------------------------------------------------------------------------
  // PREP: per edge, kk = A*ox + B*sy + C - bias at the first row (sy = 16*y0 + oy) and the row
  // step 16*B. An edge with A > 0 bounds the row from below: px >= ceil(-kk / 16A), carried as
  // floor(-kk / 16A) and the remainder; A < 0 from above: px <= floor(kk / -16A); A = 0 keeps or
  // drops whole rows by the sign of kk.
  int_t sy;
  int_t kk [3], step [3], dvs [3], num [3], snum [3];
  logic pos [3], negk [3];

  assign sy = int_t'({y_q, 4'b0000}) + int_t'(oy_q);

  always_comb begin
    for (int unsigned k = 0; k < 3; k++) begin
      kk[k]   = a_q[k] * int_t'(ox_q) + b_q[k] * sy + c_q[k] - int_t'(bias_q[k]);
      step[k] = b_q[k] << 4;
      pos[k]  = !a_q[k][IntW-1] && a_q[k] != '0;
      negk[k] = a_q[k][IntW-1];
      dvs[k]  = pos[k] ? (a_q[k] << 4) : neg(a_q[k] << 4);
      num[k]  = pos[k] ? neg(kk[k]) : kk[k];
      snum[k] = pos[k] ? neg(step[k]) : step[k];
    end
  end

  // Two dividers per edge: the bound's start and its per-row step, |n| / d.
  logic       div_start;
  logic [5:0] div_busy;
  int_t       div_quot [6], div_rem [6];

  assign div_start = (state_q == StPrep);

  for (genvar k = 0; k < 3; k++) begin : g_div
    rg1_raster_div #(.W(DivW), .BitsPerCycle(DivBitsPerCycle)) u_start (
      .clk_i, .rst_ni, .start_i(div_start),
      .dividend_i(num[k][IntW-1] ? neg(num[k]) : num[k]), .divisor_i(dvs[k]),
      .busy_o(div_busy[2*k]), .quot_o(div_quot[2*k]), .rem_o(div_rem[2*k]));
    rg1_raster_div #(.W(DivW), .BitsPerCycle(DivBitsPerCycle)) u_step (
      .clk_i, .rst_ni, .start_i(div_start),
      .dividend_i(snum[k][IntW-1] ? neg(snum[k]) : snum[k]), .divisor_i(dvs[k]),
      .busy_o(div_busy[2*k+1]), .quot_o(div_quot[2*k+1]), .rem_o(div_rem[2*k+1]));
  end

  // Edge state, in raster.cpp's EdgeStep form: n = q*d + r, 0 <= r < d, and per row n changes
  // by dq*d + dr; A = 0 edges carry the edge value k and its row change dk instead.
  logic [1:0] e_kind_q [3];  // 2'b01: lower bound, 2'b10: upper bound, 2'b00: whole rows
  int_t       e_d_q [3], e_q_q [3], e_r_q [3], e_dq_q [3], e_dr_q [3], e_k_q [3], e_dk_q [3];
  logic       e_nneg_q [3], e_sneg_q [3];  // signs of the two dividends, for the floor fix-up

  // ---------------------------------------------------------------------------------------------
  // WALK: the row's bounds from the edge state, and the edge state of the next row.
  int_t lo, hi;
  logic row_empty, row_span;
  int_t e_q_n [3], e_r_n [3], e_k_n [3];
  int_t r_sum [3];

  always_comb begin
    lo = int_t'(x0_q);
    hi = int_t'(x1_q) - int_t'(1);
    row_empty = 1'b0;
    for (int unsigned k = 0; k < 3; k++) begin
      if (e_kind_q[k] == 2'b01) begin
        if (lt_s(lo, e_q_q[k] + int_t'(e_r_q[k] != '0))) lo = e_q_q[k] + int_t'(e_r_q[k] != '0);
      end else if (e_kind_q[k] == 2'b10) begin
        if (lt_s(e_q_q[k], hi)) hi = e_q_q[k];
      end else if (e_k_q[k][IntW-1]) begin
        row_empty = 1'b1;
      end
      // The next row: r + dr < 2d, so one conditional subtract keeps 0 <= r < d.
      r_sum[k] = e_r_q[k] + e_dr_q[k];
      if (r_sum[k] >= e_d_q[k]) begin
        e_r_n[k] = r_sum[k] - e_d_q[k];
        e_q_n[k] = e_q_q[k] + e_dq_q[k] + int_t'(1);
      end else begin
        e_r_n[k] = r_sum[k];
        e_q_n[k] = e_q_q[k] + e_dq_q[k];
      end
      e_k_n[k] = e_k_q[k] + e_dk_q[k];
    end
    row_span = !row_empty && !lt_s(hi, lo);
  end

  // Span register: one span between the walker and the stepper.
  coord_t sp_x_q, sp_xlast_q, sp_y_q;
  logic [TagW-1:0] sp_tag_q;
  int_t   sp_start_q [PlaneCount];
  coord_t di;

  assign last_row = (y_q + 1'b1 == y1_q);
  assign walk_go  = (state_q == StWalk) && (!sp_valid_q || sp_pop);
  assign di       = coord_t'(lo) - x0_q;

  // ---------------------------------------------------------------------------------------------
  // Control.
  always_comb begin
    state_d = state_q;
    unique case (state_q)
      StIdle: if (in_fire && in_y0_i < in_y1_i) state_d = StPrep;  // no rows: nothing to do
      StPrep: state_d = StDiv;
      StDiv:  if (div_busy == '0) state_d = StWalk;
      StWalk: if (walk_go && last_row) state_d = StIdle;
      default: state_d = StIdle;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= StIdle;
    end else begin
      state_q <= state_d;
    end
  end

  // Edge state and row registers (no reset: only read in WALK, after a triangle loaded them).
  always_ff @(posedge clk_i) begin
    if (in_fire) begin
      y_q   <= in_y0_i;
      row_q <= in_origin_i;
    end else if (walk_go) begin
      y_q <= y_q + 1'b1;
      for (int unsigned p = 0; p < PlaneCount; p++) row_q[p] <= row_q[p] + dy_q[p];
    end
    for (int unsigned k = 0; k < 3; k++) begin
      if (state_q == StPrep) begin
        e_kind_q[k] <= {negk[k], pos[k]};
        e_d_q[k]    <= dvs[k];
        e_nneg_q[k] <= num[k][IntW-1];
        e_sneg_q[k] <= snum[k][IntW-1];
        e_k_q[k]    <= kk[k];
        e_dk_q[k]   <= step[k];
      end else if (state_q == StDiv && div_busy == '0) begin
        e_q_q[k]  <= floor_q(e_nneg_q[k], div_quot[2*k], div_rem[2*k]);
        e_r_q[k]  <= floor_r(e_nneg_q[k], e_d_q[k], div_rem[2*k]);
        e_dq_q[k] <= floor_q(e_sneg_q[k], div_quot[2*k+1], div_rem[2*k+1]);
        e_dr_q[k] <= floor_r(e_sneg_q[k], e_d_q[k], div_rem[2*k+1]);
      end else if (walk_go) begin
        e_q_q[k] <= e_q_n[k];
        e_r_q[k] <= e_r_n[k];
        e_k_q[k] <= e_k_n[k];
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sp_valid_q <= 1'b0;
    end else if (walk_go && row_span) begin
      sp_valid_q <= 1'b1;
    end else if (sp_pop) begin
      sp_valid_q <= 1'b0;
    end
  end

  // The span's first sample: the row's value at x0 plus (lo - x0) steps. A 12 x 64 product per
  // plane, the only multiplier in the row path.
  always_ff @(posedge clk_i) begin
    if (walk_go && row_span) begin
      sp_x_q     <= coord_t'(lo);
      sp_xlast_q <= coord_t'(hi);
      sp_y_q     <= y_q;
      sp_tag_q   <= tag_q;
      for (int unsigned p = 0; p < PlaneCount; p++)
        sp_start_q[p] <= row_q[p] + int_t'(di) * dx_q[p];
    end
  end

  // ---------------------------------------------------------------------------------------------
  // STEP: the sample stepper. It keeps its own copy of dx, so the parameter registers are free
  // for the next triangle while it finishes a span.
  logic   st_valid_q, st_first_q, st_load, out_fire;
  coord_t st_x_q, st_xlast_q, st_y_q;
  logic [TagW-1:0] st_tag_q;
  int_t   st_val_q [PlaneCount], st_dx_q [PlaneCount];

  assign out_valid_o = st_valid_q;
  assign out_x_o     = st_x_q;
  assign out_y_o     = st_y_q;
  assign out_first_o = st_first_q;
  assign out_last_o  = (st_x_q == st_xlast_q);
  assign out_plane_o = st_val_q;
  assign out_tag_o   = st_tag_q;

  assign out_fire = st_valid_q && out_ready_i;
  assign st_load  = sp_valid_q && (!st_valid_q || (out_fire && out_last_o));
  assign sp_pop   = st_load;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      st_valid_q <= 1'b0;
    end else if (st_load) begin
      st_valid_q <= 1'b1;
    end else if (out_fire && out_last_o) begin
      st_valid_q <= 1'b0;
    end
  end

  always_ff @(posedge clk_i) begin
    if (st_load) begin
      st_x_q     <= sp_x_q;
      st_xlast_q <= sp_xlast_q;
      st_y_q     <= sp_y_q;
      st_tag_q   <= sp_tag_q;
      st_first_q <= 1'b1;
      st_val_q   <= sp_start_q;
      st_dx_q    <= dx_q;
    end else if (out_fire) begin
      st_x_q     <= st_x_q + 1'b1;
      st_first_q <= 1'b0;
      for (int unsigned p = 0; p < PlaneCount; p++) st_val_q[p] <= st_val_q[p] + st_dx_q[p];
    end
  end

  assign idle_o = (state_q == StIdle) && !sp_valid_q && !st_valid_q;

  // ---------------------------------------------------------------------------------------------
  // Assertions (checked with --assert in the verilated model).
`ifndef SYNTHESIS
  always_ff @(posedge clk_i) begin
    // A non-empty row lies inside the bounding box, so its coordinates fit CoordW.
    if (rst_ni && walk_go && row_span) begin
      assert (!lt_s(lo, int_t'(x0_q)) && lt_s(hi, int_t'(x1_q)))
        else $error("rg1_raster: span outside the bounding box");
    end
  end
`endif

endmodule

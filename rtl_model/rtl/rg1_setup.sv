// RG-1 triangle setup: one post-clip triangle in (snapped vertices and their attribute values
// in fixed point), the set-up triangle out (area, cull decision, orientation, bounding box, edge
// functions, fill-rule bias and seven attribute plane equations).
//
// The RTL twin of core::setup_fixed (rtl_model/core/setup.cpp), bit for bit:
//   area2 = E_01(v2) in int64; 0: ZERO_AREA; the sign gives the face and the cull decision
//   orient so that area2 > 0 (swap vertices 1 and 2); bbox of the snapped vertices clipped to
//   viewport and scissor, empty: OFFSCREEN
//   edge k (vertex k to k+1): A = ya - yb, B = xb - xa, C = -(A*xa + B*ya), bias = !(left | top)
//   plane p: nx, ny, nc = sum over vertices of value * (A, B, C of the opposite edge), and
//   dx, dy = round_div(nx, ny * 2^20, area2) as int64 (the C++ i128 quotient's low 64 bits).
//
// Pipeline (docs/rtl.md has the timing):
//   IN    input register: takes a triangle whenever it is empty (in_ready_o is registered).
//   EDGE  one clock: area, face, cull, orientation, bounding box, edges, bias. A triangle that
//         stops here (zero area, culled, offscreen) goes to DONE and frees IN at once.
//   NUM   one clock: the plane numerators nx, ny, nc of all seven planes (63 products) and the
//         start of fourteen dividers (rg1_setup_div), one per gradient; frees IN.
//   DIV   76 / DivBitsPerCycle clocks (19), then the rounding fix-up into dx, dy.
//   DONE  the result on the output port until out_ready_i; the next triangle's EDGE follows in
//         the next clock if IN holds one.
//
// Widths are those of rg1_setup_pkg: exact over the coordinate and value ranges the contract
// gives setup (docs/arithmetic.md, Setup: range); the wrapper refuses inputs outside them.
module rg1_setup
  import rg1_setup_pkg::*;
#(
  // Quotient bits per clock of the gradient dividers; must divide 76 (56 + 20 dividend bits).
  parameter int unsigned DivBitsPerCycle = 4,
  // Opaque per-triangle payload carried to the result.
  parameter int unsigned TagW = 16
) (
  input  logic                clk_i,
  input  logic                rst_ni,

  // One triangle after the clipper: vertices in the primitive's order.
  input  logic                in_valid_i,
  output logic                in_ready_o,
  input  coord_t              in_xs_i [3],     // snapped x, 1/16 px
  input  coord_t              in_ys_i [3],     // snapped y, 1/16 px, y down
  input  val_t                in_val_i [3*PlaneCount],  // attribute p of vertex i at 3*p + i
  input  logic [11:0]         in_width_i,      // FB_SIZE.WIDTH, 1..2048
  input  logic [11:0]         in_height_i,     // FB_SIZE.HEIGHT, 1..2048
  input  logic [11:0]         in_sc_x0_i,      // SCISSOR_MIN.X, inclusive
  input  logic [11:0]         in_sc_y0_i,      // SCISSOR_MIN.Y
  input  logic [12:0]         in_sc_x1_i,      // SCISSOR_MAX.X, exclusive
  input  logic [12:0]         in_sc_y1_i,      // SCISSOR_MAX.Y
  input  rg1_regs_pkg::render_ctrl_cull_e in_cull_i,  // RENDER_CTRL.CULL
  input  logic [TagW-1:0]     in_tag_i,

  // The set-up triangle (core::Triangle); fields past the outcome's test are don't-care.
  output logic                out_valid_o,
  input  logic                out_ready_i,
  output outcome_e            out_outcome_o,
  output logic                out_front_o,     // signed area < 0: front facing
  output coord_t              out_x_o [3],     // oriented vertices, area2 > 0
  output coord_t              out_y_o [3],
  output int_t                out_area2_o,
  output int_t                out_a_o [3],     // edge k: E = A*px + B*py + C, p in 1/16 px
  output int_t                out_b_o [3],
  output int_t                out_c_o [3],
  output logic [2:0]          out_bias_o,      // bit k: 1 unless edge k is top or left
  output box_t                out_x0_o,        // bounding box [x0, x1) x [y0, y1), pixels
  output box_t                out_y0_o,
  output box_t                out_x1_o,
  output box_t                out_y1_o,
  output int_t                out_nx_o [PlaneCount],   // a(p) = (nx*px + ny*py + nc) / area2
  output int_t                out_ny_o [PlaneCount],
  output wide_t               out_nc_o [PlaneCount],
  output int_t                out_dx_o [PlaneCount],   // per pixel, 16 extra fraction bits
  output int_t                out_dy_o [PlaneCount],
  output logic [TagW-1:0]     out_tag_o,

  // No triangle held anywhere.
  output logic                idle_o
);

  typedef enum logic [2:0] { StIdle, StEdge, StNum, StDiv, StDone } state_e;

  state_e state_q, state_d;

  // ---------------------------------------------------------------------------------------------
  // IN: the input register. Read by EDGE (everything) and NUM (the values), free after that.
  logic            in_full_q, in_fire, in_release;
  coord_t          xs_q [3], ys_q [3];
  val_t            val_q [3*PlaneCount];
  logic [11:0]     width_q, height_q, sc_x0_q, sc_y0_q;
  logic [12:0]     sc_x1_q, sc_y1_q;
  rg1_regs_pkg::render_ctrl_cull_e cull_q;
  logic [TagW-1:0] tag_q;

  assign in_ready_o = !in_full_q;
  assign in_fire    = in_valid_i && in_ready_o;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      in_full_q <= 1'b0;
    end else if (in_fire) begin
      in_full_q <= 1'b1;
    end else if (in_release) begin
      in_full_q <= 1'b0;
    end
  end

  // Data registers need no reset: only read while in_full_q says they hold a triangle.
  always_ff @(posedge clk_i) begin
    if (in_fire) begin
      xs_q     <= in_xs_i;
      ys_q     <= in_ys_i;
      val_q    <= in_val_i;
      width_q  <= in_width_i;
      height_q <= in_height_i;
      sc_x0_q  <= in_sc_x0_i;
      sc_y0_q  <= in_sc_y0_i;
      sc_x1_q  <= in_sc_x1_i;
      sc_y1_q  <= in_sc_y1_i;
      cull_q   <= in_cull_i;
      tag_q    <= in_tag_i;
    end
  end

  // ---------------------------------------------------------------------------------------------
  // EDGE: area, face, cull, orientation, bounding box, edge functions, bias.
  int_t     e_area, e_sa;
  logic     e_front, e_cull, e_empty;
  outcome_e e_outcome;
  coord_t   e_x [3], e_y [3];
  coord_t   e_xmin, e_xmax, e_ymin, e_ymax;
  box_t     e_x0, e_y0, e_x1, e_y1;
  int_t     e_a [3], e_b [3], e_c [3];
  logic [2:0] e_bias;

  always_comb begin
    // The C++ takes the differences in int32 and the products in int64; inside CoordW both
    // are exact in 64 bits.
    e_sa = (int_t'(xs_q[1]) - int_t'(xs_q[0])) * (int_t'(ys_q[2]) - int_t'(ys_q[0])) -
           (int_t'(xs_q[2]) - int_t'(xs_q[0])) * (int_t'(ys_q[1]) - int_t'(ys_q[0]));
    // Counter-clockwise in NDC (y up) is clockwise in window space: a negative signed area.
    e_front = e_sa[IntW-1];
    e_cull  = (cull_q == rg1_regs_pkg::RENDER_CTRL_CULL_BACK && !e_front) ||
              (cull_q == rg1_regs_pkg::RENDER_CTRL_CULL_FRONT && e_front);
    e_area  = e_front ? -e_sa : e_sa;
    // Orientation with area2 > 0: a front-facing triangle swaps vertices 1 and 2.
    e_x[0] = xs_q[0];
    e_y[0] = ys_q[0];
    e_x[1] = e_front ? xs_q[2] : xs_q[1];
    e_y[1] = e_front ? ys_q[2] : ys_q[1];
    e_x[2] = e_front ? xs_q[1] : xs_q[2];
    e_y[2] = e_front ? ys_q[1] : ys_q[2];

    // Bounding box: floor(v / 16) is the arithmetic shift; |v| < 2^17 gives |v >>> 4| < 2^13,
    // which box_t holds.
    e_xmin = coord_min3(e_x[0], e_x[1], e_x[2]);
    e_xmax = coord_max3(e_x[0], e_x[1], e_x[2]);
    e_ymin = coord_min3(e_y[0], e_y[1], e_y[2]);
    e_ymax = coord_max3(e_y[0], e_y[1], e_y[2]);
    e_x0 = box_max(box_max(box_t'(e_xmin >>> 4), box_t'(0)), box_t'({4'b0000, sc_x0_q}));
    e_y0 = box_max(box_max(box_t'(e_ymin >>> 4), box_t'(0)), box_t'({4'b0000, sc_y0_q}));
    e_x1 = box_min(box_min(box_t'(e_xmax >>> 4) + box_t'(1), box_t'({4'b0000, width_q})),
                   box_t'({3'b000, sc_x1_q}));
    e_y1 = box_min(box_min(box_t'(e_ymax >>> 4) + box_t'(1), box_t'({4'b0000, height_q})),
                   box_t'({3'b000, sc_y1_q}));
    e_empty = (e_x0 >= e_x1) || (e_y0 >= e_y1);

    // Edge k from vertex k to k+1 and its fill-rule bias (top-left rule).
    for (int unsigned k = 0; k < 3; k++) begin
      e_a[k]    = int_t'(e_y[k]) - int_t'(e_y[(k+1)%3]);
      e_b[k]    = int_t'(e_x[(k+1)%3]) - int_t'(e_x[k]);
      e_c[k]    = -(e_a[k] * int_t'(e_x[k]) + e_b[k] * int_t'(e_y[k]));
      e_bias[k] = !((e_y[(k+1)%3] < e_y[k]) || (e_y[(k+1)%3] == e_y[k] && e_x[(k+1)%3] > e_x[k]));
    end

    // Each triangle is counted by the first test it fails (docs/arithmetic.md, cull order).
    if (e_sa == '0)  e_outcome = OutZeroArea;
    else if (e_cull) e_outcome = OutCulled;
    else if (e_empty) e_outcome = OutOffscreen;
    else             e_outcome = OutOk;
  end

  // The triangle registers: EDGE's results, held through NUM, DIV and DONE.
  outcome_e        t_outcome_q;
  logic            t_front_q;
  coord_t          t_x_q [3], t_y_q [3];
  int_t            t_area_q, t_a_q [3], t_b_q [3], t_c_q [3];
  logic [2:0]      t_bias_q;
  box_t            t_x0_q, t_y0_q, t_x1_q, t_y1_q;
  logic [TagW-1:0] t_tag_q;

  always_ff @(posedge clk_i) begin
    if (state_q == StEdge) begin
      t_outcome_q <= e_outcome;
      t_front_q   <= e_front;
      t_x_q       <= e_x;
      t_y_q       <= e_y;
      t_area_q    <= e_area;
      t_a_q       <= e_a;
      t_b_q       <= e_b;
      t_c_q       <= e_c;
      t_bias_q    <= e_bias;
      t_x0_q      <= e_x0;
      t_y0_q      <= e_y0;
      t_x1_q      <= e_x1;
      t_y1_q      <= e_y1;
      t_tag_q     <= tag_q;
    end
  end

  // ---------------------------------------------------------------------------------------------
  // NUM: plane numerators. Vertex i's barycentric weight is the edge function of the opposite
  // edge (1, 2, 0); the values are taken in the oriented order (IN still holds them). nx and ny
  // feed the dividers this clock; nc (72 bits, only an output) is computed inside the register
  // block, so the verilated model spends its wide products once per triangle.
  int_t n_v [PlaneCount][3];
  int_t n_nx [PlaneCount], n_ny [PlaneCount];

  always_comb begin
    for (int unsigned p = 0; p < PlaneCount; p++) begin
      n_v[p][0] = int_t'({{(IntW-ValW){1'b0}}, val_q[3*p]});
      n_v[p][1] = int_t'({{(IntW-ValW){1'b0}}, val_q[3*p + (t_front_q ? 2 : 1)]});
      n_v[p][2] = int_t'({{(IntW-ValW){1'b0}}, val_q[3*p + (t_front_q ? 1 : 2)]});
      n_nx[p] = n_v[p][0] * t_a_q[1] + n_v[p][1] * t_a_q[2] + n_v[p][2] * t_a_q[0];
      n_ny[p] = n_v[p][0] * t_b_q[1] + n_v[p][1] * t_b_q[2] + n_v[p][2] * t_b_q[0];
    end
  end

  int_t  nx_q [PlaneCount], ny_q [PlaneCount];
  wide_t nc_q [PlaneCount];

  always_ff @(posedge clk_i) begin
    if (state_q == StNum) begin
      nx_q <= n_nx;
      ny_q <= n_ny;
      for (int unsigned p = 0; p < PlaneCount; p++) begin
        nc_q[p] <= wide_t'(nc_t'(n_v[p][0]) * nc_t'(t_c_q[1]) + nc_t'(n_v[p][1]) * nc_t'(t_c_q[2]) +
                           nc_t'(n_v[p][2]) * nc_t'(t_c_q[0]));
      end
    end
  end

  // ---------------------------------------------------------------------------------------------
  // DIV: one divider per gradient, |n| * 2^20 / area2, all started in NUM.
  logic                    div_start;
  logic [2*PlaneCount-1:0] div_busy;
  int_t                    div_quot [2*PlaneCount];
  rem_t                    div_rem [2*PlaneCount];
  rem_t                    div_den;

  assign div_start = (state_q == StNum);
  assign div_den   = rem_t'(t_area_q);  // area2 < 2^37 inside CoordW

  for (genvar p = 0; p < PlaneCount; p++) begin : g_div
    rg1_setup_div #(.DividendW(DivDividendW), .FracW(DivFracW), .RemW(DivRemW),
                    .BitsPerCycle(DivBitsPerCycle)) u_dx (
      .clk_i, .rst_ni, .start_i(div_start),
      .dividend_i(DivDividendW'(int_abs(n_nx[p]))), .divisor_i(div_den),
      .busy_o(div_busy[2*p]), .quot_o(div_quot[2*p]), .rem_o(div_rem[2*p]));
    rg1_setup_div #(.DividendW(DivDividendW), .FracW(DivFracW), .RemW(DivRemW),
                    .BitsPerCycle(DivBitsPerCycle)) u_dy (
      .clk_i, .rst_ni, .start_i(div_start),
      .dividend_i(DivDividendW'(int_abs(n_ny[p]))), .divisor_i(div_den),
      .busy_o(div_busy[2*p+1]), .quot_o(div_quot[2*p+1]), .rem_o(div_rem[2*p+1]));
  end

  logic div_done;
  assign div_done = (state_q == StDiv) && (div_busy == '0);

  // The gradients, rounded half up, modulo 2^64 as the C++ casts its i128 quotient to int64
  // (only a sliver of area2 ~ 1 with a full-range attribute exceeds 2^63 and wraps, in both).
  int_t dx_q [PlaneCount], dy_q [PlaneCount];

  always_ff @(posedge clk_i) begin
    if (div_done) begin
      for (int unsigned p = 0; p < PlaneCount; p++) begin
        dx_q[p] <= grad_round(nx_q[p][IntW-1], div_quot[2*p], div_rem[2*p], div_den);
        dy_q[p] <= grad_round(ny_q[p][IntW-1], div_quot[2*p+1], div_rem[2*p+1], div_den);
      end
    end
  end

  // ---------------------------------------------------------------------------------------------
  // Control.
  logic out_fire;
  assign out_fire   = (state_q == StDone) && out_ready_i;
  assign in_release = (state_q == StEdge && e_outcome != OutOk) || (state_q == StNum);

  always_comb begin
    state_d = state_q;
    unique case (state_q)
      StIdle: if (in_fire) state_d = StEdge;
      StEdge: state_d = (e_outcome == OutOk) ? StNum : StDone;
      StNum:  state_d = StDiv;
      StDiv:  if (div_done) state_d = StDone;
      StDone: if (out_fire) state_d = (in_full_q || in_fire) ? StEdge : StIdle;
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

  // ---------------------------------------------------------------------------------------------
  // Outputs: straight from the triangle, numerator and gradient registers.
  assign out_valid_o   = (state_q == StDone);
  assign out_outcome_o = t_outcome_q;
  assign out_front_o   = t_front_q;
  assign out_x_o       = t_x_q;
  assign out_y_o       = t_y_q;
  assign out_area2_o   = t_area_q;
  assign out_a_o       = t_a_q;
  assign out_b_o       = t_b_q;
  assign out_c_o       = t_c_q;
  assign out_bias_o    = t_bias_q;
  assign out_x0_o      = t_x0_q;
  assign out_y0_o      = t_y0_q;
  assign out_x1_o      = t_x1_q;
  assign out_y1_o      = t_y1_q;
  assign out_nx_o      = nx_q;
  assign out_ny_o      = ny_q;
  assign out_dx_o      = dx_q;
  assign out_dy_o      = dy_q;
  assign out_tag_o     = t_tag_q;
  assign out_nc_o      = nc_q;

  assign idle_o = (state_q == StIdle) && !in_full_q;

`ifndef SYNTHESIS
  initial begin
    assert (DivBitsPerCycle >= 1 && (DivDividendW + DivFracW) % DivBitsPerCycle == 0)
      else $fatal(1, "rg1_setup: DivBitsPerCycle must divide 76");
  end
  // Inside the ranges of rg1_setup_pkg the numerators fit the dividers' 56 bits.
  always_ff @(posedge clk_i) begin
    if (state_q == StNum) begin
      for (int unsigned p = 0; p < PlaneCount; p++) begin
        assert (int_abs(n_nx[p]) < (int_t'(1) <<< DivDividendW) &&
                int_abs(n_ny[p]) < (int_t'(1) <<< DivDividendW))
          else $error("rg1_setup: plane numerator beyond the divider");
      end
    end
  end
`endif

endmodule

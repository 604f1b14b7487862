// RG-1 AA resolve: at a SWAP under supersampling, reads every pixel's samples from the sample
// planes, filters them and writes the pixel to the display buffer in the colour format, in
// raster order, one sample read per clock.
//
// Per pixel, bit for bit what ResolveUnitCore (rtl_model/core/resolve_unit.cpp) computes
// (docs/arithmetic.md, Supersampling):
//   box (grid 2x2, grid 4x4, rotated, random; n = 1..16): c = (sum of n samples + n/2) / n
//   quincunx: c = (4·centre + the 4 corners + 4) / 8, the corners being plane 1's samples at
//             (x, y), (x+1, y), (x, y+1), (x+1, y+1), clamped to the last column and row
//   samples read back as 8 bits (RGB565 expanded by the contract's rule); the result packed
//   as RGBA8888 or as RGB565, dithered at the pixel when FB_FORMAT.DITHER is set
//   (rg1_color_pkg::pack565, the colour write's own datapath).
//
// One unit walks the frame, rather than colour write doing it between spans, because the
// resolve is a copy engine: its addresses come from a counter over the frame, not from the
// interpolator, and it needs a read port colour write does not have. docs/rtl.md has the case.
//
// Pipeline (docs/rtl.md has the timing diagram):
//   AG  address generator: pixel by pixel, sample by sample, one read request per clock; each
//       request pushes what its response is for (kind_e, first and last of the pixel, the half
//       word, and for the last the pixel's output address and dither index) into the meta FIFO.
//   AC  at each in-order response: expand, add into the pixel's sums (acc, and quincunx's
//       left and right corner pairs); the pixel's last response loads D1 with its sums.
//   D1  sums; the division (box reciprocal or quincunx shift) on the way out.
//   D2  8-bit channels; dither and packing on the way out.
//   W   write register; drives the write port.
// Latency: a pixel's last read accepted at cycle t, answered at t + L, is on mem_wr_valid_o at
// t + L + 3. Throughput: one read per clock while MaxOutstanding > L: n clocks a pixel for a
// box of n, 3 for quincunx (5 at a row start). The only ready-to-ready path is
// mem_rd_rsp_ready_o from mem_wr_ready_i (through D1, D2 and W, for a pixel's last response).
//
// A job is accepted only when the unit is idle (one per frame; its registers stay put while it
// runs). The output must not overlap the sample planes (the wrapper and the C++ core refuse
// such a job): reads run ahead of the writes, so a resolve in place would see its own output.
module rg1_resolve
  import rg1_resolve_pkg::*;
  import rg1_color_pkg::AddrW;
  import rg1_color_pkg::waddr_t;
  import rg1_color_pkg::word_t;
  import rg1_color_pkg::strb_t;
  import rg1_color_pkg::rgb_t;
#(
  // Reads in flight; a power of two, at least 2. Must exceed the memory's read latency for one
  // read per clock.
  parameter int unsigned MaxOutstanding = 8
) (
  input  logic                  clk_i,
  input  logic                  rst_ni,

  // The frame to resolve, from the command processor at a SWAP.
  input  logic                  job_valid_i,
  output logic                  job_ready_o,
  input  logic [AddrW-1:0]      job_src_i,        // SAMPLE_BASE: plane 0, row 0
  input  logic [AddrW-1:0]      job_plane_i,      // bytes from one sample plane to the next
  input  logic [AddrW-1:0]      job_src_pitch_i,  // bytes per sample-plane row
  input  logic [AddrW-1:0]      job_dst_i,        // the back buffer's COLOR_BASE
  input  logic [AddrW-1:0]      job_dst_pitch_i,  // COLOR_STRIDE
  input  dim_t                  job_width_i,      // pixels, 0 = nothing to do
  input  dim_t                  job_height_i,
  input  rg1_regs_pkg::fb_format_aa_e    job_aa_i,      // FB_FORMAT.AA: QUINCUNX or a box
  input  logic [CountW-1:0]     job_count_i,      // samples per pixel of a box, 1..16
  input  rg1_regs_pkg::fb_format_color_e job_format_i,  // FB_FORMAT.COLOR
  input  logic                  job_dither_i,     // FB_FORMAT.DITHER (RGB565 only)

  // Sample planes: read requests, and their responses in request order.
  output logic                  mem_rd_req_valid_o,
  input  logic                  mem_rd_req_ready_i,
  output waddr_t                mem_rd_req_addr_o,
  input  logic                  mem_rd_rsp_valid_i,
  output logic                  mem_rd_rsp_ready_o,
  input  word_t                 mem_rd_rsp_data_i,
  // Display buffer: byte-strobed word writes, one per pixel.
  output logic                  mem_wr_valid_o,
  input  logic                  mem_wr_ready_i,
  output waddr_t                mem_wr_addr_o,
  output word_t                 mem_wr_data_o,
  output strb_t                 mem_wr_strb_o,

  // Performance counter RESOLVED_PIXELS (wraps at 2^32).
  input  logic                  cnt_clear_i,
  output logic [31:0]           cnt_pixels_o,

  // No job running, nothing in flight, no write pending: memory holds every pixel.
  output logic                  idle_o
);

  localparam int unsigned PtrW = $clog2(MaxOutstanding);
  localparam int unsigned CntW = PtrW + 1;
  localparam logic [CntW-1:0] QDepth = CntW'(MaxOutstanding);

  // Quincunx read steps of a pixel: the left corner pair (row start only), the centre, the
  // right corner pair.
  localparam logic [3:0] StepL0 = 4'd0, StepL1 = 4'd1, StepC = 4'd2, StepR0 = 4'd3, StepR1 = 4'd4;

  // What a read's response is for. Kept within 64 bits (one machine word in the model).
  typedef struct packed {
    kind_e      kind;
    logic       first;    // the pixel's first read: its sums start from this sample
    logic       last;     // the pixel's last read: its sums go to D1
    logic       hi_half;  // RGB565: the sample is the word's upper half
    waddr_t     dst;      // the pixel's output word (used with last)
    logic       dst_hi;   // RGB565: the pixel is the output word's upper half
    logic [1:0] dx, dy;   // pixel x & 3, y & 3: the dither index
  } meta_t;

  // A pixel between the stages.
  typedef struct packed {
    waddr_t     dst;
    logic       dst_hi;
    logic [1:0] dx, dy;
  } pix_t;

  // ---------------------------------------------------------------------------------------------
  // Job registers: stay put from the job's acceptance to the end of its last write.
  logic                job_fire;
  logic [AddrW-1:0]    plane_q, src_pitch_q, dst_pitch_q;
  dim_t                width_q, height_q;
  logic                quincunx_q, rgb565_q, dither_q;
  logic [CountW-1:0]   count_q;

  assign job_ready_o = idle_o;
  assign job_fire    = job_valid_i && job_ready_o;

  always_ff @(posedge clk_i) begin
    if (job_fire) begin
      plane_q     <= job_plane_i;
      src_pitch_q <= job_src_pitch_i;
      dst_pitch_q <= job_dst_pitch_i;
      width_q     <= job_width_i;
      height_q    <= job_height_i;
      quincunx_q  <= (job_aa_i == rg1_regs_pkg::FB_FORMAT_AA_QUINCUNX);
      rgb565_q    <= (job_format_i == rg1_regs_pkg::FB_FORMAT_COLOR_RGB565);
      dither_q    <= job_dither_i;
      count_q     <= job_count_i;
    end
  end

  // ---------------------------------------------------------------------------------------------
  // AG: address generator.
  logic             ag_busy_q;
  dim_t             x_q, y_q;
  logic [3:0]       step_q;
  logic [AddrW-1:0] src_row_q, dst_row_q;  // plane 0's row y, the output's row y
  logic [AddrW-1:0] xo_q;                  // x · sample bytes
  logic [AddrW-1:0] soff_q;                // box: this sample's plane · plane bytes

  logic [AddrW-1:0] cb, x1_off, y1_off, rd_off, rd_addr, dst_addr;
  logic             last_x, last_y, rd_last, rd_first, req_fire;
  kind_e            rd_kind;

  // Meta FIFO state (declared here, used by the request's flow control).
  meta_t     m_q [MaxOutstanding];
  logic [PtrW-1:0] m_wr_ptr_q, m_rd_ptr_q;
  logic [CntW-1:0] m_count_q;
  logic      m_full, m_pop;

  assign cb     = rgb565_q ? AddrW'(2) : AddrW'(4);
  assign last_x = (x_q == width_q - 1'b1);
  assign last_y = (y_q == height_q - 1'b1);
  assign x1_off = last_x ? xo_q : xo_q + cb;          // the right corners' column, clamped
  assign y1_off = last_y ? '0 : src_pitch_q;          // the lower corners' row, clamped

  always_comb begin
    rd_off   = soff_q + xo_q;
    rd_kind  = KindBox;
    rd_last  = (step_q == 4'(count_q - 1'b1));
    rd_first = (step_q == '0);
    if (quincunx_q) begin
      rd_last  = (step_q == StepR1);
      rd_first = (step_q == StepL0) || (step_q == StepC && x_q != '0);
      unique case (step_q)
        StepL0: begin rd_off = plane_q + xo_q;            rd_kind = KindLeft;   end
        StepL1: begin rd_off = plane_q + xo_q + y1_off;   rd_kind = KindLeft;   end
        StepC:  begin rd_off = xo_q;                      rd_kind = KindCentre; end
        StepR0: begin rd_off = plane_q + x1_off;          rd_kind = KindRight;  end
        default: begin rd_off = plane_q + x1_off + y1_off; rd_kind = KindRight; end
      endcase
    end
    rd_addr  = src_row_q + rd_off;
    dst_addr = dst_row_q + xo_q;
  end

  assign m_full             = (m_count_q == QDepth);
  assign mem_rd_req_valid_o = ag_busy_q && !m_full;
  assign mem_rd_req_addr_o  = rd_addr[AddrW-1:2];

  // Bit 0 of an address is always 0 (every base and pitch is a multiple of the sample size);
  // named so lint knows.
  logic unused_addr_lsb;
  assign unused_addr_lsb = rd_addr[0] ^ dst_addr[0];
  assign req_fire           = mem_rd_req_valid_o && mem_rd_req_ready_i;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      ag_busy_q <= 1'b0;
    end else if (job_fire) begin
      ag_busy_q <= (job_width_i != '0) && (job_height_i != '0);
    end else if (req_fire && rd_last && last_x && last_y) begin
      ag_busy_q <= 1'b0;
    end
  end

  always_ff @(posedge clk_i) begin
    if (job_fire) begin
      x_q       <= '0;
      y_q       <= '0;
      step_q    <= '0;
      src_row_q <= job_src_i;
      dst_row_q <= job_dst_i;
      xo_q      <= '0;
      soff_q    <= '0;
    end else if (req_fire) begin
      if (!rd_last) begin
        step_q <= step_q + 1'b1;
        soff_q <= soff_q + plane_q;
      end else begin
        soff_q <= '0;
        if (last_x) begin
          x_q       <= '0;
          y_q       <= y_q + 1'b1;
          xo_q      <= '0;
          step_q    <= '0;  // a row start: quincunx reads the left pair again
          src_row_q <= src_row_q + src_pitch_q;
          dst_row_q <= dst_row_q + dst_pitch_q;
        end else begin
          x_q    <= x_q + 1'b1;
          xo_q   <= xo_q + cb;
          step_q <= quincunx_q ? StepC : '0;
        end
      end
    end
  end

  // ---------------------------------------------------------------------------------------------
  // Meta FIFO: one entry per read in flight.
  meta_t m_push, head;
  logic  head_valid;

  always_comb begin
    m_push.kind    = rd_kind;
    m_push.first   = rd_first;
    m_push.last    = rd_last;
    m_push.hi_half = rd_addr[1];
    m_push.dst     = dst_addr[AddrW-1:2];
    m_push.dst_hi  = dst_addr[1];
    m_push.dx      = x_q[1:0];
    m_push.dy      = y_q[1:0];
  end

  assign head       = m_q[m_rd_ptr_q];
  assign head_valid = (m_count_q != '0);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      m_wr_ptr_q <= '0;
      m_rd_ptr_q <= '0;
      m_count_q  <= '0;
    end else begin
      if (req_fire) m_wr_ptr_q <= m_wr_ptr_q + 1'b1;
      if (m_pop)    m_rd_ptr_q <= m_rd_ptr_q + 1'b1;
      if (req_fire && !m_pop) begin
        m_count_q <= m_count_q + 1'b1;
      end else if (m_pop && !req_fire) begin
        m_count_q <= m_count_q - 1'b1;
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (req_fire) m_q[m_wr_ptr_q] <= m_push;
  end

  // ---------------------------------------------------------------------------------------------
  // AC: accumulate each response into the pixel's sums.
  sum3_t acc_q, lpair_q, rpair_q;      // quincunx: 4·centre, the left and right corner pairs
  sum3_t acc_d, lpair_d, rpair_d, pix_sum;
  rgb_t  c;
  logic  rsp_fire;

  // Stage state downstream (declared here, used by the response's flow control).
  logic  d1_valid_q, d2_valid_q, w_valid_q;
  logic  d1_free, d2_free, w_free, d1_go, d2_go;

  assign mem_rd_rsp_ready_o = head_valid && (!head.last || d1_free);
  assign rsp_fire           = mem_rd_rsp_valid_i && mem_rd_rsp_ready_o;
  assign m_pop              = rsp_fire;

  always_comb begin
    if (rgb565_q) begin
      c = expand565(head.hi_half ? mem_rd_rsp_data_i[31:16] : mem_rd_rsp_data_i[15:0]);
    end else begin
      c = mem_rd_rsp_data_i[23:0];
    end
    acc_d   = head.first ? '0 : acc_q;
    rpair_d = head.first ? '0 : rpair_q;
    lpair_d = lpair_q;
    for (int unsigned k = 0; k < 3; k++) begin
      unique case (head.kind)
        KindBox:    acc_d[SumW*k +: SumW]   = acc_d[SumW*k +: SumW] + SumW'(c[8*k +: 8]);
        KindCentre: acc_d[SumW*k +: SumW]   = acc_d[SumW*k +: SumW] + SumW'({c[8*k +: 8], 2'b0});
        KindLeft:   lpair_d[SumW*k +: SumW] = (head.first ? '0 : lpair_q[SumW*k +: SumW]) + SumW'(c[8*k +: 8]);
        default:    rpair_d[SumW*k +: SumW] = rpair_d[SumW*k +: SumW] + SumW'(c[8*k +: 8]);
      endcase
      pix_sum[SumW*k +: SumW] = quincunx_q ?
          acc_d[SumW*k +: SumW] + lpair_d[SumW*k +: SumW] + rpair_d[SumW*k +: SumW] :
          acc_d[SumW*k +: SumW];
    end
  end

  // The alpha byte of an RGBA8888 sample takes no part (A = 255 on every write).
  logic [7:0] unused_alpha;
  assign unused_alpha = mem_rd_rsp_data_i[31:24];

  always_ff @(posedge clk_i) begin
    if (rsp_fire) begin
      acc_q   <= acc_d;
      rpair_q <= rpair_d;
      // After a pixel's last corner its right pair is the next pixel's left pair.
      lpair_q <= (quincunx_q && head.last) ? rpair_d : lpair_d;
    end
  end

  // ---------------------------------------------------------------------------------------------
  // D1: the pixel's sums; divided on the way to D2.
  sum3_t d1_sum_q;
  pix_t  d1_pix_q;
  rgb_t  d2_rgb_d;

  assign w_free  = !w_valid_q || mem_wr_ready_i;
  assign d2_go   = d2_valid_q && w_free;
  assign d2_free = !d2_valid_q || d2_go;
  assign d1_go   = d1_valid_q && d2_free;
  assign d1_free = !d1_valid_q || d1_go;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      d1_valid_q <= 1'b0;
    end else if (rsp_fire && head.last) begin
      d1_valid_q <= 1'b1;
    end else if (d1_go) begin
      d1_valid_q <= 1'b0;
    end
  end

  always_ff @(posedge clk_i) begin
    if (rsp_fire && head.last) begin
      d1_sum_q <= pix_sum;
      d1_pix_q <= '{dst: head.dst, dst_hi: head.dst_hi, dx: head.dx, dy: head.dy};
    end
  end

  always_comb begin
    for (int unsigned k = 0; k < 3; k++) begin
      d2_rgb_d[8*k +: 8] = resolve_divide(d1_sum_q[SumW*k +: SumW], quincunx_q, count_q);
    end
  end

  // ---------------------------------------------------------------------------------------------
  // D2: the pixel's 8-bit channels; packed on the way to W.
  rgb_t  d2_rgb_q;
  pix_t  d2_pix_q;
  word_t w_data_d;
  strb_t w_strb_d;
  logic [15:0] px565;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      d2_valid_q <= 1'b0;
    end else if (d1_go) begin
      d2_valid_q <= 1'b1;
    end else if (d2_go) begin
      d2_valid_q <= 1'b0;
    end
  end

  always_ff @(posedge clk_i) begin
    if (d1_go) begin
      d2_rgb_q <= d2_rgb_d;
      d2_pix_q <= d1_pix_q;
    end
  end

  always_comb begin
    px565 = rg1_color_pkg::pack565(d2_rgb_q, dither_q, d2_pix_q.dx, d2_pix_q.dy);
    if (rgb565_q) begin
      w_data_d = {px565, px565};
      w_strb_d = d2_pix_q.dst_hi ? 4'b1100 : 4'b0011;
    end else begin
      w_data_d = {8'hFF, d2_rgb_q};
      w_strb_d = 4'b1111;
    end
  end

  // ---------------------------------------------------------------------------------------------
  // W: the write register.
  waddr_t w_addr_q;
  word_t  w_data_q;
  strb_t  w_strb_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      w_valid_q <= 1'b0;
    end else if (d2_go) begin
      w_valid_q <= 1'b1;
    end else if (mem_wr_ready_i) begin
      w_valid_q <= 1'b0;
    end
  end

  always_ff @(posedge clk_i) begin
    if (d2_go) begin
      w_addr_q <= d2_pix_q.dst;
      w_data_q <= w_data_d;
      w_strb_q <= w_strb_d;
    end
  end

  assign mem_wr_valid_o = w_valid_q;
  assign mem_wr_addr_o  = w_addr_q;
  assign mem_wr_data_o  = w_data_q;
  assign mem_wr_strb_o  = w_strb_q;

  // ---------------------------------------------------------------------------------------------
  // Counter: a pixel counts when it is committed to the write register.
  logic [31:0] cnt_pixels_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cnt_pixels_q <= '0;
    end else if (cnt_clear_i) begin
      cnt_pixels_q <= '0;
    end else if (d2_go) begin
      cnt_pixels_q <= cnt_pixels_q + 32'd1;
    end
  end

  assign cnt_pixels_o = cnt_pixels_q;
  assign idle_o = !ag_busy_q && !head_valid && !d1_valid_q && !d2_valid_q && !w_valid_q;

  // ---------------------------------------------------------------------------------------------
  // Assertions (checked with --assert in the verilated model).
`ifndef SYNTHESIS
  always_ff @(posedge clk_i) begin
    if (rst_ni && job_fire) begin
      assert (job_aa_i == rg1_regs_pkg::FB_FORMAT_AA_QUINCUNX ||
              (job_count_i >= 5'd1 && job_count_i <= 5'd16))
        else $error("rg1_resolve: box count %0d outside 1..16", job_count_i);
    end
  end
`endif

endmodule

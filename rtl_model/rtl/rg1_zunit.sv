// RG-1 Z unit: depth test and depth write for a stream of samples, in order, one per clock.
//
// Per sample: round the interpolator's plane value to the stored depth, read the old depth from
// Z memory, compare with RENDER_CTRL.DEPTH_FUNC, write the new depth when it passes and writes
// are on, and tell colour write whether the sample survives. The behaviour is that of the Z part
// of shade_span() in rtl_model/core/pixel_pipe.cpp, bit for bit:
//   need_z = test | write;  zin = depth_from_plane(plane, z24)
//   pass   = !test | depth_pass(func, zin, zold)      (pass = 1 without need_z)
//   write zin when pass & write;  z_failed counts test & !compare, z_writes counts the writes.
//
// Pipeline (docs/rtl.md has the timing diagram):
//   S1   input register; the plane value is rounded and clamped on the way in.
//   RQ   read queue, MaxOutstanding entries: a sample enters when its read request is accepted
//        (or at once when it needs no read) and waits there for its in-order response.
//   DEC  at the queue head: compare against the response, push the result to the output FIFO,
//        load the write register. The write register drives the write port.
//   OUT  2-entry result FIFO towards colour write.
//
// Latency: a sample accepted at cycle t is at out_valid_o at cycle t + 2 + L, where L >= 1 is the
// memory's read latency (request handshake to response handshake); 3 cycles with a 1-cycle
// memory. Samples that need no read (test off, NEVER, ALWAYS) take 3 cycles but stay in order.
// Throughput: one sample per clock while MaxOutstanding > L and nothing stalls.
//
// Memory contract: responses come back in request order; a read whose request is accepted in a
// cycle after a write's handshake returns that write's data. Reads already in flight when an
// older sample writes the same bytes get the new bytes forwarded (per byte lane, so two Z16
// samples sharing a word never clobber each other), which makes back-to-back samples to the same
// address correct at full rate, without a stall.
//
// Addresses: byte addresses, 2-byte aligned for Z16 and 4-byte aligned for Z24 (DEPTH_BASE is
// 64-byte aligned and the pitch a multiple of the sample size); the bits below are ignored.
module rg1_zunit
  import rg1_zunit_pkg::*;
#(
  // Reads in flight; a power of two, at least 2. Must exceed the memory's read latency for full
  // rate; each entry costs a 30-bit address comparator for forwarding.
  parameter int unsigned MaxOutstanding = 8,
  // Opaque per-sample payload carried to the output (sample index, colour, ...).
  parameter int unsigned TagW = 16
) (
  input  logic                  clk_i,
  input  logic                  rst_ni,

  // Samples from the interpolator.
  input  logic                  in_valid_i,
  output logic                  in_ready_o,
  input  logic [AddrW-1:0]      in_addr_i,   // byte address of the sample's depth
  input  logic [PlaneW-1:0]     in_plane_i,  // plane value, two's complement (see the package)
  input  rg1_regs_pkg::render_ctrl_depth_func_e in_func_i,
  input  logic                  in_test_i,   // RENDER_CTRL.DEPTH_TEST
  input  logic                  in_write_i,  // RENDER_CTRL.DEPTH_WRITE
  input  logic                  in_z24_i,    // FB_FORMAT.DEPTH != Z16
  input  logic [TagW-1:0]       in_tag_i,

  // Z memory: read requests.
  output logic                  mem_rd_req_valid_o,
  input  logic                  mem_rd_req_ready_i,
  output waddr_t                mem_rd_req_addr_o,
  // Z memory: read responses, in request order.
  input  logic                  mem_rd_rsp_valid_i,
  output logic                  mem_rd_rsp_ready_o,
  input  word_t                 mem_rd_rsp_data_i,
  // Z memory: byte-strobed writes.
  output logic                  mem_wr_valid_o,
  input  logic                  mem_wr_ready_i,
  output waddr_t                mem_wr_addr_o,
  output word_t                 mem_wr_data_o,
  output strb_t                 mem_wr_strb_o,

  // Results towards colour write, in input order.
  output logic                  out_valid_o,
  input  logic                  out_ready_i,
  output logic                  out_pass_o,
  output logic [TagW-1:0]       out_tag_o,

  // Performance counters Z_FAILED and Z_WRITES (wrap at 2^32).
  input  logic                  cnt_clear_i,
  output logic [31:0]           cnt_z_failed_o,
  output logic [31:0]           cnt_z_writes_o,

  // Nothing in flight and no write pending: memory holds every result.
  output logic                  idle_o
);

  localparam int unsigned PtrW = $clog2(MaxOutstanding);
  localparam int unsigned CntW = PtrW + 1;
  localparam logic [CntW-1:0] QDepth = CntW'(MaxOutstanding);

  typedef logic [PtrW-1:0] ptr_t;
  typedef logic [CntW-1:0] cnt_t;

  // What a sample carries between S1 and DEC, tag aside: kept within 64 bits, so that the
  // verilated model handles it as one machine word instead of a wide vector (4% fewer
  // instructions per cycle, measured with callgrind).
  typedef struct packed {
    waddr_t                                waddr;
    logic                                  hi_half;   // Z16: the upper 16 bits of the word
    depth_t                                zin;
    rg1_regs_pkg::render_ctrl_depth_func_e func;
    logic                                  test;
    logic                                  write;
    logic                                  z24;
    logic                                  need_read;
  } sample_t;

  // Bytes written by older samples after this sample's read was issued: they override the
  // response lane by lane.
  typedef struct packed {
    word_t data;
    strb_t strb;
  } fwd_t;

  // ---------------------------------------------------------------------------------------------
  // S1: input register.
  logic    s1_valid_q;
  sample_t s1_q, s1_d;
  logic [TagW-1:0] s1_tag_q;
  logic    s1_go;       // leaves S1 for the read queue this cycle
  logic    in_fire;

  always_comb begin
    s1_d.waddr     = in_addr_i[AddrW-1:2];
    s1_d.hi_half   = in_addr_i[1];
    s1_d.zin       = depth_round(in_plane_i, in_z24_i);
    s1_d.func      = in_func_i;
    s1_d.test      = in_test_i;
    s1_d.write     = in_write_i;
    s1_d.z24       = in_z24_i;
    s1_d.need_read = depth_needs_read(in_func_i, in_test_i);
  end

  assign in_ready_o = !s1_valid_q || s1_go;
  assign in_fire    = in_valid_i && in_ready_o;

  // Ignored by design (see the header); named so lint knows.
  logic unused_addr_lsb;
  assign unused_addr_lsb = in_addr_i[0];

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_valid_q <= 1'b0;
    end else if (in_fire) begin
      s1_valid_q <= 1'b1;
    end else if (s1_go) begin
      s1_valid_q <= 1'b0;
    end
  end

  // Payload registers need no reset: they are only looked at under a valid bit.
  always_ff @(posedge clk_i) begin
    if (in_fire) begin
      s1_q     <= s1_d;
      s1_tag_q <= in_tag_i;
    end
  end

  // ---------------------------------------------------------------------------------------------
  // RQ: read queue, a circular buffer written at wr_ptr and decided at rd_ptr.
  sample_t q_smp_q [MaxOutstanding];
  fwd_t    q_fwd_q [MaxOutstanding];
  logic [TagW-1:0] q_tag_q [MaxOutstanding];
  ptr_t    q_wr_ptr_q, q_rd_ptr_q;
  cnt_t    q_count_q;
  logic    q_full, q_push, q_pop;

  assign q_full             = (q_count_q == QDepth);
  assign mem_rd_req_valid_o = s1_valid_q && s1_q.need_read && !q_full;
  assign mem_rd_req_addr_o  = s1_q.waddr;
  assign s1_go              = s1_valid_q && !q_full && (!s1_q.need_read || mem_rd_req_ready_i);
  assign q_push             = s1_go;

  // ---------------------------------------------------------------------------------------------
  // DEC: decide the queue head.
  sample_t head;
  fwd_t    head_fwd;
  logic    head_valid;
  logic    wr_free, out_free, dec_can, dec_fire;
  word_t   zold_word, zold, zin_word;
  logic    cmp, dec_pass, dec_wr, dec_fail;
  word_t   dec_wr_data;
  strb_t   dec_wr_strb;

  // Write register and output FIFO state (declared here, used by the decision).
  logic    wr_valid_q;
  waddr_t  wr_addr_q;
  word_t   wr_data_q;
  strb_t   wr_strb_q;
  logic [1:0] o_count_q;

  assign head       = q_smp_q[q_rd_ptr_q];
  assign head_fwd   = q_fwd_q[q_rd_ptr_q];
  assign head_valid = (q_count_q != '0);

  // Deciding needs room for the result and for its write. Neither depends on out_ready_i, and
  // only the write register's own handshake is looked at, so no path runs from colour write's
  // ready to the memory port.
  assign wr_free  = !wr_valid_q || mem_wr_ready_i;
  assign out_free = (o_count_q != 2'd2);
  assign dec_can  = head_valid && wr_free && out_free;

  assign mem_rd_rsp_ready_o = dec_can && head.need_read;
  assign dec_fire           = dec_can && (!head.need_read || mem_rd_rsp_valid_i);
  assign q_pop              = dec_fire;

  always_comb begin
    zold_word = merge_bytes(mem_rd_rsp_data_i, head_fwd.data, head_fwd.strb);
    if (head.z24) begin
      zold = zold_word;
    end else begin
      zold = {16'h0, head.hi_half ? zold_word[31:16] : zold_word[15:0]};
    end
    zin_word = {{(WordW - DepthW){1'b0}}, head.zin};
    cmp      = depth_test(head.func, zin_word, zold);
    dec_pass = !head.test || cmp;
    dec_wr   = dec_fire && dec_pass && head.write;
    dec_fail = dec_fire && head.test && !cmp;
    if (head.z24) begin
      dec_wr_data = zin_word;
      dec_wr_strb = 4'b1111;
    end else begin
      dec_wr_data = {head.zin[15:0], head.zin[15:0]};
      dec_wr_strb = head.hi_half ? 4'b1100 : 4'b0011;
    end
  end

  // What a sample entering the queue must take over: the write register's bytes (older, not yet
  // accepted by memory, or accepted this very cycle) and then this cycle's decision (newer).
  fwd_t push_fwd;
  always_comb begin
    push_fwd = '{data: '0, strb: '0};
    if (wr_valid_q && wr_addr_q == s1_q.waddr) begin
      push_fwd = '{data: wr_data_q, strb: wr_strb_q};
    end
    if (dec_wr && head.waddr == s1_q.waddr) begin
      push_fwd.data = merge_bytes(push_fwd.data, dec_wr_data, dec_wr_strb);
      push_fwd.strb = push_fwd.strb | dec_wr_strb;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      q_wr_ptr_q <= '0;
      q_rd_ptr_q <= '0;
      q_count_q  <= '0;
    end else begin
      if (q_push) q_wr_ptr_q <= q_wr_ptr_q + 1'b1;
      if (q_pop)  q_rd_ptr_q <= q_rd_ptr_q + 1'b1;
      if (q_push && !q_pop) begin
        q_count_q <= q_count_q + 1'b1;
      end else if (q_pop && !q_push) begin
        q_count_q <= q_count_q - 1'b1;
      end
    end
  end

  // Every queued sample is younger than the head, so the head's write is forwarded to each one
  // with the same word address (free entries too: harmless, a push overwrites them). The entry
  // being pushed is never a live one (the queue is not full), so its assignment comes last.
  always_ff @(posedge clk_i) begin
    for (int unsigned i = 0; i < MaxOutstanding; i++) begin
      if (dec_wr && q_smp_q[i].waddr == head.waddr) begin
        q_fwd_q[i].data <= merge_bytes(q_fwd_q[i].data, dec_wr_data, dec_wr_strb);
        q_fwd_q[i].strb <= q_fwd_q[i].strb | dec_wr_strb;
      end
    end
    if (q_push) begin
      q_smp_q[q_wr_ptr_q] <= s1_q;
      q_fwd_q[q_wr_ptr_q] <= push_fwd;
      q_tag_q[q_wr_ptr_q] <= s1_tag_q;
    end
  end

  // ---------------------------------------------------------------------------------------------
  // Write register.
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wr_valid_q <= 1'b0;
    end else if (dec_wr) begin
      wr_valid_q <= 1'b1;
    end else if (mem_wr_ready_i) begin
      wr_valid_q <= 1'b0;
    end
  end

  always_ff @(posedge clk_i) begin
    if (dec_wr) begin
      wr_addr_q <= head.waddr;
      wr_data_q <= dec_wr_data;
      wr_strb_q <= dec_wr_strb;
    end
  end

  assign mem_wr_valid_o = wr_valid_q;
  assign mem_wr_addr_o  = wr_addr_q;
  assign mem_wr_data_o  = wr_data_q;
  assign mem_wr_strb_o  = wr_strb_q;

  // ---------------------------------------------------------------------------------------------
  // OUT: two entries, so a result can be pushed every cycle while the previous one leaves.
  logic            o_pass_q [2];
  logic [TagW-1:0] o_tag_q  [2];
  logic            o_wr_ptr_q, o_rd_ptr_q;
  logic            o_pop;

  assign out_valid_o = (o_count_q != 2'd0);
  assign out_pass_o  = o_pass_q[o_rd_ptr_q];
  assign out_tag_o   = o_tag_q[o_rd_ptr_q];
  assign o_pop       = out_valid_o && out_ready_i;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      o_wr_ptr_q <= 1'b0;
      o_rd_ptr_q <= 1'b0;
      o_count_q  <= 2'd0;
    end else begin
      if (dec_fire) o_wr_ptr_q <= !o_wr_ptr_q;
      if (o_pop)    o_rd_ptr_q <= !o_rd_ptr_q;
      if (dec_fire && !o_pop) begin
        o_count_q <= o_count_q + 2'd1;
      end else if (o_pop && !dec_fire) begin
        o_count_q <= o_count_q - 2'd1;
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (dec_fire) begin
      o_pass_q[o_wr_ptr_q] <= dec_pass;
      o_tag_q[o_wr_ptr_q]  <= q_tag_q[q_rd_ptr_q];
    end
  end

  // ---------------------------------------------------------------------------------------------
  // Counters.
  logic [31:0] cnt_z_failed_q, cnt_z_writes_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cnt_z_failed_q <= '0;
      cnt_z_writes_q <= '0;
    end else if (cnt_clear_i) begin
      cnt_z_failed_q <= '0;
      cnt_z_writes_q <= '0;
    end else begin
      if (dec_fail) cnt_z_failed_q <= cnt_z_failed_q + 32'd1;
      if (dec_wr)   cnt_z_writes_q <= cnt_z_writes_q + 32'd1;
    end
  end

  assign cnt_z_failed_o = cnt_z_failed_q;
  assign cnt_z_writes_o = cnt_z_writes_q;

  assign idle_o = !s1_valid_q && !head_valid && !wr_valid_q && !out_valid_o;

  // ---------------------------------------------------------------------------------------------
  // Assertions (checked with --assert in the verilated model).
`ifndef SYNTHESIS
  initial begin
    assert (MaxOutstanding >= 2 && (MaxOutstanding & (MaxOutstanding - 1)) == 0)
      else $fatal(1, "MaxOutstanding must be a power of two >= 2");
  end
  always_ff @(posedge clk_i) begin
    if (rst_ni && in_fire) begin
      assert (in_addr_i[0] == 1'b0 && (!in_z24_i || in_addr_i[1] == 1'b0))
        else $error("rg1_zunit: misaligned depth address %h", in_addr_i);
    end
    // A response with nothing waiting for it would break the in-order pairing.
    if (rst_ni && mem_rd_rsp_valid_i) begin
      assert (head_valid) else $error("rg1_zunit: read response without a request");
    end
  end
`endif

endmodule

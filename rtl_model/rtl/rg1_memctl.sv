// RG-1 SDRAM controller: NumClients request ports share one SDRAM data bus of BusBytes a cycle.
//
// What it models is what docs/timing.md charges for memory: transfers at BusBytes per cycle,
// Banks banks with one open row each, RowMissCycles of dead bus whenever a request enters a row
// its bank does not have open (precharge + activate + CAS bubble), and arbitration with the
// display first. One request is served at a time, in grant order; the bus does not overlap one
// bank's row change with another bank's transfer (a period controller did not look ahead).
//
// Arbitration: at every grant slot the controller takes port 0 (scanout) when it asks, else the
// next asking port in round-robin order over ports 1..NumClients-1, starting after the port
// granted last. A grant slot is any idle cycle and the last data beat of a burst, so bursts
// follow each other without a bubble. A read is only granted when its port's response buffer
// has room for the whole burst (the SDRAM cannot be stalled once a read is under way).
//
// Timing of one request granted at cycle t (the cycle req_valid_i & req_ready_o):
//   open row:   data beats at t+1 .. t+B                 (B = req_len_i + 1)
//   row miss:   dead bus t+1 .. t+M, beats t+M+1 .. t+M+B  (M = RowMissCycles)
//   write:      wr_beat_o takes wr_data_i/wr_strb_i in each beat; wr_done_o with the last
//   read:       beat k's data is at rsp_valid_o two cycles after the beat (array latency 1,
//               response buffer 1), in order, rsp_last_o with the last word
//
// Data: the controller holds no storage. Its array port (mem_*) is a synchronous word array,
// read data one cycle after the beat; the SDRAM's cells are behavioural (C++ in the wrapper,
// core::VideoMemory in the chip), since the chip's functional model already owns the bytes.
//
// A burst must stay inside one row: clients split their traffic at row boundaries (and the
// approx model's page model counts a miss per row entered, so both agree on what a row is).
module rg1_memctl
  import rg1_memctl_pkg::*;
#(
  parameter int unsigned NumClients    = NumClientsDefault,
  parameter int unsigned BusBytes      = BusBytesDefault,       // power of two
  parameter int unsigned RowBytes      = RowBytesDefault,       // power of two, > BusBytes
  parameter int unsigned Banks         = BanksDefault,          // power of two, >= 2
  parameter int unsigned RowMissCycles = RowMissCyclesDefault,
  parameter int unsigned MaxBurst      = MaxBurstDefault,       // power of two, >= 2, words
  parameter int unsigned RspDepth      = RspDepthDefault        // power of two, >= MaxBurst
) (
  input  logic                                 clk_i,
  input  logic                                 rst_ni,

  // Requests: a burst of req_len_i + 1 bus words from bus-word address req_addr_i.
  input  logic                                 req_valid_i [NumClients],
  output logic                                 req_ready_o [NumClients],
  input  logic                                 req_write_i [NumClients],
  input  logic [AddrW-$clog2(BusBytes)-1:0]    req_addr_i  [NumClients],
  input  logic [$clog2(MaxBurst)-1:0]          req_len_i   [NumClients],

  // Write data: each client presents the next beat of its granted writes, in grant order; the
  // controller takes it in the cycles wr_beat_o is high. wr_done_o marks the burst's last beat.
  input  logic [8*BusBytes-1:0]                wr_data_i   [NumClients],
  input  logic [BusBytes-1:0]                  wr_strb_i   [NumClients],
  output logic                                 wr_beat_o   [NumClients],
  output logic                                 wr_done_o   [NumClients],

  // Read responses, per client, in request order.
  output logic                                 rsp_valid_o [NumClients],
  input  logic                                 rsp_ready_i [NumClients],
  output logic [8*BusBytes-1:0]                rsp_data_o  [NumClients],
  output logic                                 rsp_last_o  [NumClients],

  // The SDRAM's cells: one word per beat; mem_rdata_i is the word read in the previous cycle.
  output logic                                 mem_en_o,
  output logic                                 mem_we_o,
  output logic [AddrW-$clog2(BusBytes)-1:0]    mem_addr_o,
  output logic [8*BusBytes-1:0]                mem_wdata_o,
  output logic [BusBytes-1:0]                  mem_wstrb_o,
  input  logic [8*BusBytes-1:0]                mem_rdata_i,

  // MEM_BUSY_CYCLES (dead and data cycles) and MEM_ROW_MISSES, wrapping at 2^32.
  input  logic                                 cnt_clear_i,
  output logic [31:0]                          cnt_busy_o,
  output logic [31:0]                          cnt_row_miss_o,

  // No burst under way, no read data in flight or buffered.
  output logic                                 idle_o
);

  localparam int unsigned DataW   = 8 * BusBytes;
  localparam int unsigned WAddrW  = AddrW - $clog2(BusBytes);
  localparam int unsigned LenW    = $clog2(MaxBurst);
  localparam int unsigned BeatW   = LenW + 1;                      // 1 .. MaxBurst
  localparam int unsigned RowWords = RowBytes / BusBytes;
  localparam int unsigned ColW    = $clog2(RowWords);
  localparam int unsigned BankW   = $clog2(Banks);
  localparam int unsigned TagW    = WAddrW - ColW - BankW;         // row number / Banks
  localparam int unsigned ClientW = (NumClients > 1) ? $clog2(NumClients) : 1;
  localparam int unsigned MissW   = $clog2(RowMissCycles + 2);
  localparam int unsigned PtrW    = $clog2(RspDepth);
  localparam int unsigned CntW    = PtrW + 1;                      // 0 .. RspDepth

  typedef logic [WAddrW-1:0]  waddr_t;
  typedef logic [DataW-1:0]   data_t;
  typedef logic [BeatW-1:0]   beats_t;
  typedef logic [TagW-1:0]    tag_t;
  typedef logic [BankW-1:0]   bank_t;
  typedef logic [ClientW-1:0] client_t;
  typedef logic [PtrW-1:0]    ptr_t;
  typedef logic [CntW-1:0]    cnt_t;

  typedef enum logic [1:0] {
    StIdle,   // nothing granted
    StOpen,   // the granted request's bank changes row: dead bus
    StData    // one beat per cycle
  } state_e;

  // ---------------------------------------------------------------------------------------------
  // State of the burst under way.
  state_e            state_q;
  logic [MissW-1:0]  miss_left_q;   // dead cycles still to go in StOpen
  beats_t            beats_left_q;  // beats still to go in StData, this cycle's included
  client_t           cur_client_q;
  logic              cur_write_q;
  waddr_t            cur_addr_q;    // this beat's word address

  // Open row of each bank.
  logic [Banks-1:0]  open_valid_q;
  tag_t              open_tag_q [Banks];

  // Round robin: the first non-priority port to look at in the next grant slot.
  client_t           rr_q;

  // Per-client response buffers, and the words each client has reserved in its buffer: buffered
  // plus still to come from granted reads.
  data_t             rf_data_q  [NumClients][RspDepth];
  logic              rf_last_q  [NumClients][RspDepth];
  ptr_t              rf_wptr_q  [NumClients];
  ptr_t              rf_rptr_q  [NumClients];
  cnt_t              rf_count_q [NumClients];
  cnt_t              rf_resv_q  [NumClients];

  // The read beat of the previous cycle, whose data is on mem_rdata_i now.
  logic              rd_valid_q;
  logic              rd_last_q;
  client_t           rd_client_q;

  // ---------------------------------------------------------------------------------------------
  // Arbitration.
  logic [NumClients-1:0] eligible;
  always_comb begin
    for (int unsigned c = 0; c < NumClients; c++) begin
      // A read needs room for all its words: reserved + (len + 1) <= RspDepth.
      eligible[c] = req_valid_i[c] &&
                    (req_write_i[c] ||
                     ({1'b0, rf_resv_q[c]} + (CntW + 1)'(req_len_i[c]) + (CntW + 1)'(1)
                      <= (CntW + 1)'(RspDepth)));
    end
  end

  logic    grant_any;
  client_t grant_c;
  client_t cand;
  always_comb begin
    grant_any = 1'b0;
    grant_c   = '0;
    cand      = rr_q;
    if (eligible[0]) begin
      grant_any = 1'b1;
    end else begin
      for (int unsigned k = 0; k + 1 < NumClients; k++) begin
        if (!grant_any && eligible[cand]) begin
          grant_any = 1'b1;
          grant_c   = cand;
        end
        cand = (cand == client_t'(NumClients - 1)) ? client_t'(1) : cand + client_t'(1);
      end
    end
  end

  logic   beat, last_beat, slot, accept;
  assign beat      = (state_q == StData);
  assign last_beat = beat && (beats_left_q == beats_t'(1));
  assign slot      = (state_q == StIdle) || last_beat;
  assign accept    = slot && grant_any;

  always_comb begin
    for (int unsigned c = 0; c < NumClients; c++) begin
      req_ready_o[c] = accept && (grant_c == client_t'(c));
    end
  end

  // The granted request and the row it enters.
  waddr_t g_addr;
  beats_t g_beats;
  bank_t  g_bank;
  tag_t   g_tag;
  logic   g_hit;
  assign g_addr  = req_addr_i[grant_c];
  assign g_beats = beats_t'(req_len_i[grant_c]) + beats_t'(1);
  assign g_bank  = g_addr[ColW +: BankW];
  assign g_tag   = g_addr[WAddrW-1 -: TagW];
  assign g_hit   = open_valid_q[g_bank] && (open_tag_q[g_bank] == g_tag);

  // ---------------------------------------------------------------------------------------------
  // The burst under way.
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q      <= StIdle;
      miss_left_q  <= '0;
      beats_left_q <= '0;
      cur_client_q <= '0;
      cur_write_q  <= 1'b0;
      cur_addr_q   <= '0;
      open_valid_q <= '0;
      rr_q         <= client_t'(NumClients > 1 ? 1 : 0);
    end else if (accept) begin
      cur_client_q <= grant_c;
      cur_write_q  <= req_write_i[grant_c];
      cur_addr_q   <= g_addr;
      beats_left_q <= g_beats;
      open_valid_q[g_bank] <= 1'b1;
      if (g_hit || RowMissCycles == 0) begin
        state_q <= StData;
      end else begin
        state_q     <= StOpen;
        miss_left_q <= MissW'(RowMissCycles);
      end
      if (grant_c != '0) begin
        rr_q <= (grant_c == client_t'(NumClients - 1)) ? client_t'(1) : grant_c + client_t'(1);
      end
    end else begin
      unique case (state_q)
        StOpen: begin
          miss_left_q <= miss_left_q - MissW'(1);
          if (miss_left_q == MissW'(1)) state_q <= StData;
        end
        StData: begin
          cur_addr_q   <= cur_addr_q + waddr_t'(1);
          beats_left_q <= beats_left_q - beats_t'(1);
          if (last_beat) state_q <= StIdle;
        end
        default: ;
      endcase
    end
  end

  // Row tags need no reset: they are only looked at under open_valid_q.
  always_ff @(posedge clk_i) begin
    if (accept) open_tag_q[g_bank] <= g_tag;
  end

  // ---------------------------------------------------------------------------------------------
  // The array port and the write-data handshake.
  assign mem_en_o    = beat;
  assign mem_we_o    = beat && cur_write_q;
  assign mem_addr_o  = cur_addr_q;
  assign mem_wdata_o = mem_we_o ? wr_data_i[cur_client_q] : '0;
  assign mem_wstrb_o = mem_we_o ? wr_strb_i[cur_client_q] : '0;

  always_comb begin
    for (int unsigned c = 0; c < NumClients; c++) begin
      wr_beat_o[c] = mem_we_o && (cur_client_q == client_t'(c));
      wr_done_o[c] = wr_beat_o[c] && last_beat;
    end
  end

  // ---------------------------------------------------------------------------------------------
  // Read data: the beat's word arrives on mem_rdata_i the next cycle and enters its client's
  // response buffer at that cycle's edge.
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rd_valid_q  <= 1'b0;
      rd_last_q   <= 1'b0;
      rd_client_q <= '0;
    end else begin
      rd_valid_q  <= beat && !cur_write_q;
      rd_last_q   <= last_beat;
      rd_client_q <= cur_client_q;
    end
  end

  logic rf_push [NumClients];
  logic rf_pop  [NumClients];
  logic rf_resv [NumClients];  // a read of this client is granted this cycle
  always_comb begin
    for (int unsigned c = 0; c < NumClients; c++) begin
      rf_push[c]     = rd_valid_q && (rd_client_q == client_t'(c));
      rsp_valid_o[c] = (rf_count_q[c] != '0);
      rf_pop[c]      = rsp_valid_o[c] && rsp_ready_i[c];
      rf_resv[c]     = req_ready_o[c] && !req_write_i[c];
      rsp_data_o[c]  = rf_data_q[c][rf_rptr_q[c]];
      rsp_last_o[c]  = rf_last_q[c][rf_rptr_q[c]];
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      for (int unsigned c = 0; c < NumClients; c++) begin
        rf_wptr_q[c]  <= '0;
        rf_rptr_q[c]  <= '0;
        rf_count_q[c] <= '0;
        rf_resv_q[c]  <= '0;
      end
    end else begin
      // At most one client is pushed in a cycle, so its write pointer is addressed by index
      // rather than by a loop over clients (the verilated model then updates one, not seven).
      if (rd_valid_q) rf_wptr_q[rd_client_q] <= rf_wptr_q[rd_client_q] + ptr_t'(1);
      for (int unsigned c = 0; c < NumClients; c++) begin
        if (rf_pop[c])  rf_rptr_q[c] <= rf_rptr_q[c] + ptr_t'(1);
        if (rf_push[c] && !rf_pop[c]) begin
          rf_count_q[c] <= rf_count_q[c] + cnt_t'(1);
        end else if (rf_pop[c] && !rf_push[c]) begin
          rf_count_q[c] <= rf_count_q[c] - cnt_t'(1);
        end
        rf_resv_q[c] <= rf_resv_q[c] + (rf_resv[c] ? cnt_t'(g_beats) : cnt_t'(0))
                                     - (rf_pop[c] ? cnt_t'(1) : cnt_t'(0));
      end
    end
  end

  // Buffer words need no reset: they are only looked at under rsp_valid_o. One push at most
  // per cycle, to the client the read beat was for.
  always_ff @(posedge clk_i) begin
    if (rd_valid_q) begin
      rf_data_q[rd_client_q][rf_wptr_q[rd_client_q]] <= mem_rdata_i;
      rf_last_q[rd_client_q][rf_wptr_q[rd_client_q]] <= rd_last_q;
    end
  end

  // ---------------------------------------------------------------------------------------------
  // Counters and status.
  logic [31:0] cnt_busy_q, cnt_row_miss_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cnt_busy_q     <= '0;
      cnt_row_miss_q <= '0;
    end else if (cnt_clear_i) begin
      cnt_busy_q     <= '0;
      cnt_row_miss_q <= '0;
    end else begin
      if (state_q != StIdle)                           cnt_busy_q     <= cnt_busy_q + 32'd1;
      if (accept && !(g_hit || RowMissCycles == 0))    cnt_row_miss_q <= cnt_row_miss_q + 32'd1;
    end
  end
  assign cnt_busy_o     = cnt_busy_q;
  assign cnt_row_miss_o = cnt_row_miss_q;

  logic buffers_empty;
  always_comb begin
    buffers_empty = 1'b1;
    for (int unsigned c = 0; c < NumClients; c++) begin
      if (rf_count_q[c] != '0) buffers_empty = 1'b0;
    end
  end
  assign idle_o = (state_q == StIdle) && !rd_valid_q && buffers_empty;

  // ---------------------------------------------------------------------------------------------
  // Assertions (checked with --assert in the verilated model).
`ifndef SYNTHESIS
  initial begin
    assert (NumClients >= 2 && NumClients <= 8) else $fatal(1, "NumClients must be 2..8");
    assert (BusBytes >= 1 && (BusBytes & (BusBytes - 1)) == 0 && BusBytes <= 8)
      else $fatal(1, "BusBytes must be a power of two up to 8");
    assert (RowBytes > BusBytes && (RowBytes & (RowBytes - 1)) == 0)
      else $fatal(1, "RowBytes must be a power of two above BusBytes");
    assert (Banks >= 2 && (Banks & (Banks - 1)) == 0) else $fatal(1, "Banks: power of two >= 2");
    assert (MaxBurst >= 2 && (MaxBurst & (MaxBurst - 1)) == 0 && MaxBurst <= RowWords)
      else $fatal(1, "MaxBurst must be a power of two, 2 .. RowBytes / BusBytes");
    assert (RspDepth >= MaxBurst && (RspDepth & (RspDepth - 1)) == 0)
      else $fatal(1, "RspDepth must be a power of two >= MaxBurst");
  end
  always_ff @(posedge clk_i) begin
    // A burst must end in the row it starts in.
    if (rst_ni && accept) begin
      assert ({1'b0, g_addr[ColW-1:0]} + (ColW + 1)'(g_beats) <= (ColW + 1)'(RowWords))
        else $error("rg1_memctl: burst at word %h of %0d words crosses a row", g_addr, g_beats);
    end
  end
`endif

endmodule

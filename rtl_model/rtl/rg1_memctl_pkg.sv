// Shared constants of the RG-1 SDRAM controller (rg1_memctl.sv). The defaults are the default
// board of the approx model, rg1::sc::MemoryParams in rtl_model/sc/timing_config.h; the C++
// reference model (rtl_model/mem/sdram_controller.h) takes the same numbers. docs/rtl.md,
// "Memory controller", describes the interface and its timing.
package rg1_memctl_pkg;

  // Video memory is byte addressed with 32-bit addresses. The controller's ports carry bus-word
  // addresses (byte address / BusBytes), since every transfer moves whole bus words.
  localparam int unsigned AddrW = 32;

  // MemoryParams defaults: 64-bit bus (8 bytes a cycle), 2 KiB rows, 4 banks (row r in bank
  // r mod 4), 6 cycles to change a bank's open row (precharge tRP 2 + activate tRCD 2 + the CAS
  // bubble 2, at 100 MHz).
  localparam int unsigned BusBytesDefault      = 8;
  localparam int unsigned RowBytesDefault      = 2048;
  localparam int unsigned BanksDefault         = 4;
  localparam int unsigned RowMissCyclesDefault = 6;
  // Longest burst a client may ask for, in bus words: 128 bytes, 1/16 of a row.
  localparam int unsigned MaxBurstDefault      = 16;
  // Read response buffer per client, in bus words: two bursts, so a streaming reader can have
  // its next burst granted while the previous one drains.
  localparam int unsigned RspDepthDefault      = 32;

  // The client ports of the chip, in the approx model's order (rg1::sc::Client) except that
  // scanout comes first: port 0 has fixed priority over all others.
  localparam int unsigned NumClientsDefault = 7;
  typedef enum logic [2:0] {
    ClientScanout    = 3'd0,
    ClientZRead      = 3'd1,
    ClientZWrite     = 3'd2,
    ClientColorWrite = 3'd3,
    ClientColorRead  = 3'd4,
    ClientVertex     = 3'd5,
    ClientHost       = 3'd6
  } client_e;

endpackage

#include "platform/approx_board.h"

#include <stdexcept>

#include "rg1/regs.h"
#include "rtl_model/sc/kernel.h"
#include "traces/chrome_trace.h"

namespace rg1::platform {

namespace {
driver::BusResult from_tlm(tlm::tlm_response_status s) {
  switch (s) {
    case tlm::TLM_OK_RESPONSE: return driver::BusResult::kOk;
    case tlm::TLM_GENERIC_ERROR_RESPONSE: return driver::BusResult::kBadValue;  // host_target.h
    default: return driver::BusResult::kBusError;
  }
}
}  // namespace

driver::BusResult ApproxMmio::write(uint32_t addr, uint32_t data) { return from_tlm(bus_.write(addr, data)); }

size_t ApproxMmio::write_words(uint32_t addr, const uint32_t* data, size_t n, driver::BusResult& failed) {
  tlm::tlm_response_status s = tlm::TLM_OK_RESPONSE;
  const size_t done = bus_.write_words(addr, data, n, s);
  failed = from_tlm(s);
  return done;
}

driver::BusResult ApproxMmio::read(uint32_t addr, uint32_t& data) { return from_tlm(bus_.read(addr, data)); }

uint32_t ApproxMmio::poll(uint32_t addr, uint32_t mask, const std::function<bool(uint32_t)>& done,
                          uint64_t deadline_ps, uint64_t& reads) {
  const bool unchanged_between_events = sc::ApproxChip::read_is_state(addr);
  const bool fifo_free_only = addr == regs::STATUS && (mask & ~regs::status::FIFO_FREE.mask()) == 0;
  const auto sleep = [this](const sc_core::sc_event& timeout) { chip_.wait_fifo_pop(timeout); };
  uint64_t quiet_until_ps = 0;
  for (;;) {
    const uint32_t v = read32(addr);
    ++reads;
    if (done(v) || now_ps() >= deadline_ps) return v;
    if (fifo_free_only)
      reads += bus_.sleep_through_reads(deadline_ps, sleep);
    else if (unchanged_between_events)
      reads += bus_.skip_unchanged_reads(deadline_ps, quiet_until_ps);
  }
}

bool ApproxMmio::wait_interrupt(uint64_t timeout_ps) {
  return bus_.wait_until(chip_.irq_event(), [this] { return chip_.irq(); }, timeout_ps);
}

struct ApproxBoard::Trace {
  traces::ChromeTrace chrome;
  Trace(const std::string& path) : chrome(path, "RG-1 approx") {}
};

ApproxBoard::ApproxBoard(const ApproxBoardConfig& cfg) : cfg_(cfg) {
  sc::fresh_kernel();
  chip_ = std::make_unique<sc::ApproxChip>("rg1", cfg_.timing, cfg_.chip);
  if (!cfg_.timed_units.empty()) chip_->use_units(cfg_.timed_units);
  if (!cfg_.trace_path.empty()) {
    trace_ = std::make_unique<Trace>(cfg_.trace_path);
    chip_->add_observer(&trace_->chrome);
  }
}

ApproxBoard::~ApproxBoard() = default;

void ApproxBoard::run(const Program& program) {
  if (ran_) throw std::logic_error("an ApproxBoard runs one program; open another board for the next");
  ran_ = true;
  sc::HostCpu host("host", cfg_.timing.bus, [&](sc::HostBus& hb) {
    ApproxMmio bus(hb, *chip_);
    program(bus);
    hb.sync();
    end_ps_ = hb.now_ps();
  });
  host.socket.bind(chip_->socket());
  sc_core::sc_start();
  if (trace_) trace_->chrome.finish(chip_->snapshot());
  if (host.error()) std::rethrow_exception(host.error());
}

}  // namespace rg1::platform

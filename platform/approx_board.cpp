#include "platform/approx_board.h"

#include <stdexcept>
#include <utility>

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

driver::BusResult ApproxMmio::read(uint32_t addr, uint32_t& data) { return from_tlm(bus_.read(addr, data)); }

bool ApproxMmio::wait_interrupt(uint64_t timeout_ps) {
  return bus_.wait_until(chip_.irq_event(), [this] { return chip_.irq(); }, timeout_ps);
}

namespace {
// A Z unit with its own clock, as ApproxChip::use_units takes it.
class ClockedZUnit final : public sc::TimedUnit {
 public:
  ClockedZUnit(core::ZUnit* z, std::function<uint64_t()> clocks) : z_(z), clocks_(std::move(clocks)) {}
  sc::Unit unit() const override { return sc::kZunit; }
  void install(core::PixelUnits& slots) override { slots.zunit = z_; }
  uint64_t clocks() const override { return clocks_ ? clocks_() : 0; }

 private:
  core::ZUnit* z_;
  std::function<uint64_t()> clocks_;
};
}  // namespace

struct ApproxBoard::Trace {
  traces::ChromeTrace chrome;
  Trace(const std::string& path) : chrome(path, "RG-1 approx") {}
};

ApproxBoard::ApproxBoard(const ApproxBoardConfig& cfg) : cfg_(cfg) {
  sc::fresh_kernel();
  chip_ = std::make_unique<sc::ApproxChip>("rg1", cfg_.timing, cfg_.chip);
  if (cfg_.zunit) {
    zunit_ = std::make_unique<ClockedZUnit>(cfg_.zunit, cfg_.zunit_clocks);
    chip_->use_units({zunit_.get()});
  }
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

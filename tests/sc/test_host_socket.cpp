// The host bus's plumbing under the timing model: the memory controller's reservation ring
// against std::deque, and the host target's socket, which serves blocking accesses only.
#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "rtl_model/sc/ring_deque.h"
#include "tests/sc/approx_test_util.h"

using namespace rg1;

TEST(HostSocket, RingDequeMatchesStdDequeOnRandomOperations) {
  std::mt19937 rng(7);
  sc::RingDeque<uint64_t> ring;
  std::deque<uint64_t> ref;
  for (int i = 0; i < 200000; ++i) {
    const uint32_t op = rng() % 8;
    // Runs of pushes grow the ring through several doublings while it is wrapped.
    if (op < 4 || ref.empty()) {
      const uint64_t v = rng();
      ring.push_back(v);
      ref.push_back(v);
    } else if (op == 4) {
      const uint64_t v = rng();
      ring.push_front(v);
      ref.push_front(v);
    } else {
      ring.pop_front();
      ref.pop_front();
    }
    ASSERT_EQ(ring.size(), ref.size());
    ASSERT_EQ(ring.empty(), ref.empty());
    if (!ref.empty()) {
      ASSERT_EQ(ring.front(), ref.front());
    }
    if (i % 997 == 0) {
      size_t k = 0;
      for (uint64_t v : ring) ASSERT_EQ(v, ref[k++]);
      ASSERT_EQ(k, ref.size());
    }
  }
  ring.clear();
  EXPECT_TRUE(ring.empty());
  EXPECT_TRUE(ring.begin() == ring.end());
}

TEST(HostSocket, TheChipRefusesApproximatelyTimedAccessesDirectMemoryAndDebugTransport) {
  test::BareChip b;
  uint32_t data = 0;
  tlm::tlm_generic_payload t;
  t.set_command(tlm::TLM_READ_COMMAND);
  t.set_address(regs::STATUS);
  t.set_data_ptr(reinterpret_cast<unsigned char*>(&data));
  t.set_data_length(4);
  t.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  tlm::tlm_fw_transport_if<>& fw = *b.chip().socket().get_base_export().operator->();
  tlm::tlm_phase phase = tlm::BEGIN_REQ;
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  EXPECT_EQ(fw.nb_transport_fw(t, phase, delay), tlm::TLM_COMPLETED);
  EXPECT_EQ(t.get_response_status(), tlm::TLM_COMMAND_ERROR_RESPONSE);
  tlm::tlm_dmi dmi;
  EXPECT_FALSE(fw.get_direct_mem_ptr(t, dmi));
  EXPECT_EQ(dmi.get_granted_access(), tlm::tlm_dmi::DMI_ACCESS_NONE);
  EXPECT_EQ(fw.transport_dbg(t), 0u);
}

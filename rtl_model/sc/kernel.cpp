#include "rtl_model/sc/kernel.h"

#include <cstdlib>

#include <systemc>

namespace rg1::sc {

void fresh_kernel() {
  static bool used = false;
  if (used) {
    sc_core::sc_curr_simcontext = new sc_core::sc_simcontext();
    sc_core::sc_default_global_context = sc_core::sc_curr_simcontext;
  }
  used = true;
  // The banner would otherwise land in the middle of the tool's report.
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);
  // sc_stop() is how a run ends, not news.
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
}

}  // namespace rg1::sc

// libsystemc.so calls sc_main from its own main(). Programs with a main() of their own (rg1)
// never reach it but must still resolve the symbol; test binaries define the real one, which
// takes precedence over this weak definition.
extern "C" __attribute__((weak)) int sc_main(int, char**) { return EXIT_FAILURE; }
